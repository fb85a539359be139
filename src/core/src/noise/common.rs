//! Helpers shared by the noise kernels, with GLSL's semantics, over any [`Real`].

use crate::simd::Real;

/// `1/289` rounded to f32, as the GLSL compiler folds `x * (1.0 / 289.0)`.
const INV_289: f32 = 1.0 / 289.0;

#[inline(always)]
pub(crate) fn c<R: Real>(v: f32) -> R {
    R::splat(v)
}

/// `x - floor(x * (1/289)) * 289`: exact for every integer the kernels hash.
#[inline(always)]
pub(crate) fn mod289<R: Real>(x: R) -> R {
    x - (x * c(INV_289)).floor() * c(289.0)
}

/// How many inputs the last level of a hash can see: `-1..=578` (a `permute` result,
/// 0..=288, plus a `mod289` result, -1..=289, plus an offset of 0 or 1, for coordinates
/// below 2^22 in magnitude). Gradient tables hold one entry for each, input `x` at index
/// `x + 1`.
pub(crate) const HASH_INPUTS: usize = 580;

/// `table[k]` = the first components of `f(permute(k - 1))`, for the [`HASH_INPUTS`]: the
/// gradient tables, built with the kernels' own `f32` code, so that a read gives the
/// bits the computation gives.
/// A fixed-size array, so that the kernels' reads know its length and address.
pub(crate) fn hash_table<const K: usize>(f: impl Fn(f32) -> [f32; K]) -> [[f32; 4]; HASH_INPUTS] {
    std::array::from_fn(|k| {
        let g = f(permute(k as f32 - 1.0));
        let mut e = [0.0; 4];
        e[..K].copy_from_slice(&g);
        e
    })
}

/// The permutation polynomial `mod289((34x + 1) x)`.
///
/// The hashes feed it integers in `-1..=578` (see [`HASH_INPUTS`]), and up to 701
/// `(34x + 1) x` and `q * 289` are integers below 2^24: exact, so the fused forms give the
/// unfused bits.
///
/// For any kernel input, the coordinates past 2^22 included, `x` is an integer (never
/// -0.0), an infinity or NaN: a sum of `mod289` results (`x - floor(x / 289) * 289`, of an
/// integer `floor`: an integer, +0.0 where the difference is zero), `permute` results (the
/// same form) and offsets 0 or 1. So `(34x + 1) x` is +0.0 (x = 0), positive (34x + 1 and x
/// have one sign), +inf or NaN, and the quotient's floor is a [`Real::floor_nonneg`].
#[inline(always)]
pub(crate) fn permute<R: Real>(x: R) -> R {
    let p = x.mul_add_exact(c(34.0), c(1.0)) * x;
    let q = (p * c(INV_289)).floor_nonneg();
    q.mul_add_exact(c(-289.0), p)
}

/// `permute(x) + s`, for `s` a sum of hash values (an integer, never -0.0), computed as
/// `(p + s) - 289 q` for `p - 289 q`: for the hashes' inputs every term is an integer
/// below 2^24, so this is exact and gives the bits of `permute(x) + s`, with the addition
/// beside the quotient instead of after it, off the chain each level of the hash waits
/// for. Like `permute`'s, its values are integers (never -0.0), infinities or NaN for
/// any input.
#[inline(always)]
pub(crate) fn permute_add<R: Real>(x: R, s: R) -> R {
    let p = x.mul_add_exact(c(34.0), c(1.0)) * x;
    let q = (p * c(INV_289)).floor_nonneg();
    q.mul_add_exact(c(-289.0), p + s)
}

/// First-order Taylor approximation of `1/sqrt(r)` around `r = 0.7`.
/// The constants are webgl-noise's, rounded to f32 as the GLSL compiler rounds them.
#[inline(always)]
#[allow(clippy::excessive_precision)]
pub(crate) fn taylor_inv_sqrt<R: Real>(r: R) -> R {
    c::<R>(1.79284291400159) - c::<R>(0.85373472095314) * r
}

/// GLSL `fract`: `x - floor(x)` (may return exactly 1.0 for tiny negative `x`).
#[inline(always)]
pub(crate) fn fract<R: Real>(x: R) -> R {
    x - x.floor()
}

/// GLSL `step(edge, x)`: 1.0 where `x >= edge`, else 0.0.
#[inline(always)]
pub(crate) fn step<R: Real>(edge: R, x: R) -> R {
    x.ge(edge)
}

/// Quintic fade `t^3 (t (6t - 15) + 10)` of classic Perlin noise.
#[inline(always)]
pub(crate) fn fade<R: Real>(t: R) -> R {
    t * t * t * (t * (t * c(6.0) - c(15.0)) + c(10.0))
}

/// GLSL `mix(a, b, t) = a + t (b - a)`.
#[inline(always)]
pub(crate) fn mix<R: Real>(a: R, b: R, t: R) -> R {
    a + t * (b - a)
}

/// Mesa's association of a 3-component dot product.
#[inline(always)]
pub(crate) fn dot3<R: Real>(a: [R; 3], b: [R; 3]) -> R {
    a[0] * b[0] + (a[1] * b[1] + a[2] * b[2])
}

/// Mesa's association of a 4-component dot product.
#[inline(always)]
pub(crate) fn dot4<R: Real>(a: [R; 4], b: [R; 4]) -> R {
    a[0] * b[0] + (a[1] * b[1] + (a[2] * b[2] + a[3] * b[3]))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The facts the fused hash and the gradient tables rest on.
    #[test]
    fn hash_inputs_stay_where_the_hash_is_exact() {
        // mod289 of every integer below 2^23 in magnitude (the skewed cell of any
        // coordinate below 2^22) lies in -1..=289 (in fact 0..=289).
        let mut i = -(1i32 << 23);
        while i < 1 << 23 {
            let m = mod289(i as f32);
            assert!((-1.0..=289.0).contains(&m), "mod289({i}) = {m}");
            i += 1;
        }
        // So a hash input, permute result + mod289 result + 0 or 1, is in -1..=578:
        // (34x + 1) x stays below 2^24 (exact) and permute stays in 0..=288.
        for x in -1..HASH_INPUTS as i32 - 1 {
            let x = x as f32;
            let p = (x * 34.0 + 1.0) * x;
            assert!(p < (1 << 24) as f32, "(34x + 1)x at {x}");
            let h = permute(x);
            assert!((0.0..=288.0).contains(&h), "permute({x}) = {h}");
            assert_eq!(h.fract(), 0.0);
            // A level's sum, permute + mod289 + offset, in -1..=291: permute_add adds it
            // exactly.
            for s in -1..=291 {
                let s = s as f32;
                assert_eq!(permute_add(x, s).to_bits(), (h + s).to_bits(), "{x} + {s}");
            }
        }
    }

    /// What `permute`'s use of `floor_nonneg` rests on, for any input, past 2^22
    /// included: `mod289` and `permute` take integers (never -0.0; `mod289` also the
    /// skewed cell's -0.0), infinities and NaN to the same, and permute's quotient is then
    /// +0.0 or more, or NaN (fused or not).
    #[test]
    fn permutes_quotient_is_never_negative() {
        let mut ints = vec![0.0f32, f32::INFINITY, f32::NEG_INFINITY, f32::NAN];
        for k in 0..=127 {
            for odd in [1.0f32, 3.0, 5.0, 7.0, 9.0] {
                let v = odd * 2f32.powi(k);
                ints.extend([v, -v, v + 1.0, -v - 1.0, v - 1.0, 1.0 - v]);
            }
        }
        ints.extend((-1..600).map(|i| i as f32));
        let ints: Vec<f32> = ints
            .into_iter()
            .filter(|x| !x.is_finite() || x.fract() == 0.0)
            .collect();
        let integer_or_special = |x: f32, what: &str, of: f32| {
            assert!(
                x.is_nan() || x.is_infinite() || x.fract() == 0.0,
                "{what}({of}) = {x}"
            );
            assert!(x.to_bits() != (-0.0f32).to_bits(), "{what}({of}) = -0");
        };
        for &x in ints.iter().chain([-0.0f32].iter()) {
            integer_or_special(mod289(x), "mod289", x);
        }
        for &x in &ints {
            integer_or_special(permute(x), "permute", x);
            for s in [0.0, 1.0, 289.0, 290.0, 580.0, 1e9, f32::INFINITY, f32::NAN] {
                integer_or_special(permute_add(x, s), "permute_add", x);
            }
            for p in [(x * 34.0 + 1.0) * x, x.mul_add(34.0, 1.0) * x] {
                let q = p * INV_289;
                assert!(q.is_nan() || q.is_sign_positive(), "quotient {q} at {x}");
            }
        }
        assert_eq!(HASH_INPUTS as f32 - 2.0, 288.0 + 289.0 + 1.0);
    }
}
