//! little-planet: the planet of "My Little Planet" (Klas Eskilson, TNM084) computed on the
//! CPU with smooth normals, and exported as glTF 2.0 and OBJ.
//!
//! Settings are plain data ([`Params`], checked by one table, [`Params::specs`]); every
//! shell is a pure function of them, built by [`Planet::build`] into a [`Mesh`] with smooth
//! normals, animated by [`animation`], baked into maps by [`bake`] and written by
//! [`export`]. The paper's noise is [`noise`]. ARCHITECTURE.md describes the layers and
//! lists this public surface; the renderer and the viewer (feature `gpu`) serve the
//! `planet` binary and are not part of it.
//!
//! ```
//! use little_planet::export::{self, Format};
//! use little_planet::{Params, Planet, Shell};
//!
//! // The paper's default planet, coarser; `Params::set` takes `key=value` as `--set` does.
//! let mut params = Params::default();
//! params.set("segments", "32")?;
//! params.set("sea_level", "10")?;
//! params.validate()?;
//! let planet = Planet::build(&params, |_shell| {});
//! // (segments + 1)^2 vertices but the unused one of each pole row.
//! assert_eq!(planet[Shell::Ground].vertex_count(), 33 * 33 - 2);
//!
//! // The `.glb` and `planet.toml`, as `planet export` writes them (`export::write` writes
//! // them into a folder, all or none).
//! let files = export::encode(&planet, &params, Format::Glb)?;
//! let names: Vec<&str> = files.iter().map(|f| f.name.as_str()).collect();
//! assert_eq!(names, ["planet.glb", "planet.toml"]);
//! assert_eq!(&files[0].bytes()[..4], b"glTF");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

// Index loops over small fixed arrays read like the formulas they implement.
#![allow(clippy::needless_range_loop)]
#![warn(unreachable_pub)]

// The API (ARCHITECTURE.md, "The public surface"): the parameters, the planet and its
// shells, the animation's frames, the baked maps, the exports, the paper's noise, and the
// errors.
pub mod animation;
pub mod bake;
mod error;
pub mod export;
mod mesh;
pub mod noise;
pub mod params;
mod planet;
mod shell;

pub use error::{ExportError, ParamError, RenderError};
pub use mesh::{Mesh, Shared};
pub use params::{NormalMethod, Octaves, Params, Preset, SphereKind};
pub use planet::Planet;
pub use shell::{Shell, ShellSet};

// The layers the API stands on, public for the `planet` binary, the benchmarks and whoever
// builds their own pipeline from the parts: the shells' fields and builders, the base
// spheres, the SIMD tiers, the scene, colours, the file sets, the memory check, the normals'
// accuracy, the keyword enums and the peer benchmarks.
pub mod accuracy;
pub mod atomic;
pub mod color;
pub mod keyword;
pub mod memory;
pub mod peers;
pub mod scene;
pub mod shells;
pub mod simd;
pub mod sphere;
// The GPU stack (feature `gpu`): the renderer and the viewer, for the window and the page.
#[cfg(feature = "gpu")]
pub mod render;
#[cfg(feature = "gpu")]
pub mod viewer;

// Inside the walls: the cloud cut, the materials, the mesh-only normals and the Python
// module, reached through the layers above.
mod clip;
mod material;
mod normals;
mod python;
