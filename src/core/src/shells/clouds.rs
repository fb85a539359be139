//! The cloud shell: 4D simplex noise `f` on the radius-(R + 50) sphere, pushed out by
//! `f * cloud_height`, kept only where `f >= cloud_limit` and cut cleanly along the
//! iso-line `f = cloud_limit` (see `clip`; the cut is made in `build`).

use super::field::{RadialField, Sample, exact_normal};
use super::looping::{Fade, TimeInputs};
use super::{CLOUD_RADIUS, seed_offset};
use crate::clip::{IsoSurface, TaylorBound};
use crate::noise::choice::Family;
use crate::noise::{SNOISE4_TAYLOR, snoise4_grad_r, snoise4_r};
use crate::params::Params;
use crate::simd::{Real, splat_each};

/// `f(p) = S4(cv (p, tau ca))`, displacement `f ch`.
#[derive(Clone, Debug)]
pub struct CloudField {
    /// `cv`, the cloud noise's spatial frequency.
    pub variation: f32,
    /// `tau ca`, the noise's fourth coordinate before the `cv` scale.
    pub w: f32,
    /// `ch`, how far `f` pushes the shell out.
    pub height: f32,
    /// The seed's offset of the 4D noise input.
    pub offset: [f32; 4],
    /// The loop's cross-fade (`Params::loop_period`), if looping: its times are `tau`s,
    /// scaled by `ca` like `w`.
    pub(crate) fade: Option<Fade>,
    /// `ca`, for the fade's times.
    pub animation: f32,
}

impl CloudField {
    pub fn new(params: &Params) -> CloudField {
        CloudField {
            variation: params.cloud_variation,
            w: params.time * params.cloud_animation,
            height: params.cloud_height,
            offset: seed_offset::<4>(params.seed, 2),
            fade: Fade::new(params.time, params.loop_period),
            animation: params.cloud_animation,
        }
    }

    /// The cloud noise `f` and its 3D gradient at base point `p`.
    pub fn cover_grad(&self, p: [f32; 3]) -> (f32, [f32; 3]) {
        self.cover_grad_r(p)
    }

    /// The time coordinates of the cloud noise, `cv (tau ca)` (of each window when
    /// looping).
    pub fn time_inputs(&self) -> TimeInputs {
        let (cv, ca) = (self.variation, self.animation);
        TimeInputs::new(cv * self.w, self.fade, |tau| cv * (tau * ca))
    }

    /// The 4D noise input of base point `p` at time coordinate `w` (of
    /// [`CloudField::time_inputs`]).
    #[inline(always)]
    fn input<R: Real>(&self, p: [R; 3], w: f32) -> [R; 4] {
        let cv = R::splat(self.variation);
        let o: [R; _] = splat_each(self.offset);
        let w = R::splat(w);
        [
            cv * p[0] + o[0],
            cv * p[1] + o[1],
            cv * p[2] + o[2],
            w + o[3],
        ]
    }

    /// [`CloudField::cover_grad`] over any [`Real`].
    #[inline(always)]
    pub(crate) fn cover_grad_r<R: Real>(&self, p: [R; 3]) -> (R, [R; 3]) {
        let cv = R::splat(self.variation);
        let t = self.time_inputs();
        let (f, g) = match self.fade {
            None => snoise4_grad_r(self.input(p, t.w[0])),
            Some(_) => {
                let (fa, ga) = snoise4_grad_r(self.input(p, t.w[0]));
                let (fb, gb) = snoise4_grad_r(self.input(p, t.w[1]));
                let (a, b) = (R::splat(t.weights[0]), R::splat(t.weights[1]));
                (
                    a * fa + b * fb,
                    [
                        a * ga[0] + b * gb[0],
                        a * ga[1] + b * gb[1],
                        a * ga[2] + b * gb[2],
                        a * ga[3] + b * gb[3],
                    ],
                )
            }
        };
        (f, [cv * g[0], cv * g[1], cv * g[2]])
    }

    /// The cloud noise `f` alone (the value [`CloudField::cover_grad_r`] gives, bit for
    /// bit, without the gradient's work).
    #[inline(always)]
    pub(crate) fn cover_r<R: Real>(&self, p: [R; 3]) -> R {
        let t = self.time_inputs();
        match self.fade {
            None => snoise4_r(self.input(p, t.w[0])),
            Some(_) => {
                let fa = snoise4_r(self.input(p, t.w[0]));
                let fb = snoise4_r(self.input(p, t.w[1]));
                R::splat(t.weights[0]) * fa + R::splat(t.weights[1]) * fb
            }
        }
    }
}

impl RadialField for CloudField {
    const NOISE: Family = Family::Simplex4;
    fn radius(&self) -> f32 {
        CLOUD_RADIUS
    }
    #[inline(always)]
    fn sample<R: Real>(&self, p: [R; 3]) -> Sample<R> {
        let (f, g) = self.cover_grad_r(p);
        let h = R::splat(self.height);
        Sample {
            d: f * h,
            grad: [g[0] * h, g[1] * h, g[2] * h],
            value: f,
        }
    }
}

impl IsoSurface for CloudField {
    #[inline(always)]
    fn level<R: Real>(&self, dir: [R; 3]) -> R {
        let r = R::splat(CLOUD_RADIUS);
        self.cover_r([dir[0] * r, dir[1] * r, dir[2] * r])
    }
    #[inline(always)]
    fn level_grad<R: Real>(&self, dir: [R; 3]) -> (R, [R; 3]) {
        let r = R::splat(CLOUD_RADIUS);
        let (f, g) = self.cover_grad_r([dir[0] * r, dir[1] * r, dir[2] * r]);
        (f, [g[0] * r, g[1] * r, g[2] * r])
    }
    /// The noise's bound, scaled: a unit of direction is `cv (R + 50)` in noise space,
    /// and a loop's fade weighs two noises. `1e-3` more allows for the rounding of the
    /// noise's input (offsets below 100: about `1e-5` a coordinate, against gradients of
    /// at most 13).
    fn level_taylor(&self) -> Option<TaylorBound> {
        let [q, l, k] = SNOISE4_TAYLOR;
        let s = self.variation * CLOUD_RADIUS;
        let weight = self
            .fade
            .map_or(1.0, |f| f.weights[0].abs() + f.weights[1].abs());
        Some(TaylorBound {
            quadratic: weight * q * s * s,
            linear: weight * l * s,
            constant: weight * k + 1e-3,
        })
    }
    #[inline(always)]
    fn point<R: Real>(&self, dir: [R; 3]) -> ([R; 3], [R; 3]) {
        let r = R::splat(CLOUD_RADIUS);
        let p = [dir[0] * r, dir[1] * r, dir[2] * r];
        let s = self.sample(p);
        let q = [
            p[0] + dir[0] * s.d,
            p[1] + dir[1] * s.d,
            p[2] + dir[2] * s.d,
        ];
        (q, exact_normal(dir, r, s.d, s.grad))
    }
}
