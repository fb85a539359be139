//! little-planet-core: the kernels of [little-planet](https://crates.io/crates/little-planet)
//! and the plain data they read. The SIMD layer ([`simd`]), the paper's noise ([`noise`]),
//! the parameters and their table ([`params`]), the base spheres ([`sphere`]), the shells'
//! fields and builders with the cloud cut ([`shells`]), and the mesh normals ([`normals`]).
//!
//! Everything monomorphised per instruction set lives here, so that this crate builds once
//! and an edit to an exporter, the command line, the viewer or a binding does not rebuild
//! it. Users take the planet from `little-planet`, which re-exports what it makes public
//! (ARCHITECTURE.md, "The public surface"); what is public here and private there
//! (`normals`, `mesh::edges`, `PerShell`, the shells' time inputs) is this crate's API to it.

// Index loops over small fixed arrays read like the formulas they implement.
#![allow(clippy::needless_range_loop)]
#![warn(unreachable_pub)]

mod clip;
pub mod color;
pub mod error;
pub mod keyword;
pub mod mesh;
pub mod noise;
pub mod normals;
pub mod params;
pub mod shell;
pub mod shells;
pub mod simd;
pub mod sphere;

pub use error::ParamError;
pub use mesh::{Mesh, Shared};
pub use params::{NormalMethod, Octaves, Params, Preset, SphereKind, Surface};
pub use shell::{Shell, ShellSet};
