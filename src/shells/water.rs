//! The water ("ocean") shell: 4D simplex waves on the radius-R sphere, raised by the sea
//! level.

use super::field::{RadialField, Sample};
use super::{PLANET_RADIUS, seed_offset};
use crate::noise::snoise4_grad_r;
use crate::params::Params;
use crate::simd::Real;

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
}

impl WaterField {
    pub fn new(params: &Params) -> WaterField {
        WaterField {
            roughness: params.ocean_roughness,
            intensity: params.ocean_intensity,
            time: params.time,
            sea_level: params.effective_sea_level(),
            offset: seed_offset::<4>(params.seed, 1),
        }
    }
}

impl RadialField for WaterField {
    fn radius(&self) -> f32 {
        PLANET_RADIUS
    }
    #[inline(always)]
    fn sample<R: Real>(&self, p: [R; 3]) -> Sample<R> {
        let k = R::splat(self.intensity);
        let o = self.offset.map(R::splat);
        let w = R::splat(self.intensity * self.time);
        let x = [k * p[0] + o[0], k * p[1] + o[1], k * p[2] + o[2], w + o[3]];
        let (v, g) = snoise4_grad_r(x);
        let rho = R::splat(self.roughness);
        let rk = R::splat(self.roughness * self.intensity);
        Sample {
            d: rho * v + R::splat(self.sea_level),
            grad: [rk * g[0], rk * g[1], rk * g[2]],
            value: v,
        }
    }
}
