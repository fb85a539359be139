//! Slice versions of the noise kernels: structure-of-arrays in, one output slice out.
//!
//! Each is a plain loop over the scalar kernel; the kernels are branch-free enough for the
//! compiler to vectorise, and because Rust never contracts `a * b + c` into an FMA, any
//! vector code gives the same bits as the scalar kernel.

use super::{cnoise3, snoise3, snoise3_grad, snoise4, snoise4_grad};

fn check_len(n: usize, lens: &[usize]) {
    assert!(
        lens.iter().all(|&l| l == n),
        "noise batch: every slice must have the same length ({n}), got {lens:?}"
    );
}

/// `out[i] = snoise3(x[i], y[i], z[i])`.
pub fn snoise3_batch(x: &[f32], y: &[f32], z: &[f32], out: &mut [f32]) {
    check_len(out.len(), &[x.len(), y.len(), z.len()]);
    for i in 0..out.len() {
        out[i] = snoise3([x[i], y[i], z[i]]);
    }
}

/// `out[i] = snoise3(...)` and `grad[i] = d snoise3 / dv`.
pub fn snoise3_grad_batch(x: &[f32], y: &[f32], z: &[f32], out: &mut [f32], grad: &mut [[f32; 3]]) {
    check_len(out.len(), &[x.len(), y.len(), z.len(), grad.len()]);
    for i in 0..out.len() {
        (out[i], grad[i]) = snoise3_grad([x[i], y[i], z[i]]);
    }
}

/// `out[i] = snoise4(x[i], y[i], z[i], w[i])`.
pub fn snoise4_batch(x: &[f32], y: &[f32], z: &[f32], w: &[f32], out: &mut [f32]) {
    check_len(out.len(), &[x.len(), y.len(), z.len(), w.len()]);
    for i in 0..out.len() {
        out[i] = snoise4([x[i], y[i], z[i], w[i]]);
    }
}

/// `out[i] = snoise4(...)` and `grad[i] = d snoise4 / dv`.
pub fn snoise4_grad_batch(
    x: &[f32],
    y: &[f32],
    z: &[f32],
    w: &[f32],
    out: &mut [f32],
    grad: &mut [[f32; 4]],
) {
    check_len(out.len(), &[x.len(), y.len(), z.len(), w.len(), grad.len()]);
    for i in 0..out.len() {
        (out[i], grad[i]) = snoise4_grad([x[i], y[i], z[i], w[i]]);
    }
}

/// `out[i] = cnoise3(x[i], y[i], z[i])`.
pub fn cnoise3_batch(x: &[f32], y: &[f32], z: &[f32], out: &mut [f32]) {
    check_len(out.len(), &[x.len(), y.len(), z.len()]);
    for i in 0..out.len() {
        out[i] = cnoise3([x[i], y[i], z[i]]);
    }
}
