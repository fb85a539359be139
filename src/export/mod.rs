//! Exporters: glTF 2.0 (`.glb`, `.gltf` + `.bin`), OBJ (+ MTL), USD (`.usdc`) and a
//! Blender scene (`.blend`, made by the user's Blender), written atomically, and `planet.toml` beside
//! them so any export can be regenerated exactly.

pub mod blend;
pub mod gltf;
pub mod obj;
pub mod stream;
pub mod usd;

pub use blend::BlendOptions;

/// The baked maps' names: glTF images and textures, the OBJ set's PNG files (with `.png`;
/// the glTF formats embed the same PNGs in their buffer), and what the Blender scene
/// looks them up by.
pub const TEXTURE_NAMES: [&str; 2] = ["ground_color", "ground_normal"];

/// The OBJ set's file of baked map `name` (one of [`TEXTURE_NAMES`]).
pub fn texture_file(name: &str) -> String {
    format!("{name}.png")
}

/// What an export needs beyond the planet and the format.
#[derive(Clone, Debug, Default)]
pub struct ExportOptions<'a> {
    /// `--animate`: the water and clouds of every frame, which replace the planet's own
    /// (glTF: one flipbook animation; OBJ: `water_0001.obj`, ... per frame).
    pub frames: Option<&'a Frames>,
    /// The Blender that makes `Format::Blend`.
    pub blend: Option<BlendOptions>,
    /// `--texture N`: bake the ground's colour and normal maps, N x N/2 (checked with
    /// `bake::check_texture`), into every format that carries them.
    pub texture: Option<u32>,
    /// `--light`: the glTF light's intensity for Blender's importer or the web's viewers
    /// (the `.blend` sets its own sun, so it is right either way).
    pub light: gltf::Light,
}

use crate::animation::{Animation, Frames};
use crate::atomic;
use crate::color::linear_to_srgb;
use crate::error::ExportError;
use crate::keyword::keyword_enum;
use crate::params::Params;
use crate::planet::Planet;
use crate::shell::Shell;
use std::borrow::Cow;
use std::path::{Path, PathBuf};

/// What `planet export --format` writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// `planet.glb`: binary glTF, one file.
    Glb,
    /// `planet.gltf` with its buffer `planet.bin`.
    Gltf,
    /// `ground.obj`, `water.obj`, `clouds.obj`, `atmosphere.obj`, each with its `.mtl`.
    Obj,
    /// glb, gltf, obj and usd: every format that needs no other program.
    All,
    /// `planet.blend`: a ready Blender scene, made by the user's Blender from the `.glb`.
    Blend,
    /// `planet.usdc`: binary USD, an animation as time samples (a cache that streams).
    Usd,
}

keyword_enum!(Format { Glb = "glb", Gltf = "gltf", Obj = "obj", All = "all", Blend = "blend", Usd = "usd" });

impl Format {
    /// About how many times an animation's frame data the format's files take: OBJ text
    /// is about three times the binary; `all` writes glb, gltf + bin, OBJ and usdc.
    pub fn copies(self) -> u64 {
        match self {
            Format::Glb | Format::Gltf | Format::Blend | Format::Usd => 1,
            Format::Obj => 3,
            Format::All => 6,
        }
    }

    /// The formats that need no other program (`all` writes each of the others; the
    /// viewer's export menu offers these).
    pub const STANDALONE: [Format; 5] = [
        Format::Glb,
        Format::Gltf,
        Format::Obj,
        Format::Usd,
        Format::All,
    ];
}

/// One file of an export: its name and its contents (pieces borrowed from the meshes, or
/// an animation's frames, made as they are written).
pub struct EncodedFile<'a> {
    pub name: String,
    pub contents: Box<dyn atomic::Contents + 'a>,
}

impl<'a> EncodedFile<'a> {
    fn owned(name: impl Into<String>, bytes: Vec<u8>) -> EncodedFile<'static> {
        EncodedFile {
            name: name.into(),
            contents: Box::new(vec![Cow::<[u8]>::Owned(bytes)]),
        }
    }

    fn new(name: impl Into<String>, contents: impl atomic::Contents + 'a) -> EncodedFile<'a> {
        EncodedFile {
            name: name.into(),
            contents: Box::new(contents),
        }
    }

    /// The file's bytes in one vector.
    pub fn bytes(&self) -> Vec<u8> {
        let mut out = Vec::new();
        self.contents
            .write_to(&mut out)
            .expect("writing to a Vec cannot fail");
        out
    }
}

/// Refuses, before any work, an animation whose frames would not fit in this machine's
/// memory (one set of frames) or on the disk under `dir` (the format's copies of them),
/// with the estimate. The command line and the viewer both ask this.
pub fn check_animation(
    animation: &Animation,
    params: &Params,
    format: Format,
    dir: &Path,
) -> Result<(), crate::ParamError> {
    let p = animation.params(params);
    animation.check_fits(&p, 1, crate::memory::available_bytes(), "memory")?;
    let disk = crate::memory::free_disk_bytes(dir);
    animation.check_fits(
        &p,
        format.copies(),
        disk,
        &format!("disk for the {format} files"),
    )
}

/// Encodes `planet` in `format`, `planet.toml` last. `Format::Blend` needs Blender: see
/// [`encode_with`].
pub fn encode<'a>(
    planet: &'a Planet,
    params: &Params,
    format: Format,
) -> Result<Vec<EncodedFile<'a>>, ExportError> {
    encode_with(planet, params, format, &ExportOptions::default())
}

/// [`encode`], with the options: the Blender that makes `Format::Blend`, baked textures.
pub fn encode_with<'a>(
    planet: &'a Planet,
    params: &Params,
    format: Format,
    opts: &ExportOptions<'a>,
) -> Result<Vec<EncodedFile<'a>>, ExportError> {
    let mut files = Vec::new();
    let baked = opts
        .texture
        .map(|n| crate::bake::bake_ground(params, &planet[Shell::Ground], n));
    let textures = baked.as_ref();
    let add = gltf::Additions {
        textures,
        frames: opts.frames,
        light: opts.light,
    };
    if format == Format::Blend {
        let blend = opts
            .blend
            .as_ref()
            .ok_or_else(|| ExportError::Blender("--format blend needs a Blender to run".into()))?;
        files.push(EncodedFile::owned(
            "planet.blend",
            blend::encode_blend(planet, params, blend, add)?,
        ));
    }
    if matches!(format, Format::Glb | Format::All) {
        files.push(EncodedFile::new(
            "planet.glb",
            gltf::encode_glb(planet, params, add)?,
        ));
    }
    if matches!(format, Format::Gltf | Format::All) {
        let (json, bin) = gltf::encode_gltf(planet, params, "planet.bin", add);
        files.push(EncodedFile::owned("planet.gltf", json));
        files.push(EncodedFile::new("planet.bin", bin));
    }
    if matches!(format, Format::Usd | Format::All) {
        files.push(EncodedFile::new(
            "planet.usdc",
            usd::encode_usdc(planet, params, opts.frames, textures),
        ));
    }
    if matches!(format, Format::Obj | Format::All) {
        files.extend(obj_set(planet, params, opts.frames, textures.is_some()));
    }
    // The baked maps beside the files that name them (the OBJ set's MTL, the USD's
    // textures), once.
    if let (Some(t), Format::Obj | Format::Usd | Format::All) = (textures, format) {
        let [color, normal] = TEXTURE_NAMES.map(texture_file);
        files.push(EncodedFile::owned(color, t.color_png.clone()));
        files.push(EncodedFile::owned(normal, t.normal_png.clone()));
    }
    files.push(EncodedFile::owned(
        "planet.toml",
        params.to_toml_string().into_bytes(),
    ));
    Ok(files)
}

/// The OBJ set: each shell's `.obj` (an animated shell's sequence `water_0001.obj`, ...,
/// each frame built as it is written) and `.mtl`, the ground's naming the baked maps when
/// `textured`.
fn obj_set<'a>(
    planet: &'a Planet,
    params: &Params,
    frames: Option<&'a Frames>,
    textured: bool,
) -> Vec<EncodedFile<'a>> {
    let mut files = Vec::new();
    for (shell, mesh) in planet.iter().filter(|(s, _)| s.in_obj()) {
        let mtl = format!("{shell}.mtl");
        match frames.filter(|f| f.info_of(shell).is_some()) {
            Some(frames) => {
                for k in 0..frames.animation.frame_count() {
                    let name = format!("{}.obj", gltf::frame_name(shell, k));
                    let obj = ObjFrame {
                        frames,
                        shell,
                        k,
                        mtl: mtl.clone(),
                    };
                    files.push(EncodedFile::new(name, obj));
                }
            }
            None => files.push(EncodedFile::owned(
                format!("{shell}.obj"),
                obj_text(mesh, &mtl).into_bytes(),
            )),
        }
        let maps = (shell == Shell::Ground && textured).then(|| TEXTURE_NAMES.map(texture_file));
        let maps = maps.as_ref().map(|[c, n]| (c.as_str(), n.as_str()));
        files.push(EncodedFile::owned(
            mtl,
            obj::encode_mtl_with_maps(shell, params, maps).into_bytes(),
        ));
    }
    files
}

/// Frame `k`'s `.obj` of an animated shell, built when written.
struct ObjFrame<'a> {
    frames: &'a Frames,
    shell: Shell,
    k: usize,
    mtl: String,
}

impl atomic::Contents for ObjFrame<'_> {
    fn write_to(&self, out: &mut dyn std::io::Write) -> std::io::Result<()> {
        let mesh = self.frames.mesh(self.shell, self.k);
        out.write_all(obj_text(&mesh, &self.mtl).as_bytes())
    }
}

/// The `.obj` text of `mesh`, its colours back to display values (the mesh holds linear
/// colours for glTF).
fn obj_text(mesh: &crate::mesh::Mesh, mtl: &str) -> String {
    let srgb: Option<Vec<[f32; 3]>> = mesh
        .colors
        .as_ref()
        .map(|c| c.iter().map(|c| c.map(linear_to_srgb)).collect());
    obj::encode_obj(mesh, mtl, srgb.as_deref())
}

/// Encodes and writes `planet` into `dir`, all files or none. Returns the paths written.
pub fn write(
    planet: &Planet,
    params: &Params,
    format: Format,
    dir: &Path,
) -> Result<Vec<PathBuf>, ExportError> {
    write_with(planet, params, format, dir, &ExportOptions::default())
}

/// [`write()`], with the options of [`encode_with`].
pub fn write_with(
    planet: &Planet,
    params: &Params,
    format: Format,
    dir: &Path,
    opts: &ExportOptions<'_>,
) -> Result<Vec<PathBuf>, ExportError> {
    atomic::prepare_dir(dir)?;
    let files = encode_with(planet, params, format, opts)?;
    let list: Vec<atomic::SetFile> = files
        .iter()
        .map(|f| (dir.join(&f.name), &*f.contents))
        .collect();
    atomic::write_set(&list)?;
    Ok(list.into_iter().map(|(p, _)| p).collect())
}
