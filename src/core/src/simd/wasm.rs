//! The explicit WebAssembly vector for the batch paths: [`F32x4`], one `v128` of the
//! `simd128` proposal (every browser and Node 16.4+ run it), implementing [`Real`] with one
//! instruction, or a compare and a bit select, per operation.
//!
//! As for the x86 and NEON vectors, each operation is the IEEE basic operation the `f32`
//! implementation performs, so a lane computes exactly the scalar kernel's bits: `floor`,
//! `sqrt` and `div` are IEEE's, `max`/`min` are the "pseudo" ones (`pmax`, `pmin`: a
//! compare and a select, which is what `if a > b { a } else { b }` is), and nothing is
//! fused (relaxed-simd's FMA and its loose min/max would change bits). The table read loads
//! each lane's entry whole and transposes the four with shuffles.
//!
//! Built where the target enables `simd128` (`-C target-feature=+simd128`, as
//! src/web/build.sh does): WebAssembly has no run-time detection.

use super::lanes::{Real, Simd};
use std::arch::wasm32::*;
use std::ops::{Add, Mul, Neg, Sub};

/// 4 lanes in a `v128`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct F32x4(v128);

impl Add for F32x4 {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        F32x4(f32x4_add(self.0, o.0))
    }
}
impl Sub for F32x4 {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        F32x4(f32x4_sub(self.0, o.0))
    }
}
impl Mul for F32x4 {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        F32x4(f32x4_mul(self.0, o.0))
    }
}
impl Neg for F32x4 {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        F32x4(f32x4_neg(self.0))
    }
}

impl F32x4 {
    /// 1.0 where `mask`, else 0.0.
    #[inline(always)]
    fn ones(mask: v128) -> Self {
        F32x4(v128_and(mask, f32x4_splat(1.0)))
    }
}

impl Real for F32x4 {
    #[inline(always)]
    fn splat(v: f32) -> Self {
        F32x4(f32x4_splat(v))
    }
    #[inline(always)]
    fn floor(self) -> Self {
        F32x4(f32x4_floor(self.0))
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F32x4(f32x4_abs(self.0))
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        // pmax(a, b) is `if a < b { b } else { a }`: with (o, self), `self` where `self > o`.
        F32x4(f32x4_pmax(o.0, self.0))
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        // pmin(a, b) is `if b < a { b } else { a }`: with (o, self), `self` where `self < o`.
        F32x4(f32x4_pmin(o.0, self.0))
    }
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        F32x4(f32x4_div(self.0, o.0))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        F32x4(f32x4_sqrt(self.0))
    }
    #[inline(always)]
    fn ge(self, o: Self) -> Self {
        Self::ones(f32x4_ge(self.0, o.0))
    }
    #[inline(always)]
    fn gt(self, o: Self) -> Self {
        Self::ones(f32x4_gt(self.0, o.0))
    }
    #[inline(always)]
    fn select(self, a: Self, b: Self) -> Self {
        // `self != 0.0` (true for NaN, as in Rust) is "not equal to zero".
        F32x4(v128_bitselect(b.0, a.0, f32x4_eq(self.0, f32x4_splat(0.0))))
    }
    #[inline(always)]
    fn any_nonzero(self) -> bool {
        !u32x4_all_true(f32x4_eq(self.0, f32x4_splat(0.0)))
    }
    /// As on SSE and NEON: each lane's entry loaded whole and the four transposed.
    #[inline(always)]
    fn lookup<const K: usize>(self, table: &[[f32; 4]]) -> [Self; K] {
        const { assert!(K <= 4) };
        let last = Self::splat((table.len() - 1) as f32);
        // Signed: the clamped index is never negative, and the signed conversion is the cheap one.
        let i = i32x4_trunc_sat_f32x4(self.max(Self::splat(0.0)).min(last).0);
        // SAFETY: every index is in 0..=last: inside the table; an entry is 16 readable
        // bytes, and v128_load takes any alignment.
        let row =
            |lane: i32| unsafe { v128_load(table.get_unchecked(lane as usize).as_ptr().cast()) };
        let (r0, r1) = (
            row(i32x4_extract_lane::<0>(i)),
            row(i32x4_extract_lane::<1>(i)),
        );
        let (r2, r3) = (
            row(i32x4_extract_lane::<2>(i)),
            row(i32x4_extract_lane::<3>(i)),
        );
        let t0 = i32x4_shuffle::<0, 4, 1, 5>(r0, r1); // x0 x1 y0 y1
        let t1 = i32x4_shuffle::<0, 4, 1, 5>(r2, r3); // x2 x3 y2 y3
        let t2 = i32x4_shuffle::<2, 6, 3, 7>(r0, r1); // z0 z1 w0 w1
        let t3 = i32x4_shuffle::<2, 6, 3, 7>(r2, r3); // z2 z3 w2 w3
        let cols = [
            i32x4_shuffle::<0, 1, 4, 5>(t0, t1),
            i32x4_shuffle::<2, 3, 6, 7>(t0, t1),
            i32x4_shuffle::<0, 1, 4, 5>(t2, t3),
            i32x4_shuffle::<2, 3, 6, 7>(t2, t3),
        ];
        std::array::from_fn(|k| F32x4(cols[k]))
    }
}

impl Simd for F32x4 {
    const LANES: usize = 4;
    #[inline(always)]
    fn from_slice(src: &[f32]) -> Self {
        let src: &[f32; 4] = src.try_into().unwrap();
        // SAFETY: `src` is 16 readable bytes; v128_load takes any alignment.
        F32x4(unsafe { v128_load(src.as_ptr().cast()) })
    }
    #[inline(always)]
    fn write_to(self, dst: &mut [f32]) {
        let dst: &mut [f32; 4] = dst.try_into().unwrap();
        // SAFETY: `dst` is 16 writable bytes; v128_store takes any alignment.
        unsafe { v128_store(dst.as_mut_ptr().cast(), self.0) }
    }
}
