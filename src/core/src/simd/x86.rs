//! Explicit x86-64 vectors for the batch paths: [`F32x16`] (AVX-512F/DQ, one zmm register)
//! and [`F32x8`] (AVX, one ymm register), each implementing [`Real`] with one intrinsic
//! (or a compare and a mask) per operation.
//!
//! Each operation is the IEEE basic operation the `f32` implementation of [`Real`]
//! performs, so a lane computes exactly the scalar kernel's bits: `max`/`min` are
//! `vmaxps`/`vminps`, which return the second operand unless the first is greater / less,
//! as `if a > b { a } else { b }` does; floors round toward negative infinity; square
//! roots and divisions are correctly rounded; nothing is fused unless
//! [`Real::mul_add_exact`] says the product and the sum are exact.
//!
//! Safety: the intrinsics need the CPU features. Values of these types are created only
//! inside `simd::run_avx512` / `simd::run_avx2`, which run only after the features were
//! detected, and the types are private to the crate.

use super::lanes::{Real, Simd, entry_at};
use std::arch::x86_64::*;
use std::ops::{Add, Mul, Neg, Sub};

/// `_MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC`: floor, without raising exceptions.
const FLOOR: i32 = 0x09;

/// 16 lanes in a zmm register.
#[derive(Clone, Copy, Debug)]
pub(crate) struct F32x16(__m512);

/// 8 lanes in a ymm register.
#[derive(Clone, Copy, Debug)]
pub(crate) struct F32x8(__m256);

arith!(F32x16, _mm512_add_ps, _mm512_sub_ps, _mm512_mul_ps);
arith!(F32x8, _mm256_add_ps, _mm256_sub_ps, _mm256_mul_ps);

// SAFETY (every `unsafe` block below): see the module docs.
impl Real for F32x16 {
    #[inline(always)]
    fn splat(v: f32) -> Self {
        F32x16(unsafe { _mm512_set1_ps(v) })
    }
    #[inline(always)]
    fn floor(self) -> Self {
        F32x16(unsafe { _mm512_roundscale_ps::<FLOOR>(self.0) })
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F32x16(unsafe { _mm512_abs_ps(self.0) })
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        F32x16(unsafe { _mm512_max_ps(self.0, o.0) })
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        F32x16(unsafe { _mm512_min_ps(self.0, o.0) })
    }
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        F32x16(unsafe { _mm512_div_ps(self.0, o.0) })
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        F32x16(unsafe { _mm512_sqrt_ps(self.0) })
    }
    #[inline(always)]
    fn ge(self, o: Self) -> Self {
        unsafe {
            let k = _mm512_cmp_ps_mask::<_CMP_GE_OQ>(self.0, o.0);
            F32x16(_mm512_maskz_mov_ps(k, _mm512_set1_ps(1.0)))
        }
    }
    #[inline(always)]
    fn gt(self, o: Self) -> Self {
        unsafe {
            let k = _mm512_cmp_ps_mask::<_CMP_GT_OQ>(self.0, o.0);
            F32x16(_mm512_maskz_mov_ps(k, _mm512_set1_ps(1.0)))
        }
    }
    #[inline(always)]
    fn select(self, a: Self, b: Self) -> Self {
        unsafe {
            let k = _mm512_cmp_ps_mask::<_CMP_NEQ_UQ>(self.0, _mm512_setzero_ps());
            F32x16(_mm512_mask_blend_ps(k, b.0, a.0))
        }
    }
    #[inline(always)]
    fn any_nonzero(self) -> bool {
        unsafe { _mm512_cmp_ps_mask::<_CMP_NEQ_UQ>(self.0, _mm512_setzero_ps()) != 0 }
    }
    #[inline(always)]
    fn mul_add_exact(self, a: Self, b: Self) -> Self {
        F32x16(unsafe { _mm512_fmadd_ps(self.0, a.0, b.0) })
    }
    #[inline(always)]
    fn lookup<const K: usize>(self, table: &[[f32; 4]]) -> [Self; K] {
        const { assert!(K <= 4) };
        let last = Self::splat((table.len() - 1) as f32);
        let x = self.max(Self::splat(0.0)).min(last);
        let mut at = [0u32; 16];
        let mut out = [Self::splat(0.0); K];
        // As for `F32x8`: each lane's entry loaded whole (lanes l, l + 4, l + 8, l + 12
        // into one register) and the four registers transposed in their quarters.
        unsafe {
            let offsets = _mm512_slli_epi32::<4>(_mm512_cvttps_epi32(x.0));
            _mm512_storeu_si512(at.as_mut_ptr().cast(), offsets);
            // SAFETY: every index is in 0..=last: inside the table.
            let row = |l: usize| _mm_loadu_ps(entry_at(table, at[l]));
            let mut rows = [_mm512_setzero_ps(); 4];
            for (k, r) in rows.iter_mut().enumerate() {
                let v = _mm512_castps128_ps512(row(k));
                let v = _mm512_insertf32x4::<1>(v, row(k + 4));
                let v = _mm512_insertf32x4::<2>(v, row(k + 8));
                *r = _mm512_insertf32x4::<3>(v, row(k + 12));
            }
            let cols = transpose4!(
                rows,
                _mm512_unpacklo_ps,
                _mm512_unpackhi_ps,
                _mm512_shuffle_ps
            );
            for (o, c) in out.iter_mut().zip(cols) {
                o.0 = c;
            }
        }
        out
    }
}

impl Real for F32x8 {
    #[inline(always)]
    fn splat(v: f32) -> Self {
        F32x8(unsafe { _mm256_set1_ps(v) })
    }
    #[inline(always)]
    fn floor(self) -> Self {
        F32x8(unsafe { _mm256_round_ps::<FLOOR>(self.0) })
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F32x8(unsafe { _mm256_andnot_ps(_mm256_set1_ps(-0.0), self.0) })
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        F32x8(unsafe { _mm256_max_ps(self.0, o.0) })
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        F32x8(unsafe { _mm256_min_ps(self.0, o.0) })
    }
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        F32x8(unsafe { _mm256_div_ps(self.0, o.0) })
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        F32x8(unsafe { _mm256_sqrt_ps(self.0) })
    }
    #[inline(always)]
    fn ge(self, o: Self) -> Self {
        unsafe {
            let m = _mm256_cmp_ps::<_CMP_GE_OQ>(self.0, o.0);
            F32x8(_mm256_and_ps(m, _mm256_set1_ps(1.0)))
        }
    }
    #[inline(always)]
    fn gt(self, o: Self) -> Self {
        unsafe {
            let m = _mm256_cmp_ps::<_CMP_GT_OQ>(self.0, o.0);
            F32x8(_mm256_and_ps(m, _mm256_set1_ps(1.0)))
        }
    }
    #[inline(always)]
    fn select(self, a: Self, b: Self) -> Self {
        unsafe {
            let m = _mm256_cmp_ps::<_CMP_NEQ_UQ>(self.0, _mm256_setzero_ps());
            F32x8(_mm256_blendv_ps(b.0, a.0, m))
        }
    }
    #[inline(always)]
    fn any_nonzero(self) -> bool {
        unsafe {
            let m = _mm256_cmp_ps::<_CMP_NEQ_UQ>(self.0, _mm256_setzero_ps());
            _mm256_movemask_ps(m) != 0
        }
    }
    #[inline(always)]
    fn mul_add_exact(self, a: Self, b: Self) -> Self {
        F32x8(unsafe { _mm256_fmadd_ps(self.0, a.0, b.0) })
    }
    #[inline(always)]
    fn lookup<const K: usize>(self, table: &[[f32; 4]]) -> [Self; K] {
        const { assert!(K <= 4) };
        let last = Self::splat((table.len() - 1) as f32);
        let x = self.max(Self::splat(0.0)).min(last);
        let mut at = [0u32; 8];
        let mut out = [Self::splat(0.0); K];
        // Each lane's entry loaded whole (lanes l and l + 4 into one register) and the
        // four registers transposed in their halves: eight loads and seven or eight
        // shuffles, where gathers (microcoded on many cores) take one a component.
        unsafe {
            // Byte offsets, 16 an entry, as unsigned (no sign extension a lane).
            let offsets = _mm256_slli_epi32::<4>(_mm256_cvttps_epi32(x.0));
            _mm256_storeu_si256(at.as_mut_ptr().cast(), offsets);
            // SAFETY: every index is in 0..=last: inside the table.
            let row = |l: usize| entry_at(table, at[l]);
            let rows = [
                _mm256_loadu2_m128(row(4), row(0)),
                _mm256_loadu2_m128(row(5), row(1)),
                _mm256_loadu2_m128(row(6), row(2)),
                _mm256_loadu2_m128(row(7), row(3)),
            ];
            let cols = transpose4!(
                rows,
                _mm256_unpacklo_ps,
                _mm256_unpackhi_ps,
                _mm256_shuffle_ps
            );
            for (o, c) in out.iter_mut().zip(cols) {
                o.0 = c;
            }
        }
        out
    }
}

simd_io!(F32x16, 16, _mm512_loadu_ps, _mm512_storeu_ps, {
    #[inline(always)]
    fn write_points(v: [Self; 3], dst: &mut [[f32; 3]]) {
        if dst.len() != 16 {
            let [x, y, z] = [v[0].to_array(), v[1].to_array(), v[2].to_array()];
            for (l, d) in dst.iter_mut().enumerate() {
                *d = [x[l], y[l], z[l]];
            }
            return;
        }
        let out = dst.as_mut_ptr().cast::<f32>();
        for (o, [pick_xy, pick_z]) in INTERLEAVE3.iter().enumerate() {
            // SAFETY: `dst` holds 48 floats; the tables are 16 lane numbers each.
            unsafe {
                let xy = _mm512_permutex2var_ps(
                    v[0].0,
                    _mm512_loadu_si512(pick_xy.as_ptr().cast()),
                    v[1].0,
                );
                let xyz =
                    _mm512_permutex2var_ps(xy, _mm512_loadu_si512(pick_z.as_ptr().cast()), v[2].0);
                _mm512_storeu_ps(out.add(16 * o), xyz);
            }
        }
    }
    #[inline(always)]
    fn write_flags(self, dst: &mut [u8]) {
        // SAFETY: the flags are 0.0 or 1.0, so they convert to the bytes; a full `dst` holds
        // the 16 bytes stored.
        unsafe {
            let bytes = _mm512_cvtepi32_epi8(_mm512_cvttps_epi32(self.0));
            match <&mut [u8; 16]>::try_from(&mut *dst) {
                Ok(d) => _mm_storeu_si128(d.as_mut_ptr().cast(), bytes),
                Err(_) => {
                    let mut a = [0u8; 16];
                    _mm_storeu_si128(a.as_mut_ptr().cast(), bytes);
                    dst.copy_from_slice(&a[..dst.len()]);
                }
            }
        }
    }
});

/// The two `permutex2var` tables of each zmm of 16 interleaved points: output element `e`
/// is component `e % 3` of lane `e / 3`; the first table picks the x and y components
/// (from the first and second operand), the second keeps them and picks z.
const INTERLEAVE3: [[[i32; 16]; 2]; 3] = {
    let mut t = [[[0; 16]; 2]; 3];
    let mut o = 0;
    while o < 3 {
        let mut j = 0;
        while j < 16 {
            let e = 16 * o + j;
            let (component, lane) = ((e % 3) as i32, (e / 3) as i32);
            t[o][0][j] = match component {
                0 => lane,
                1 => 16 + lane,
                _ => 0,
            };
            t[o][1][j] = if component == 2 { 16 + lane } else { j as i32 };
            j += 1;
        }
        o += 1;
    }
    t
};
simd_io!(F32x8, 8, _mm256_loadu_ps, _mm256_storeu_ps);
