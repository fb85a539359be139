//! little-planet: the planet of "My Little Planet" (Klas Eskilson, TNM084) computed on the
//! CPU with smooth normals, and exported as glTF 2.0, OBJ, USD and `.blend`.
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
// The bindings' calls, described once (the Python and JavaScript stubs come from it).
pub mod calls;
mod error;
pub mod export;
pub mod maps;
mod planet;
// The kernels and the plain data they read: a crate of their own (src/core), built once.
pub(crate) use little_planet_core::{mesh, shell};
pub use little_planet_core::{noise, params};

pub use error::{ExportError, RenderError};
pub use little_planet_core::{
    Mesh, NormalMethod, Octaves, ParamError, Params, Preset, Shared, Shell, ShellSet, SphereKind,
    Surface,
};
pub use planet::Planet;

// The layers the API stands on, public for the `planet` binary, the benchmarks and whoever
// builds their own pipeline from the parts: the shells' fields and builders, the base
// spheres, the SIMD tiers, the scene, colours, the file sets, the memory check, the normals'
// accuracy, the keyword enums and the peer benchmarks.
pub mod accuracy;
pub mod atomic;
pub mod link;
pub mod memory;
#[cfg(feature = "peers")]
pub mod peers;
pub mod scene;
pub use little_planet_core::{color, keyword, shells, simd, sphere};
// The GPU stack (feature `gpu`): the renderer and the viewer, for the window and the page.
#[cfg(feature = "gpu")]
pub mod render;
#[cfg(feature = "gpu")]
pub mod viewer;

// Inside the walls: the materials, the mesh-only normals and the Python module, reached
// through the layers above.
mod material;
mod python;
pub(crate) use little_planet_core::normals;
