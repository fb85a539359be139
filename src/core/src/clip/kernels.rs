//! The cut's lane kernels: the cut points ([`CutRun`]) and the kept vertices' displacement ([`KeptRun`]).
//!
//! Where an edge crosses the limit, the cut point is found on the base sphere's arc by the
//! Illinois variant of regula falsi (Dowell and Jarratt, BIT 11, 1971) on the true field,
//! so the cut lies on the iso-line itself rather than on a linear guess; `ROOT_STEPS` was
//! tuned on the default clouds (PERFORMANCE.md, "Cloud cut"). A group of lanes stops as
//! soon as all have converged (`ROOT_TOLERANCE`): the steps left would change none of
//! their bits.

use super::IsoSurface;
use crate::simd::{LaneFn, Real, Simd, gather_each, gather3_by, to_arrays};

const ROOT_STEPS: usize = 8;
/// A lane has converged when its level is this close to the limit, just above the f32
/// noise's own rounding (PERFORMANCE.md, "Cloud cut"). A level error of
/// 1e-6 moves a cut point by 1e-6 / |f(a) - f(b)| of its edge `a -> b`.
const ROOT_TOLERANCE: f32 = 1e-6;

#[inline(always)]
fn lerp_unit<R: Real>(a: [R; 3], b: [R; 3], t: R) -> [R; 3] {
    let v = [
        a[0] + t * (b[0] - a[0]),
        a[1] + t * (b[1] - a[1]),
        a[2] + t * (b[2] - a[2]),
    ];
    let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    [v[0].div(len), v[1].div(len), v[2].div(len)]
}

/// The parameter `t` in [0, 1] along arc `a -> b` where the field reaches `limit`, given
/// the values `fa = va - limit >= 0 > fb` (or the other way round) at the ends. Written
/// with masks so that lanes converge independently (a lane that has converged keeps its
/// `t`); once all have, the steps left would change no bit, and are skipped.
#[inline(always)]
fn root<R: Simd>(field: &impl IsoSurface, a: [R; 3], b: [R; 3], fa: R, fb: R, limit: R) -> R {
    let (zero, one, half) = (R::splat(0.0), R::splat(1.0), R::splat(0.5));
    let (mut t0, mut t1) = (zero, one);
    let (mut f0, mut f1) = (fa, fb);
    // side: +1 after the last step replaced t1, -1 after it replaced t0, 0 at first.
    let mut side = zero;
    let mut t = f0.div(f0 - f1);
    let mut done = zero;
    for _ in 0..ROOT_STEPS {
        let ft = field.level(lerp_unit(a, b, t)) - limit;
        done = done.max(R::splat(ROOT_TOLERANCE).gt(ft.abs()));
        let pos_t = ft.gt(zero);
        let pos_0 = f0.gt(zero);
        let same = one - (pos_t - pos_0).abs();
        // Same sign as f0: replace the t0 end; halve f1 if t0 was also replaced last time.
        let halve_f1 = same * R::splat(-1.0).ge(side);
        let halve_f0 = (one - same) * side.ge(one);
        let nt0 = same.select(t, t0);
        let nf0 = same.select(ft, halve_f0.select(f0 * half, f0));
        let nt1 = same.select(t1, t);
        let nf1 = same.select(halve_f1.select(f1 * half, f1), ft);
        let nside = same.select(-one, one);
        let nt = (nf1 * nt0 - nf0 * nt1).div(nf1 - nf0);
        t0 = done.select(t0, nt0);
        f0 = done.select(f0, nf0);
        t1 = done.select(t1, nt1);
        f1 = done.select(f1, nf1);
        side = done.select(side, nside);
        t = done.select(t, nt);
        if done.to_array()[..R::LANES].iter().all(|&d| d != 0.0) {
            break;
        }
    }
    t.max(zero).min(one)
}

/// A crossing edge: from its inside vertex to its outside vertex.
#[derive(Clone, Copy)]
pub(super) struct Crossing {
    pub(super) inside: u32,
    pub(super) outside: u32,
}

/// A cut point: position, exact normal and the parameter along its edge; and the
/// displaced position of its edge's inside end (for the sliver test of pass 4, which then
/// needs no displaced mesh).
#[derive(Clone, Copy, Default)]
pub(super) struct CutPoint {
    pub(super) q: [f32; 3],
    pub(super) n: [f32; 3],
    pub(super) t: f32,
    pub(super) inner: [f32; 3],
}

/// Cut points of a run of crossings, in lanes.
pub(super) struct CutRun<'a, F> {
    pub(super) field: &'a F,
    pub(super) dirs: &'a [[f32; 3]],
    pub(super) limit: f32,
    pub(super) edges: &'a [Crossing],
    pub(super) out: &'a mut [CutPoint],
}

impl<F: IsoSurface> LaneFn for CutRun<'_, F> {
    type Output = ();
    #[inline(always)]
    fn call<V: Simd>(self) {
        let n = self.edges.len();
        let limit = V::splat(self.limit);
        let mut i = 0;
        while i < n {
            let e = |l: usize| self.edges[(i + l).min(n - 1)];
            let a: [V; 3] = gather3_by(self.dirs, |l| e(l).inside);
            let b: [V; 3] = gather3_by(self.dirs, |l| e(l).outside);
            // The ends' levels (pass 1 decided most vertices' sides without them).
            let (fa, fb) = (self.field.level(a) - limit, self.field.level(b) - limit);
            let t = root(self.field, a, b, fa, fb, limit);
            let (q, nrm) = self.field.point(lerp_unit(a, b, t));
            let (inner, _) = self.field.point(a);
            let [q, nrm, inner] = [to_arrays(q), to_arrays(nrm), to_arrays(inner)];
            let t = t.to_array();
            for l in 0..V::LANES.min(n - i) {
                self.out[i + l] = CutPoint {
                    q: [q[0][l], q[1][l], q[2][l]],
                    n: [nrm[0][l], nrm[1][l], nrm[2][l]],
                    t: t[l],
                    inner: [inner[0][l], inner[1][l], inner[2][l]],
                };
            }
            i += V::LANES;
        }
    }
}

/// The displaced positions and exact normals of kept vertices, in lanes.
pub(super) struct KeptRun<'a, F> {
    pub(super) field: &'a F,
    pub(super) columns: [&'a [f32]; 3],
    pub(super) ids: &'a [u32],
    pub(super) positions: &'a mut [[f32; 3]],
    pub(super) normals: &'a mut [[f32; 3]],
}

impl<F: IsoSurface> LaneFn for KeptRun<'_, F> {
    type Output = ();
    #[inline(always)]
    fn call<V: Simd>(self) {
        let n = self.ids.len();
        let mut i = 0;
        while i < n {
            let dir: [V; 3] = gather_each(self.columns, |l| self.ids[(i + l).min(n - 1)]);
            let (q, nrm) = self.field.point(dir);
            let k = V::LANES.min(n - i);
            V::write_points(q, &mut self.positions[i..i + k]);
            V::write_points(nrm, &mut self.normals[i..i + k]);
            i += V::LANES;
        }
    }
}

/// Cut points, and kept vertices displaced, per parallel run.
pub(super) const CUT_RUN: usize = 256;
