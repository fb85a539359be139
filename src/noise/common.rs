//! Helpers shared by the noise kernels, with GLSL's semantics in f32.

/// `1/289` rounded to f32, as the GLSL compiler folds `x * (1.0 / 289.0)`.
const INV_289: f32 = 1.0 / 289.0;

/// `floor(x)`, bit-identical to `f32::floor` for every input (signed zeros, NaN, infinities
/// included), in plain f32 arithmetic: round to nearest by adding and subtracting 2^23
/// (exact for |x| < 2^23; larger floats are integers already), then step down where that
/// rounded up. `f32::floor` is a libm call on x86-64 without SSE4.1, which made it the
/// kernels' main cost (about 30 calls per 3D sample); this compiles to a few inline
/// instructions, and vectorises.
#[inline(always)]
pub fn floor(x: f32) -> f32 {
    const TWO_23: f32 = 8_388_608.0;
    let a = x.abs();
    let r = if a < TWO_23 {
        ((a + TWO_23) - TWO_23).copysign(x)
    } else {
        x
    };
    if r > x { r - 1.0 } else { r }
}

/// `x - floor(x * (1/289)) * 289`: exact for every integer the kernels hash.
#[inline(always)]
pub fn mod289(x: f32) -> f32 {
    x - floor(x * INV_289) * 289.0
}

/// The permutation polynomial `mod289((34x + 1) x)`.
#[inline(always)]
pub fn permute(x: f32) -> f32 {
    mod289((x * 34.0 + 1.0) * x)
}

/// First-order Taylor approximation of `1/sqrt(r)` around `r = 0.7`.
/// The constants are webgl-noise's, rounded to f32 as the GLSL compiler rounds them.
#[inline(always)]
#[allow(clippy::excessive_precision)]
pub fn taylor_inv_sqrt(r: f32) -> f32 {
    1.79284291400159 - 0.85373472095314 * r
}

/// GLSL `fract`: `x - floor(x)` (may return exactly 1.0 for tiny negative `x`).
#[inline(always)]
pub fn fract(x: f32) -> f32 {
    x - floor(x)
}

/// GLSL `step(edge, x)`: 1.0 where `x >= edge`, else 0.0.
#[inline(always)]
pub fn step(edge: f32, x: f32) -> f32 {
    if x >= edge { 1.0 } else { 0.0 }
}

/// Quintic fade `t^3 (t (6t - 15) + 10)` of classic Perlin noise.
#[inline(always)]
pub fn fade(t: f32) -> f32 {
    t * t * t * (t * (t * 6.0 - 15.0) + 10.0)
}

/// GLSL `mix(a, b, t) = a + t (b - a)`.
#[inline(always)]
pub fn mix(a: f32, b: f32, t: f32) -> f32 {
    a + t * (b - a)
}

/// Mesa's association of a 3-component dot product.
#[inline(always)]
pub fn dot3(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + (a[1] * b[1] + a[2] * b[2])
}

/// Mesa's association of a 4-component dot product.
#[inline(always)]
pub fn dot4(a: [f32; 4], b: [f32; 4]) -> f32 {
    a[0] * b[0] + (a[1] * b[1] + (a[2] * b[2] + a[3] * b[3]))
}
