//! The explicit aarch64 vector for the batch paths: [`F32x4`], one NEON register,
//! implementing [`Real`] with one intrinsic (or a compare and a bit select) per operation.
//!
//! As for the x86 vectors (`simd::x86`), each operation is the IEEE basic operation the
//! `f32` implementation performs, so a lane computes exactly the scalar kernel's bits.
//! NEON's own `fmax`/`fmin` order +0 above -0, where `if a > b { a } else { b }` returns
//! the second operand, so `max`/`min` are a compare and a bit select. NEON has no gather:
//! the table read loads each lane's entry whole and transposes the four with zips.
//!
//! NEON is part of every aarch64 target Rust supports, so no detection is needed.

use super::lanes::{Real, Simd};
use std::arch::aarch64::*;
use std::ops::{Add, Mul, Neg, Sub};

/// 4 lanes in a NEON register.
#[derive(Clone, Copy, Debug)]
pub(crate) struct F32x4(float32x4_t);

// SAFETY (every `unsafe` block in this file): NEON is a baseline feature of aarch64, and
// the loads and stores stay inside the arrays and slices they are given.
impl Add for F32x4 {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        F32x4(unsafe { vaddq_f32(self.0, o.0) })
    }
}
impl Sub for F32x4 {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        F32x4(unsafe { vsubq_f32(self.0, o.0) })
    }
}
impl Mul for F32x4 {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        F32x4(unsafe { vmulq_f32(self.0, o.0) })
    }
}
impl Neg for F32x4 {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        F32x4(unsafe { vnegq_f32(self.0) })
    }
}

impl F32x4 {
    /// 1.0 where `mask`, else 0.0.
    #[inline(always)]
    fn ones(mask: uint32x4_t) -> Self {
        unsafe {
            let one = vreinterpretq_u32_f32(vdupq_n_f32(1.0));
            F32x4(vreinterpretq_f32_u32(vandq_u32(mask, one)))
        }
    }
}

impl Real for F32x4 {
    #[inline(always)]
    fn splat(v: f32) -> Self {
        F32x4(unsafe { vdupq_n_f32(v) })
    }
    #[inline(always)]
    fn floor(self) -> Self {
        F32x4(unsafe { vrndmq_f32(self.0) })
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F32x4(unsafe { vabsq_f32(self.0) })
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        F32x4(unsafe { vbslq_f32(vcgtq_f32(self.0, o.0), self.0, o.0) })
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        F32x4(unsafe { vbslq_f32(vcltq_f32(self.0, o.0), self.0, o.0) })
    }
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        F32x4(unsafe { vdivq_f32(self.0, o.0) })
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        F32x4(unsafe { vsqrtq_f32(self.0) })
    }
    #[inline(always)]
    fn ge(self, o: Self) -> Self {
        Self::ones(unsafe { vcgeq_f32(self.0, o.0) })
    }
    #[inline(always)]
    fn gt(self, o: Self) -> Self {
        Self::ones(unsafe { vcgtq_f32(self.0, o.0) })
    }
    #[inline(always)]
    fn select(self, a: Self, b: Self) -> Self {
        // `self != 0.0` (true for NaN, as in Rust) is "not equal to zero".
        F32x4(unsafe { vbslq_f32(vceqq_f32(self.0, vdupq_n_f32(0.0)), b.0, a.0) })
    }
    #[inline(always)]
    fn any_nonzero(self) -> bool {
        // Some lane's "equal to zero" mask is 0.
        unsafe { vminvq_u32(vceqq_f32(self.0, vdupq_n_f32(0.0))) == 0 }
    }
    #[inline(always)]
    fn mul_add_exact(self, a: Self, b: Self) -> Self {
        F32x4(unsafe { vfmaq_f32(b.0, self.0, a.0) })
    }
    /// As on SSE: each lane's entry loaded whole and the four transposed with zips.
    #[inline(always)]
    fn lookup<const K: usize>(self, table: &[[f32; 4]]) -> [Self; K] {
        const { assert!(K <= 4) };
        let last = Self::splat((table.len() - 1) as f32);
        let x = self.max(Self::splat(0.0)).min(last);
        let mut out = [Self::splat(0.0); K];
        unsafe {
            let i = vcvtq_u32_f32(x.0);
            // SAFETY: every index is in 0..=last: inside the table.
            let base = table.as_ptr();
            let r0 = vld1q_f32(base.add(vgetq_lane_u32::<0>(i) as usize).cast());
            let r1 = vld1q_f32(base.add(vgetq_lane_u32::<1>(i) as usize).cast());
            let r2 = vld1q_f32(base.add(vgetq_lane_u32::<2>(i) as usize).cast());
            let r3 = vld1q_f32(base.add(vgetq_lane_u32::<3>(i) as usize).cast());
            let t0 = vreinterpretq_f64_f32(vzip1q_f32(r0, r1)); // x0 x1 y0 y1
            let t1 = vreinterpretq_f64_f32(vzip1q_f32(r2, r3)); // x2 x3 y2 y3
            let t2 = vreinterpretq_f64_f32(vzip2q_f32(r0, r1)); // z0 z1 w0 w1
            let t3 = vreinterpretq_f64_f32(vzip2q_f32(r2, r3)); // z2 z3 w2 w3
            let cols = [
                vzip1q_f64(t0, t1),
                vzip2q_f64(t0, t1),
                vzip1q_f64(t2, t3),
                vzip2q_f64(t2, t3),
            ];
            for (o, c) in out.iter_mut().zip(cols) {
                o.0 = vreinterpretq_f32_f64(c);
            }
        }
        out
    }
}

impl Simd for F32x4 {
    const LANES: usize = 4;
    #[inline(always)]
    fn from_slice(src: &[f32]) -> Self {
        let src: &[f32; 4] = src.try_into().unwrap();
        F32x4(unsafe { vld1q_f32(src.as_ptr()) })
    }
    #[inline(always)]
    fn write_to(self, dst: &mut [f32]) {
        let dst: &mut [f32; 4] = dst.try_into().unwrap();
        unsafe { vst1q_f32(dst.as_mut_ptr(), self.0) }
    }
}
