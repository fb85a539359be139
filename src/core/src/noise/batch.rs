//! Slice versions of the noise kernels: each runs its kernel in SIMD lanes on the
//! instruction set `crate::simd::dispatch` chose (the simplex kernels as the variant
//! [`super::choice`] chose), and gives the scalar kernel's bits.

use super::choice::{self, Family};
use super::map::{C3, C4, Map, S3, S3Grad, S4, S4Grad, check_len};
pub use super::map::{sample_coords, snoise3_on, snoise4_on};
use crate::simd::dispatch;

/// `out[i] = snoise3(x[i], y[i], z[i])`.
pub fn snoise3_batch(x: &[f32], y: &[f32], z: &[f32], out: &mut [f32]) {
    check_len(out.len(), &[x.len(), y.len(), z.len()]);
    if !out.is_empty() {
        choice::run_chosen(
            Family::Simplex3,
            Map {
                inputs: [x, y, z],
                outputs: [out],
                kernel: S3,
            },
        );
    }
}

/// `out[i] = snoise3(...)` and `(gx, gy, gz)[i] = d snoise3 / dv`.
pub fn snoise3_grad_batch(
    x: &[f32],
    y: &[f32],
    z: &[f32],
    out: &mut [f32],
    [gx, gy, gz]: [&mut [f32]; 3],
) {
    check_len(
        out.len(),
        &[x.len(), y.len(), z.len(), gx.len(), gy.len(), gz.len()],
    );
    if !out.is_empty() {
        choice::run_chosen(
            Family::Simplex3,
            Map {
                inputs: [x, y, z],
                outputs: [out, gx, gy, gz],
                kernel: S3Grad,
            },
        );
    }
}

/// `out[i] = snoise4(x[i], y[i], z[i], w[i])`.
pub fn snoise4_batch(x: &[f32], y: &[f32], z: &[f32], w: &[f32], out: &mut [f32]) {
    check_len(out.len(), &[x.len(), y.len(), z.len(), w.len()]);
    if !out.is_empty() {
        choice::run_chosen(
            Family::Simplex4,
            Map {
                inputs: [x, y, z, w],
                outputs: [out],
                kernel: S4,
            },
        );
    }
}

/// `out[i] = snoise4(...)` and `(gx, gy, gz, gw)[i] = d snoise4 / dv`.
pub fn snoise4_grad_batch(
    [x, y, z, w]: [&[f32]; 4],
    out: &mut [f32],
    [gx, gy, gz, gw]: [&mut [f32]; 4],
) {
    check_len(
        out.len(),
        &[
            x.len(),
            y.len(),
            z.len(),
            w.len(),
            gx.len(),
            gy.len(),
            gz.len(),
            gw.len(),
        ],
    );
    if !out.is_empty() {
        choice::run_chosen(
            Family::Simplex4,
            Map {
                inputs: [x, y, z, w],
                outputs: [out, gx, gy, gz, gw],
                kernel: S4Grad,
            },
        );
    }
}

/// `out[i] = cnoise4(x[i], y[i], z[i], w[i])`.
pub fn cnoise4_batch(x: &[f32], y: &[f32], z: &[f32], w: &[f32], out: &mut [f32]) {
    check_len(out.len(), &[x.len(), y.len(), z.len(), w.len()]);
    if !out.is_empty() {
        dispatch(Map {
            inputs: [x, y, z, w],
            outputs: [out],
            kernel: C4,
        });
    }
}

/// `out[i] = cnoise3(x[i], y[i], z[i])`.
pub fn cnoise3_batch(x: &[f32], y: &[f32], z: &[f32], out: &mut [f32]) {
    check_len(out.len(), &[x.len(), y.len(), z.len()]);
    if !out.is_empty() {
        dispatch(Map {
            inputs: [x, y, z],
            outputs: [out],
            kernel: C3,
        });
    }
}
