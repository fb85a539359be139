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
/// The baked night lights' emission (`bake::GroundTextures::emissive_png`), named as
/// [`TEXTURE_NAMES`] are.
pub const EMISSIVE_TEXTURE_NAME: &str = "ground_emissive";

/// The rings' texture (`shells::rings::ring_texels`): `rings.png`, RGBA, which glTF embeds
/// and USD reads (colour and opacity), and `rings_opacity.png`, its opacity as grey, for
/// the OBJ set's `map_d` (a scalar map, as MTL reads it).
pub const RING_TEXTURE_NAMES: [&str; 2] = ["rings", "rings_opacity"];

/// The rings' texture as PNGs: (RGBA, opacity as grey), [`RING_TEXTURE_NAMES`].
pub fn ring_pngs(params: &Params) -> (Vec<u8>, Vec<u8>) {
    use crate::shells::rings::{RING_TEXELS, ring_texels};
    let texels = ring_texels(params);
    let w = RING_TEXELS as u32;
    let rgba: Vec<u8> = texels.iter().flatten().copied().collect();
    let grey: Vec<u8> = texels.iter().map(|t| t[3]).collect();
    (
        crate::bake::encode_png(w, 1, png::ColorType::Rgba, &rgba),
        crate::bake::encode_png(w, 1, png::ColorType::Grayscale, &grey),
    )
}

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
use crate::error::ExportError;
use crate::keyword::keyword_enum;
use crate::params::Params;
use crate::planet::Planet;
use crate::shell::Shell;
use std::borrow::Cow;
use std::path::{Path, PathBuf};

/// One file format, encoded by its own module: it says which files it writes and writes
/// them (its module's `files`). What `--format` names is a [`Format`]: one of these, or
/// `all` of those that need no other program.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileFormat {
    Glb,
    Gltf,
    Usd,
    Obj,
    Blend,
}

impl FileFormat {
    /// Every file format, in the order `all` writes them (then the `.blend`).
    pub const ALL: [FileFormat; 5] = [
        FileFormat::Glb,
        FileFormat::Gltf,
        FileFormat::Usd,
        FileFormat::Obj,
        FileFormat::Blend,
    ];
    /// The file formats that need no other program, which `all` writes.
    const STANDALONE: [FileFormat; 4] = [
        FileFormat::Glb,
        FileFormat::Gltf,
        FileFormat::Usd,
        FileFormat::Obj,
    ];

    /// The format's `--format` keyword.
    pub fn name(self) -> &'static str {
        self.choice().name()
    }

    /// The [`Format`] that names this format alone.
    pub fn choice(self) -> Format {
        match self {
            FileFormat::Glb => Format::Glb,
            FileFormat::Gltf => Format::Gltf,
            FileFormat::Usd => Format::Usd,
            FileFormat::Obj => Format::Obj,
            FileFormat::Blend => Format::Blend,
        }
    }

    /// The one file the format writes (beside `planet.toml` and, for some, the baked
    /// maps), where it writes one: the OBJ set has a file per shell (and per frame).
    pub fn file(self) -> Option<&'static str> {
        match self {
            FileFormat::Glb => Some(gltf::GLB_FILE),
            FileFormat::Gltf => Some(gltf::GLTF_FILE),
            FileFormat::Usd => Some(usd::FILE),
            FileFormat::Obj => None,
            FileFormat::Blend => Some(blend::FILE),
        }
    }

    /// What the format writes, as `--format`'s help says it.
    pub fn describe(self) -> String {
        match self {
            FileFormat::Glb => gltf::GLB_FILE.to_string(),
            FileFormat::Gltf => format!("{} + {}", gltf::GLTF_FILE, gltf::BIN_FILE),
            FileFormat::Usd => format!(
                "{}: binary USD, an animation as time samples, for Blender's USD importer, \
                 Houdini, Omniverse",
                usd::FILE
            ),
            FileFormat::Obj => "one .obj and .mtl per shell".to_string(),
            FileFormat::Blend => format!(
                "{}: a ready Blender scene, built by your Blender from the .glb",
                blend::FILE
            ),
        }
    }

    /// Whether the format needs another program to write (the `.blend`: Blender).
    pub fn needs_blender(self) -> bool {
        match self {
            FileFormat::Blend => true,
            FileFormat::Glb | FileFormat::Gltf | FileFormat::Usd | FileFormat::Obj => false,
        }
    }

    /// About how many times an animation's frame data the format's files take: OBJ text
    /// is about three times the binary.
    fn copies(self) -> u64 {
        match self {
            FileFormat::Glb | FileFormat::Gltf | FileFormat::Usd | FileFormat::Blend => 1,
            FileFormat::Obj => 3,
        }
    }

    /// Whether the baked maps go beside the format's files as PNGs (those that name them
    /// by file: the OBJ set's MTL, the USD's textures); glTF embeds them.
    fn maps_beside(self) -> bool {
        match self {
            FileFormat::Usd | FileFormat::Obj => true,
            FileFormat::Glb | FileFormat::Gltf | FileFormat::Blend => false,
        }
    }

    /// The format's files of `job`, encoded by its module.
    fn encode<'a>(self, job: &Job<'_, 'a>) -> Result<Vec<EncodedFile<'a>>, ExportError> {
        match self {
            FileFormat::Glb => gltf::glb_files(job),
            FileFormat::Gltf => Ok(gltf::gltf_files(job)),
            FileFormat::Usd => Ok(usd::files(job)),
            FileFormat::Obj => Ok(obj::files(job)),
            FileFormat::Blend => blend::files(job),
        }
    }
}

/// What `planet export --format` names: one [`FileFormat`], or `all`, the list of those
/// that need no other program.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Glb,
    Gltf,
    Obj,
    /// glb, gltf, usd and obj: every format that needs no other program.
    All,
    Blend,
    Usd,
}

keyword_enum!(Format { Glb = "glb", Gltf = "gltf", Obj = "obj", All = "all", Blend = "blend", Usd = "usd" });

impl Format {
    /// The file formats this choice writes, in order.
    pub fn file_formats(self) -> &'static [FileFormat] {
        match self {
            Format::Glb => &[FileFormat::Glb],
            Format::Gltf => &[FileFormat::Gltf],
            Format::Obj => &[FileFormat::Obj],
            Format::All => &FileFormat::STANDALONE,
            Format::Blend => &[FileFormat::Blend],
            Format::Usd => &[FileFormat::Usd],
        }
    }

    /// About how many times an animation's frame data the files take, all formats
    /// together.
    pub fn copies(self) -> u64 {
        self.file_formats().iter().map(|f| f.copies()).sum()
    }

    /// The choices that need no other program, `all` last (the viewer's export menu
    /// offers these).
    pub fn standalone() -> Vec<Format> {
        let mut list: Vec<Format> = Format::ALL
            .into_iter()
            .filter(|f| !f.file_formats().iter().any(|f| f.needs_blender()))
            .collect();
        list.sort_by_key(|&f| f == Format::All);
        list
    }

    /// `--format`'s help: each choice and the files it writes.
    pub fn help() -> String {
        let one = |f: FileFormat| format!("{} ({})", f.name(), f.describe());
        let standalone: Vec<String> = FileFormat::STANDALONE.into_iter().map(one).collect();
        let others: Vec<String> = FileFormat::ALL
            .into_iter()
            .filter(|f| f.needs_blender())
            .map(one)
            .collect();
        let names: Vec<&str> = FileFormat::STANDALONE.iter().map(|f| f.name()).collect();
        format!(
            "What to write: {}, all ({}), or {}. planet.toml is always written beside them.",
            standalone.join(", "),
            names.join(", "),
            others.join(", ")
        )
    }
}

/// What each format's encoder reads: the planet, its parameters and the export's options,
/// with the maps baked once for every format.
pub(crate) struct Job<'t, 'a> {
    pub(crate) planet: &'a Planet,
    pub(crate) params: &'t Params,
    /// The frames, maps and light that the glTF document (and the `.blend`'s) adds.
    pub(crate) add: gltf::Additions<'t, 'a>,
    pub(crate) blend: Option<&'t BlendOptions>,
}

/// One file of an export: its name and its contents (pieces borrowed from the meshes, or
/// an animation's frames, made as they are written).
pub struct EncodedFile<'a> {
    pub name: String,
    pub contents: Box<dyn atomic::Contents + 'a>,
}

impl<'a> EncodedFile<'a> {
    pub(crate) fn owned(name: impl Into<String>, bytes: Vec<u8>) -> EncodedFile<'static> {
        EncodedFile {
            name: name.into(),
            contents: Box::new(vec![Cow::<[u8]>::Owned(bytes)]),
        }
    }

    pub(crate) fn new(
        name: impl Into<String>,
        contents: impl atomic::Contents + 'a,
    ) -> EncodedFile<'a> {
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

/// The bytes of the one file of `format` (a format of one file: `.glb`, `.gltf`, `.usdc`)
/// for `params`, as `planet export` writes it: the bindings' `export_glb` / `exportGlb`
/// and `export_usd` / `exportUsd`.
pub fn file_bytes(
    params: &Params,
    format: FileFormat,
    light: gltf::Light,
) -> Result<Vec<u8>, ExportError> {
    let name = format.file().expect("a format of one file");
    let planet = Planet::build(params, |_| {});
    let opts = ExportOptions {
        light,
        ..ExportOptions::default()
    };
    let files = encode_with(&planet, params, format.choice(), &opts)?;
    let file = files
        .iter()
        .find(|f| f.name == name)
        .expect("the format writes its file");
    Ok(file.bytes())
}

/// [`encode`], with the options: the Blender that makes `Format::Blend`, baked textures.
/// Each of the format's file formats writes its own files; the baked maps go beside those
/// that name them by file, once.
pub fn encode_with<'a>(
    planet: &'a Planet,
    params: &Params,
    format: Format,
    opts: &ExportOptions<'a>,
) -> Result<Vec<EncodedFile<'a>>, ExportError> {
    let baked = opts
        .texture
        .map(|n| crate::bake::bake_ground(params, &planet[Shell::Ground], n));
    let job = Job {
        planet,
        params,
        add: gltf::Additions {
            textures: baked.as_ref(),
            frames: opts.frames,
            light: opts.light,
        },
        blend: opts.blend.as_ref(),
    };
    let mut files = Vec::new();
    for f in format.file_formats() {
        files.extend(f.encode(&job)?);
    }
    if let Some(t) = &baked
        && format.file_formats().iter().any(|f| f.maps_beside())
    {
        let [color, normal] = TEXTURE_NAMES.map(texture_file);
        files.push(EncodedFile::owned(color, t.color_png.clone()));
        files.push(EncodedFile::owned(normal, t.normal_png.clone()));
        if let Some(png) = &t.emissive_png {
            files.push(EncodedFile::owned(
                texture_file(EMISSIVE_TEXTURE_NAME),
                png.clone(),
            ));
        }
    }
    if planet.has(Shell::Rings) && format.file_formats().iter().any(|f| f.maps_beside()) {
        let (rgba, opacity) = ring_pngs(params);
        let [a, b] = RING_TEXTURE_NAMES.map(texture_file);
        files.push(EncodedFile::owned(a, rgba));
        files.push(EncodedFile::owned(b, opacity));
    }
    if let Some(c) = crater_catalogue(params) {
        let text = serde_json::to_string_pretty(&c).expect("plain data serialises");
        files.push(EncodedFile::owned(CRATERS_FILE, (text + "\n").into_bytes()));
    }
    files.push(EncodedFile::owned(
        "planet.toml",
        params.to_toml_string().into_bytes(),
    ));
    Ok(files)
}

/// The crater catalogue every export writes beside its files where the planet has craters.
pub const CRATERS_FILE: &str = "craters.json";

/// The planet's craters as `craters.json` and the glTF ground node's `extras.craters`
/// hold them: the planet radius, the shape's parameters, and per crater its centre (a unit
/// vector), radius (unit-sphere lengths), floor and smoothness, in catalogue order, so that
/// a reader can evaluate MODEL.md's formula ("Craters"). `None` without craters.
pub fn crater_catalogue(params: &Params) -> Option<serde_json::Value> {
    if params.craters == 0 || params.surface == crate::Surface::Gas {
        return None;
    }
    let craters: Vec<serde_json::Value> = crate::shells::craters::catalogue(params)
        .iter()
        .map(|c| {
            serde_json::json!({
                "centre": c.centre,
                "radius": c.radius,
                "floor": c.floor,
                "smoothness": c.smoothness,
            })
        })
        .collect();
    Some(serde_json::json!({
        "planet_radius": crate::shells::PLANET_RADIUS,
        "depth": params.crater_depth,
        "rim_steepness": params.crater_rim_steepness,
        "rim_width": params.crater_rim_width,
        "craters": craters,
    }))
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
