//! `planet.blend`: the planet as a ready Blender scene, made by the user's Blender from the
//! same `.glb` the glTF export writes. Blender runs in the background with the embedded
//! scripts `blender_scene.py` and `blender_mesh.py` (what they build, and why, is at their
//! top), the scene builder the add-on uses too; this side finds Blender, hands it the
//! `.glb` and a `scene.json`, and returns the `.blend`'s bytes, so that the export writes
//! it atomically with the other files.

use super::TEXTURE_NAMES;
use super::gltf::{Additions, encode_glb};
use crate::animation::Animation;
use crate::animation::frame_name;
use crate::color::srgb;
use crate::error::ExportError;
use crate::material::phong;
use crate::params::Params;
use crate::planet::Planet;
use crate::scene::{CAMERA_FAR, CAMERA_FOV_Y_DEG, CAMERA_NEAR, CAMERA_POSITION, light_position};
use crate::shell::Shell;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The script Blender runs (`src/blender/blender_scene.py`, a module of the add-on).
pub const SCRIPT: &str = include_str!("../blender/blender_scene.py");
/// The mesh writer it imports (`src/blender/blender_mesh.py`).
pub const MESH_SCRIPT: &str = include_str!("../blender/blender_mesh.py");

/// What the scene is rendered with when the user presses F12.
#[derive(Clone, Debug, PartialEq)]
pub struct BlendOptions {
    /// The Blender executable (see [`find_blender`]).
    pub blender: PathBuf,
    /// The render size, pixels.
    pub size: (u32, u32),
    /// Cycles samples per pixel.
    pub samples: u32,
}

/// The default render size of the scene: the original's canvas on a square screen.
pub const DEFAULT_SIZE: (u32, u32) = (1024, 1024);
/// The default Cycles samples: enough for the transparent shells' edges at 1024 x 1024.
pub const DEFAULT_SAMPLES: u32 = 64;

const INSTALL_HINT: &str = "--format blend runs Blender (3.4 or later) in the background: \
    install it (Debian/Ubuntu: apt-get install blender; others: blender.org) and put \
    `blender` on PATH, or pass --blender PATH; the formats glb, gltf and obj need no Blender";

/// The Blender to run: `explicit` (`--blender PATH`) if given, else `blender` on `PATH`.
/// Fails with what to install when there is none.
pub fn find_blender(explicit: Option<&Path>) -> Result<PathBuf, ExportError> {
    let missing = |what: String| ExportError::Blender(format!("{what}; {INSTALL_HINT}"));
    if let Some(p) = explicit {
        return if p.is_file() {
            Ok(p.to_path_buf())
        } else {
            Err(missing(format!("no Blender at {}", p.display())))
        };
    }
    std::env::var_os("PATH")
        .iter()
        .flat_map(std::env::split_paths)
        .map(|dir| dir.join("blender"))
        .find(|p| p.is_file())
        .ok_or_else(|| missing("no `blender` on PATH".into()))
}

/// The `scene.json` the script reads: everything it needs to know of the planet, so that
/// it names no shell, texture or frame and repeats no rule of its own. The add-on reads the
/// same shape (`little_planet.scene_json`).
#[derive(Clone, Debug, serde::Serialize)]
pub struct Scene {
    /// The render size, pixels.
    pub size: [u32; 2],
    /// Cycles samples per pixel.
    pub samples: u32,
    pub fov_y_deg: f32,
    /// The sRGB curve, which the materials apply to linear colours (`display_colour`).
    pub srgb: Srgb,
    /// The original's camera, in the planet's Y-up frame (`new_planet` places it, for the
    /// `.blend` and the add-on alike).
    pub camera: Camera,
    pub light: SceneLight,
    /// Every shell the planet has, in export order.
    pub shells: Vec<SceneShell>,
    /// The baked maps' image names, where the `.glb` carries them.
    pub textures: Option<Textures>,
    /// The parameters, as `planet.toml`.
    pub params: toml::Table,
    pub animation: Option<SceneAnimation>,
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct Srgb {
    pub gamma: f64,
    pub scale: f64,
    pub offset: f64,
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct Camera {
    pub position: [f32; 3],
    pub near: f32,
    pub far: f32,
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct SceneLight {
    pub position: [f32; 3],
    pub strength: f32,
}

/// One shell of the scene.
#[derive(Clone, Debug, serde::Serialize)]
pub struct SceneShell {
    pub name: &'static str,
    /// The shell's node, or its frames' nodes in an animation.
    pub objects: Vec<String>,
    /// Where it sits (the light's position), or null at the origin.
    pub location: Option<[f32; 3]>,
    pub casts_shadow: bool,
    /// Rebuilt every frame by the add-on.
    pub animated: bool,
    /// Its triangles change with time (the add-on motion-blurs only the shells whose do
    /// not).
    pub topology_changes: bool,
    pub material: SceneMaterial,
}

/// A shell's material: the Phong constants with their roughness and glossy scale, the
/// blending, whether colours multiply it.
#[derive(Clone, Debug, serde::Serialize)]
pub struct SceneMaterial {
    pub ambient: [f32; 3],
    pub diffuse: [f32; 3],
    pub specular: [f32; 3],
    pub shininess: Option<f32>,
    pub roughness: f32,
    pub glossy_scale: f32,
    pub opacity: f32,
    pub unlit: bool,
    /// `opaque`, `additive` or `alpha`.
    pub blending: &'static str,
    pub colored: bool,
    /// The image whose colour and alpha the shell takes (the rings'), by name.
    pub texture: Option<&'static str>,
    /// Both faces drawn, and casting shadows through its alpha (the rings).
    pub double_sided: bool,
    /// The night lights of the ground, where they are on.
    pub night: Option<SceneNight>,
}

/// The ground's night lights: their baked emission map (by name) at `strength`, shown where
/// the ground faces away from the sun, `smoothstep(0.1, -0.1, N . sun)` with the normal in
/// the planet's frame.
#[derive(Clone, Debug, serde::Serialize)]
pub struct SceneNight {
    pub image: &'static str,
    pub strength: f32,
    /// The unit direction to the light, in the planet's Y-up frame.
    pub sun: [f32; 3],
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct Textures {
    pub color: &'static str,
    pub normal: &'static str,
}

/// Frames 1 to N play (with a loop, frame N + 1 is frame 1 again); the importer reads glTF
/// seconds at the scene's rate, set before the import.
#[derive(Clone, Debug, serde::Serialize)]
pub struct SceneAnimation {
    pub fps: u32,
    pub frame_start: usize,
    pub frame_end: usize,
}

/// The [`Scene`] of `params` with these options, animation and baked maps.
pub fn scene(
    params: &Params,
    opts: &BlendOptions,
    animation: Option<&Animation>,
    textures: bool,
) -> Scene {
    scene_of(params, opts, animation, textures, params.shells())
}

/// [`scene`] of the shells in `shells` (the add-on's planet has every shell, hidden while
/// its switch is off).
pub fn scene_of(
    params: &Params,
    opts: &BlendOptions,
    animation: Option<&Animation>,
    textures: bool,
    shells: crate::shell::ShellSet,
) -> Scene {
    let moving = params.moving_shells();
    let shells = Shell::ALL
        .iter()
        .filter(|&&s| shells.has(s))
        .map(|&s| {
            let m = phong(s, params);
            let objects: Vec<String> = match animation {
                Some(a) if moving.has(s) => {
                    (0..a.frame_count()).map(|k| frame_name(s, k)).collect()
                }
                _ => vec![s.name().to_string()],
            };
            SceneShell {
                name: s.name(),
                objects,
                location: s.at_light().then_some(light_position(params)),
                casts_shadow: s.casts_shadow(),
                animated: moving.has(s),
                topology_changes: s.changes_topology(),
                material: SceneMaterial {
                    ambient: m.ambient,
                    diffuse: m.diffuse,
                    specular: m.specular,
                    shininess: m.shininess,
                    roughness: m.roughness(),
                    glossy_scale: m.glossy_scale(),
                    opacity: m.opacity,
                    unlit: m.unlit,
                    blending: m.blending.name(),
                    colored: m.colored,
                    texture: (s == Shell::Rings).then_some(crate::export::RING_TEXTURE_NAMES[0]),
                    double_sided: s.double_sided(),
                    night: (s == Shell::Ground && params.has_night_lights()).then(|| SceneNight {
                        image: crate::export::EMISSIVE_TEXTURE_NAME,
                        strength: params.night_lights,
                        sun: glam::Vec3::from(light_position(params))
                            .normalize()
                            .to_array(),
                    }),
                },
            }
        })
        .collect();
    let [color, normal] = TEXTURE_NAMES;
    Scene {
        size: [opts.size.0, opts.size.1],
        samples: opts.samples,
        fov_y_deg: CAMERA_FOV_Y_DEG,
        srgb: Srgb {
            gamma: srgb::GAMMA,
            scale: srgb::SCALE,
            offset: srgb::OFFSET,
        },
        camera: Camera {
            position: CAMERA_POSITION,
            near: CAMERA_NEAR,
            far: CAMERA_FAR,
        },
        light: SceneLight {
            position: light_position(params),
            strength: std::f32::consts::PI,
        },
        shells,
        textures: textures.then_some(Textures { color, normal }),
        params: params.to_toml_table(),
        animation: animation.map(|a| SceneAnimation {
            fps: a.fps,
            frame_start: crate::animation::FIRST_FRAME,
            frame_end: crate::animation::FIRST_FRAME - 1
                + if a.looped { a.steps() } else { a.frame_count() },
        }),
    }
}

/// A folder of our own under the system's temporary folder, removed when dropped.
struct TempDir(PathBuf);

impl TempDir {
    fn new() -> Result<TempDir, ExportError> {
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.subsec_nanos());
        let path = std::env::temp_dir().join(format!(
            "little-planet-blend-{}-{nanos}",
            std::process::id()
        ));
        std::fs::create_dir_all(&path).map_err(|source| ExportError::Write {
            path: path.clone(),
            source,
        })?;
        Ok(TempDir(path))
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The last `n` lines of a process's output, for an error message.
fn tail(bytes: &[u8], n: usize) -> String {
    let text = String::from_utf8_lossy(bytes);
    let lines: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
    lines[lines.len().saturating_sub(n)..].join("\n  ")
}

/// The Blender scene's file.
pub const FILE: &str = "planet.blend";

/// `--format blend`'s file, made by the Blender of the job's options.
pub(crate) fn files<'a>(
    job: &super::Job<'_, 'a>,
) -> Result<Vec<super::EncodedFile<'a>>, ExportError> {
    let blend = job
        .blend
        .ok_or_else(|| ExportError::Blender("--format blend needs a Blender to run".into()))?;
    let bytes = encode_blend(job.planet, job.params, blend, job.add)?;
    Ok(vec![super::EncodedFile::owned(FILE, bytes)])
}

/// Builds `planet.blend` in Blender and returns its bytes. Nothing is written outside a
/// temporary folder, which is removed.
pub fn encode_blend(
    planet: &Planet,
    params: &Params,
    opts: &BlendOptions,
    add: Additions<'_, '_>,
) -> Result<Vec<u8>, ExportError> {
    let tmp = TempDir::new()?;
    let write = |name: &str, bytes: &[u8]| {
        let path = tmp.0.join(name);
        std::fs::write(&path, bytes).map_err(|source| ExportError::Write { path, source })
    };
    // Streamed to the file: an animation's frames are built as they are written. The
    // script reads the meshes, images and flipbook keys; the light and camera come from
    // `scene.json`.
    let glb = encode_glb(planet, params, add)?;
    let glb_path = tmp.0.join("planet.glb");
    std::fs::File::create(&glb_path)
        .map(std::io::BufWriter::new)
        .and_then(|mut f| {
            crate::atomic::Contents::write_to(&glb, &mut f)?;
            std::io::Write::flush(&mut f)
        })
        .map_err(|source| ExportError::Write {
            path: glb_path,
            source,
        })?;
    let animation = add.frames.map(|f| f.animation);
    write(
        "scene.json",
        serde_json::to_string(&scene(
            params,
            opts,
            animation.as_ref(),
            add.textures.is_some(),
        ))
        .expect("plain data serialises")
        .as_bytes(),
    )?;
    write("blender_scene.py", SCRIPT.as_bytes())?;
    write("blender_mesh.py", MESH_SCRIPT.as_bytes())?;
    let blend = tmp.0.join("planet.blend");
    let out = Command::new(&opts.blender)
        .args([
            "--background",
            "--factory-startup",
            "--python-exit-code",
            "1",
        ])
        .arg("--python")
        .arg(tmp.0.join("blender_scene.py"))
        .arg("--")
        .args([
            tmp.0.join("planet.glb"),
            blend.clone(),
            tmp.0.join("scene.json"),
        ])
        .output()
        .map_err(|e| {
            ExportError::Blender(format!(
                "cannot run {}: {e}; {INSTALL_HINT}",
                opts.blender.display()
            ))
        })?;
    if !out.status.success() || !blend.is_file() {
        return Err(ExportError::Blender(format!(
            "{} failed ({}) building planet.blend; its last lines:\n  {}",
            opts.blender.display(),
            out.status,
            tail(&[out.stdout, out.stderr].concat(), 8)
        )));
    }
    std::fs::read(&blend).map_err(|source| ExportError::Write {
        path: blend,
        source,
    })
}
