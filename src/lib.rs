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

// The public surface (ARCHITECTURE.md, "The public surface"): the parameters, the
// planet and its shells, the animation's frames, the baked maps, the exports, the paper's
// noise, and the errors.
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

// Not the API: the layers below and beside it, which the `planet` binary, the tests and
// the benchmarks reach into. Hidden from the documentation; no stability promise.
#[doc(hidden)]
pub mod accuracy;
#[doc(hidden)]
pub mod atomic;
#[doc(hidden)]
pub mod clip;
#[doc(hidden)]
pub mod color;
#[doc(hidden)]
pub mod keyword;
#[doc(hidden)]
pub mod material;
#[doc(hidden)]
pub mod memory;
#[doc(hidden)]
pub mod normals;
#[doc(hidden)]
pub mod peers;
#[cfg(feature = "python")]
mod python;
// The Python module's store of what it keeps between calls, beside it; compiled for the
// tests too, which run without the feature.
#[cfg(any(feature = "python", test))]
#[path = "python/kept.rs"]
mod kept;
#[doc(hidden)]
#[path = "python/stub.rs"]
pub mod python_stub;
#[cfg(feature = "gpu")]
#[doc(hidden)]
pub mod render;
#[doc(hidden)]
pub mod scene;
#[doc(hidden)]
pub mod shells;
#[doc(hidden)]
pub mod simd;
#[doc(hidden)]
pub mod sphere;
#[cfg(feature = "gpu")]
#[doc(hidden)]
pub mod viewer;
