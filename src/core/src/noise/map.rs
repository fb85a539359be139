//! The slice kernels under the batch functions: a lane kernel mapped over
//! structure-of-arrays inputs ([`Map`]), run on a given instruction set and kernel variant
//! (the calibration's and the benchmarks' rows), and the sample inputs they time.

use super::{classic3::cnoise3_r, classic4::cnoise4_r, simplex3, simplex4};
use crate::simd::{Isa, LaneFn, Real, Simd, Variant, dispatch_variant, load_each};

pub(super) fn check_len(n: usize, lens: &[usize]) {
    assert!(
        lens.iter().all(|&l| l == n),
        "noise batch: every slice must have the same length ({n}), got {lens:?}"
    );
}

/// Applies a lane kernel to structure-of-arrays inputs, writing `OUTS` output slices.
pub(super) struct Map<'a, K, const D: usize, const OUTS: usize> {
    pub(super) inputs: [&'a [f32]; D],
    pub(super) outputs: [&'a mut [f32]; OUTS],
    pub(super) kernel: K,
}

/// A kernel from `D` coordinates to `OUTS` values, for any [`Real`].
pub(super) trait Kernel<const D: usize, const OUTS: usize> {
    fn eval<R: Real>(&self, v: [R; D]) -> [R; OUTS];
}

impl<K: Kernel<D, OUTS>, const D: usize, const OUTS: usize> LaneFn for Map<'_, K, D, OUTS> {
    type Output = ();
    #[inline(always)]
    fn call<V: Simd>(self) {
        let Map {
            inputs,
            outputs,
            kernel,
        } = self;
        // Every slice cut to the outputs' length `n` (`check_len` made them equal), so that
        // the whole vectors' reads and writes, `i + LANES <= n`, need no bounds checks in
        // the loop; the last, partial vector goes through `load` and `store`.
        let n = outputs[0].len();
        let inputs = inputs.map(|s| &s[..n]);
        let outputs = outputs.map(|s| &mut s[..n]);
        let mut i = 0;
        while i + V::LANES <= n {
            let mut v = [V::splat(0.0); D];
            for d in 0..D {
                v[d] = V::from_slice(&inputs[d][i..i + V::LANES]);
            }
            let r = kernel.eval(v);
            for o in 0..OUTS {
                r[o].write_to(&mut outputs[o][i..i + V::LANES]);
            }
            i += V::LANES;
        }
        if i < n {
            let v = load_each::<V, D>(inputs, i);
            let r = kernel.eval(v);
            for o in 0..OUTS {
                r[o].store(outputs[o], i);
            }
        }
    }
}

pub(super) struct S3;
impl Kernel<3, 1> for S3 {
    #[inline(always)]
    fn eval<R: Real>(&self, v: [R; 3]) -> [R; 1] {
        [simplex3::snoise3_r(v)]
    }
}
pub(super) struct S3Grad;
impl Kernel<3, 4> for S3Grad {
    #[inline(always)]
    fn eval<R: Real>(&self, v: [R; 3]) -> [R; 4] {
        let (n, g) = simplex3::snoise3_grad_r(v);
        [n, g[0], g[1], g[2]]
    }
}
pub(super) struct S4;
impl Kernel<4, 1> for S4 {
    #[inline(always)]
    fn eval<R: Real>(&self, v: [R; 4]) -> [R; 1] {
        [simplex4::snoise4_r(v)]
    }
}
pub(super) struct S4Grad;
impl Kernel<4, 5> for S4Grad {
    #[inline(always)]
    fn eval<R: Real>(&self, v: [R; 4]) -> [R; 5] {
        let (n, g) = simplex4::snoise4_grad_r(v);
        [n, g[0], g[1], g[2], g[3]]
    }
}
pub(super) struct C3;
impl Kernel<3, 1> for C3 {
    #[inline(always)]
    fn eval<R: Real>(&self, v: [R; 3]) -> [R; 1] {
        [cnoise3_r(v)]
    }
}

pub(super) struct C4;
impl Kernel<4, 1> for C4 {
    #[inline(always)]
    fn eval<R: Real>(&self, v: [R; 4]) -> [R; 1] {
        [cnoise4_r(v)]
    }
}

/// [`snoise3_batch`](super::batch::snoise3_batch) on instruction set `isa` (one the CPU has) as `variant`: the
/// calibration and the benchmarks' rows.
pub fn snoise3_on(isa: Isa, variant: Variant, [x, y, z]: [&[f32]; 3], out: &mut [f32]) {
    check_len(out.len(), &[x.len(), y.len(), z.len()]);
    if !out.is_empty() {
        let map = Map {
            inputs: [x, y, z],
            outputs: [out],
            kernel: S3,
        };
        dispatch_variant(isa, variant, map);
    }
}

/// [`snoise4_batch`](super::batch::snoise4_batch) on instruction set `isa` (one the CPU has) as `variant`.
pub fn snoise4_on(isa: Isa, variant: Variant, [x, y, z, w]: [&[f32]; 4], out: &mut [f32]) {
    check_len(out.len(), &[x.len(), y.len(), z.len(), w.len()]);
    if !out.is_empty() {
        let map = Map {
            inputs: [x, y, z, w],
            outputs: [out],
            kernel: S4,
        };
        dispatch_variant(isa, variant, map);
    }
}

/// `n` deterministic pseudo-random coordinates in `[-scale, scale]` (a 64-bit LCG keyed by
/// `seed`): the inputs of `planet bench`, the benchmarks and the batch tests.
pub fn sample_coords(n: usize, seed: u64, scale: f32) -> Vec<f32> {
    let mut s = seed;
    (0..n)
        .map(|_| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0) * scale
        })
        .collect()
}
