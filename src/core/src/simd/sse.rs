//! The explicit x86-64 128-bit vectors: [`F32x4`], one xmm register, for CPUs without
//! AVX2: `F32x4<false>` in SSE2 (the baseline: part of every x86-64 CPU, so no detection
//! is needed) and `F32x4<true>` in SSE4.1 (created only inside `simd::run_sse41`, after
//! detection).
//!
//! As for the AVX vectors (`x86`), each operation is the IEEE basic operation the `f32`
//! implementation of [`Real`] performs, so a lane computes exactly the scalar kernel's
//! bits. SSE2 has no rounding instruction and no blend, so there `floor` goes through the
//! integers (10 instructions) and `select` is and / andnot / or; SSE4.1 has both
//! (`roundps`, `blendvps`), which the kernels' 12 to 50 floors a sample and the hash's
//! selects use. `maxps` / `minps` return the second operand unless the first is greater /
//! less, as `if a > b { a } else { b }` does. SSE has no gather: the table read loads
//! each lane's entry whole and transposes the four (`transpose4!`).
//!
//! Why explicit intrinsics rather than the portable [`Lanes<4>`](super::Lanes): the
//! portable vector is a loop over its lanes in every operation, and a kernel inlined into
//! one batch function holds thousands of those loops, which LLVM's loop passes
//! (rotation, full unrolling) handle in time that grows with the function: the baseline
//! paths took most of the crate's release build (PERFORMANCE.md, "Build and CI time").

use super::lanes::{Real, Simd, entry_at};
use std::arch::x86_64::*;
use std::ops::{Add, Mul, Neg, Sub};

/// 4 lanes in an xmm register; `SSE41`: whether SSE4.1's `roundps` and `blendvps` may be
/// used.
#[derive(Clone, Copy, Debug)]
pub(crate) struct F32x4<const SSE41: bool>(__m128);

// SAFETY (every `unsafe` block in this file): SSE2 is a baseline feature of x86-64; the
// SSE4.1 instructions run only in `F32x4<true>`, which exists only inside
// `simd::run_sse41`, after the feature was detected; the loads and stores stay inside the
// arrays and slices they are given.
arith!(F32x4<false>, _mm_add_ps, _mm_sub_ps, _mm_mul_ps);
arith!(F32x4<true>, _mm_add_ps, _mm_sub_ps, _mm_mul_ps);

/// `a` where `mask` is all ones, else `b`.
#[inline(always)]
fn blend<const SSE41: bool>(mask: __m128, a: __m128, b: __m128) -> __m128 {
    if SSE41 {
        unsafe { _mm_blendv_ps(b, a, mask) }
    } else {
        unsafe { _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b)) }
    }
}

impl<const SSE41: bool> Real for F32x4<SSE41>
where
    Self: Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self>,
{
    #[inline(always)]
    fn splat(v: f32) -> Self {
        F32x4(unsafe { _mm_set1_ps(v) })
    }
    /// SSE4.1's `roundps` toward negative infinity. In SSE2, 10 instructions: truncate
    /// through the integers (`cvttps2dq`, `cvtdq2ps`: exact for |x| < 2^31, since larger
    /// than 2^23 a float is an integer already), one less where that rounded up (x negative
    /// and not an integer); then x itself where the conversion gave 0x8000_0000 (|x| >= 2^31,
    /// infinities and NaN, and -2^31, an integer) and x's sign elsewhere (which keeps -0.0;
    /// a negative x's floor is negative already).
    #[inline(always)]
    fn floor(self) -> Self {
        if SSE41 {
            return F32x4(unsafe { _mm_floor_ps(self.0) });
        }
        unsafe {
            let x = self.0;
            let int = _mm_cvttps_epi32(x);
            let t = _mm_cvtepi32_ps(int);
            let up = _mm_and_ps(_mm_cmpgt_ps(t, x), _mm_set1_ps(1.0));
            let r = _mm_sub_ps(t, up);
            let big = _mm_castsi128_ps(_mm_cmpeq_epi32(int, _mm_set1_epi32(i32::MIN)));
            // x where big, x's sign bit elsewhere; r where not big.
            let from_x = _mm_and_ps(x, _mm_or_ps(big, _mm_set1_ps(-0.0)));
            F32x4(_mm_or_ps(from_x, _mm_andnot_ps(big, r)))
        }
    }
    /// In SSE2, 6 instructions: the truncation through the integers, which is the floor of a
    /// non-negative x below 2^31, and x itself where the conversion gave 0x8000_0000 (x >=
    /// 2^31, infinity and NaN). (A negative x would truncate toward zero.)
    #[inline(always)]
    fn floor_nonneg(self) -> Self {
        if SSE41 {
            return self.floor();
        }
        unsafe {
            let x = self.0;
            let int = _mm_cvttps_epi32(x);
            let big = _mm_castsi128_ps(_mm_cmpeq_epi32(int, _mm_set1_epi32(i32::MIN)));
            F32x4(blend::<false>(big, x, _mm_cvtepi32_ps(int)))
        }
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F32x4(unsafe { _mm_andnot_ps(_mm_set1_ps(-0.0), self.0) })
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        F32x4(unsafe { _mm_max_ps(self.0, o.0) })
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        F32x4(unsafe { _mm_min_ps(self.0, o.0) })
    }
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        F32x4(unsafe { _mm_div_ps(self.0, o.0) })
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        F32x4(unsafe { _mm_sqrt_ps(self.0) })
    }
    #[inline(always)]
    fn ge(self, o: Self) -> Self {
        F32x4(unsafe { _mm_and_ps(_mm_cmpge_ps(self.0, o.0), _mm_set1_ps(1.0)) })
    }
    #[inline(always)]
    fn gt(self, o: Self) -> Self {
        F32x4(unsafe { _mm_and_ps(_mm_cmpgt_ps(self.0, o.0), _mm_set1_ps(1.0)) })
    }
    /// `a` where `self != 0.0` (NaN included, as in Rust), else `b`.
    #[inline(always)]
    fn select(self, a: Self, b: Self) -> Self {
        F32x4(blend::<SSE41>(
            unsafe { _mm_cmpneq_ps(self.0, _mm_setzero_ps()) },
            a.0,
            b.0,
        ))
    }
    #[inline(always)]
    fn any_nonzero(self) -> bool {
        unsafe { _mm_movemask_ps(_mm_cmpneq_ps(self.0, _mm_setzero_ps())) != 0 }
    }
    /// Four row loads and a transpose: SSE has no gather, and reading the rows whole (one
    /// load an entry) and transposing them in registers (seven or eight shuffles,
    /// `transpose4!`) beat reading each component into its lane (PERFORMANCE.md, "Table
    /// reads without gathers").
    #[inline(always)]
    fn lookup<const K: usize>(self, table: &[[f32; 4]]) -> [Self; K] {
        const { assert!(K <= 4) };
        let last = Self::splat((table.len() - 1) as f32);
        let x = self.max(Self::splat(0.0)).min(last);
        let mut at = [0u32; 4];
        let mut out = [Self::splat(0.0); K];
        unsafe {
            // Byte offsets, 16 an entry, as unsigned (no sign extension a lane).
            let offsets = _mm_slli_epi32::<4>(_mm_cvttps_epi32(x.0));
            _mm_storeu_si128(at.as_mut_ptr().cast(), offsets);
            // SAFETY: every index is in 0..=last: inside the table.
            let row = |l: usize| entry_at(table, at[l]);
            let rows = [
                _mm_loadu_ps(row(0)),
                _mm_loadu_ps(row(1)),
                _mm_loadu_ps(row(2)),
                _mm_loadu_ps(row(3)),
            ];
            let cols = transpose4!(rows, _mm_unpacklo_ps, _mm_unpackhi_ps, _mm_shuffle_ps);
            for (o, c) in out.iter_mut().zip(cols) {
                o.0 = c;
            }
        }
        out
    }
}

simd_io!(F32x4<false>, 4, _mm_loadu_ps, _mm_storeu_ps);
simd_io!(F32x4<true>, 4, _mm_loadu_ps, _mm_storeu_ps);
