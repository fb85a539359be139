//! Helpers shared by the noise kernels, with GLSL's semantics, over any [`Real`].

use super::lanes::Real;

/// `1/289` rounded to f32, as the GLSL compiler folds `x * (1.0 / 289.0)`.
const INV_289: f32 = 1.0 / 289.0;

#[inline(always)]
pub fn c<R: Real>(v: f32) -> R {
    R::splat(v)
}

/// `x - floor(x * (1/289)) * 289`: exact for every integer the kernels hash.
#[inline(always)]
pub fn mod289<R: Real>(x: R) -> R {
    x - (x * c(INV_289)).floor() * c(289.0)
}

/// How many inputs the last level of a hash can see: `-1..=578` (a `permute` result,
/// 0..=288, plus a `mod289` result, -1..=289, plus an offset of 0 or 1, for coordinates
/// below 2^22 in magnitude). Gradient tables hold one entry for each, input `x` at index
/// `x + 1`.
pub const HASH_INPUTS: usize = 580;

/// `table[k]` = the first components of `f(permute(k - 1))`, for the [`HASH_INPUTS`]: the
/// gradient tables, built with the kernels' own `f32` code, so that a read gives the
/// bits the computation gives.
pub fn hash_table<const K: usize>(f: impl Fn(f32) -> [f32; K]) -> Vec<[f32; 4]> {
    (0..HASH_INPUTS)
        .map(|k| {
            let g = f(permute(k as f32 - 1.0));
            let mut e = [0.0; 4];
            e[..K].copy_from_slice(&g);
            e
        })
        .collect()
}

/// The permutation polynomial `mod289((34x + 1) x)`.
///
/// The hashes feed it integers below 701 in magnitude (sums of two results of `mod289`
/// and an offset of 0 or 1, for any coordinate below 2^23), where `(34x + 1) x` and
/// `q * 289` are integers below 2^24: exact, so the fused forms give the unfused bits.
#[inline(always)]
pub fn permute<R: Real>(x: R) -> R {
    let p = x.mul_add_exact(c(34.0), c(1.0)) * x;
    let q = (p * c(INV_289)).floor();
    q.mul_add_exact(c(-289.0), p)
}

/// First-order Taylor approximation of `1/sqrt(r)` around `r = 0.7`.
/// The constants are webgl-noise's, rounded to f32 as the GLSL compiler rounds them.
#[inline(always)]
#[allow(clippy::excessive_precision)]
pub fn taylor_inv_sqrt<R: Real>(r: R) -> R {
    c::<R>(1.79284291400159) - c::<R>(0.85373472095314) * r
}

/// GLSL `fract`: `x - floor(x)` (may return exactly 1.0 for tiny negative `x`).
#[inline(always)]
pub fn fract<R: Real>(x: R) -> R {
    x - x.floor()
}

/// GLSL `step(edge, x)`: 1.0 where `x >= edge`, else 0.0.
#[inline(always)]
pub fn step<R: Real>(edge: R, x: R) -> R {
    x.ge(edge)
}

/// Quintic fade `t^3 (t (6t - 15) + 10)` of classic Perlin noise.
#[inline(always)]
pub fn fade<R: Real>(t: R) -> R {
    t * t * t * (t * (t * c(6.0) - c(15.0)) + c(10.0))
}

/// GLSL `mix(a, b, t) = a + t (b - a)`.
#[inline(always)]
pub fn mix<R: Real>(a: R, b: R, t: R) -> R {
    a + t * (b - a)
}

/// Mesa's association of a 3-component dot product.
#[inline(always)]
pub fn dot3<R: Real>(a: [R; 3], b: [R; 3]) -> R {
    a[0] * b[0] + (a[1] * b[1] + a[2] * b[2])
}

/// Mesa's association of a 4-component dot product.
#[inline(always)]
pub fn dot4<R: Real>(a: [R; 4], b: [R; 4]) -> R {
    a[0] * b[0] + (a[1] * b[1] + (a[2] * b[2] + a[3] * b[3]))
}
