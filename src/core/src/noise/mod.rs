//! The webgl-noise functions of the original program, ported to f32.
//!
//! Algorithms: Ian McEwan and Stefan Gustavson, "Efficient computational noise in GLSL"
//! (Journal of Graphics Tools 16(2), 2012), i.e. the `noise3D`, `noise4D`,
//! `classicnoise3D` and `classicnoise4D` files of webgl-noise as the original shipped them
//! (permutation polynomial `(34x + 1)x mod 289`, Taylor inverse square root).
//!
//! Every operation is written in the order Mesa's llvmpipe evaluated the GLSL (see
//! `tests/data/README.md`, the reference files' README): `dot(a, b) = a0*b0 + (a1*b1 + (a2*b2 + a3*b3))`, and
//! divisions by constants are multiplications by their f32 reciprocals. The ports are
//! therefore bit-exact against the reference files. A multiply-add is fused only where its
//! result is an exact integer (the hash: see `common::permute`), and the last hash level
//! with its gradient is either computed or read from a table built by the same code
//! (`common::hash_table`; the kernel variants of `simd::variant`, chosen per host by
//! [`choice`]), so every machine, batch path and variant produces the same bits.
//!
//! Each function is a pure kernel, generic over [`Real`](crate::simd::Real) (`snoise3_r`,
//! ... on `f32` or on SIMD lanes, [`crate::simd`]), with an `f32` wrapper (`snoise3`, `snoise4`, `cnoise3`, `cnoise4`, and the
//! gradients `snoise3_grad`, `snoise4_grad`); [`batch`] has the slice versions, run with
//! SIMD chosen at run time.

pub mod batch;
pub mod choice;
mod classic3;
mod classic4;
mod common;
mod map;
mod simplex3;
mod simplex4;

pub use classic3::{cnoise3, cnoise3_r};
pub use classic4::{cnoise4, cnoise4_r};
pub use simplex3::{
    snoise3, snoise3_grad, snoise3_grad_r, snoise3_r, snoise3_simplex, snoise3_webgl,
};
pub use simplex4::{SNOISE4_TAYLOR, snoise4, snoise4_grad, snoise4_grad_r, snoise4_r};
