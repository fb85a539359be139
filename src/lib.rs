//! little-planet: the planet of "My Little Planet" (Klas Eskilson, TNM084) computed on the
//! CPU with smooth normals, and exported as glTF 2.0 and OBJ.
//!
//! Settings are plain data ([`Params`]); every shell is a pure function of them
//! ([`shells`]), built into a [`Mesh`] whose normals come from [`normals`] or the
//! shells' exact fields, and written by [`export`]. ARCHITECTURE.md describes the layers;
//! the renderer and the viewer ([`render`], [`viewer`]) are the feature `gpu`.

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
