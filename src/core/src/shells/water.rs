//! The water ("ocean") shell: 4D simplex waves on the radius-R sphere, raised by the sea
//! level.

use super::field::{RadialField, Sample};
use super::looping::{Fade, TimeInputs};
use super::{PLANET_RADIUS, seed_offset};
use crate::noise::choice::Family;
use crate::noise::snoise4_grad_r;
use crate::params::Params;
use crate::simd::{Real, splat_each};

/// `d(p) = rho S4(k (p, tau)) + O`.
#[derive(Clone, Debug)]
pub struct WaterField {
    /// `rho`, the waves' height.
    pub roughness: f32,
    /// `k`, the waves' spatial and temporal frequency.
    pub intensity: f32,
    /// `tau`.
    pub time: f32,
    /// `O`, the effective sea level.
    pub sea_level: f32,
    /// The seed's offset of the 4D noise input.
    pub offset: [f32; 4],
    /// The loop's cross-fade at `time` (`Params::loop_period`), if looping.
    pub(crate) fade: Option<Fade>,
}

impl WaterField {
    pub fn new(params: &Params) -> WaterField {
        WaterField {
            roughness: params.ocean_roughness,
            intensity: params.ocean_intensity,
            time: params.time,
            sea_level: params.effective_sea_level(),
            offset: seed_offset::<4>(params.seed, 1),
            fade: Fade::new(params.time, params.loop_period),
        }
    }

    /// The time coordinates of the wave noise, `k tau` (of each window when looping).
    pub fn time_inputs(&self) -> TimeInputs {
        let k = self.intensity;
        TimeInputs::new(k * self.time, self.fade, |tau| k * tau)
    }

    /// The wave noise and its 3D gradient (before the `k` scale) at time coordinate `w`.
    #[inline(always)]
    fn noise<R: Real>(&self, p: [R; 3], w: f32) -> (R, [R; 4]) {
        let k = R::splat(self.intensity);
        let o: [R; _] = splat_each(self.offset);
        let w = R::splat(w);
        snoise4_grad_r([k * p[0] + o[0], k * p[1] + o[1], k * p[2] + o[2], w + o[3]])
    }
}

impl RadialField for WaterField {
    const NOISE: Family = Family::Simplex4;
    fn radius(&self) -> f32 {
        PLANET_RADIUS
    }
    #[inline(always)]
    fn sample<R: Real>(&self, p: [R; 3]) -> Sample<R> {
        let t = self.time_inputs();
        let (v, g) = match self.fade {
            None => self.noise(p, t.w[0]),
            Some(_) => {
                let ((va, ga), (vb, gb)) = (self.noise(p, t.w[0]), self.noise(p, t.w[1]));
                let (a, b) = (R::splat(t.weights[0]), R::splat(t.weights[1]));
                (
                    a * va + b * vb,
                    [
                        a * ga[0] + b * gb[0],
                        a * ga[1] + b * gb[1],
                        a * ga[2] + b * gb[2],
                        a * ga[3] + b * gb[3],
                    ],
                )
            }
        };
        let rho = R::splat(self.roughness);
        let rk = R::splat(self.roughness * self.intensity);
        Sample {
            d: rho * v + R::splat(self.sea_level),
            grad: [rk * g[0], rk * g[1], rk * g[2]],
            value: v,
        }
    }
}
