//! little-planet: the planet of "My Little Planet" (Klas Eskilson, TNM084) computed on the
//! CPU with smooth normals, and exported as glTF 2.0 and OBJ.
//!
//! Settings are plain data ([`Params`]); every shell is a pure function of them
//! ([`shells`]), built into a [`Mesh`] whose normals come from [`normals`] or the
//! shells' exact fields, and written by [`export`]. ARCHITECTURE.md describes the layers;
//! the renderer and the viewer ([`render`], [`viewer`]) are the feature `gpu`.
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

pub mod accuracy;
pub mod animation;
pub mod atomic;
pub mod bake;
pub mod clip;
pub mod color;
pub mod error;
pub mod export;
pub mod keyword;
pub mod material;
pub mod memory;
pub mod mesh;
pub mod noise;
pub mod normals;
pub mod params;
pub mod planet;
#[cfg(feature = "gpu")]
pub mod render;
pub mod scene;
pub mod shell;
pub mod shells;
pub mod simd;
pub mod sphere;
#[cfg(feature = "gpu")]
pub mod viewer;

pub use error::{ExportError, ParamError, RenderError};
pub use mesh::Mesh;
pub use params::{NormalMethod, Octaves, Params, SphereKind};
pub use planet::Planet;
pub use shell::Shell;
