//! Night lights (`night_lights`): warm points of light on the land where people would live,
//! shown on the night side only (MODEL.md, "Night lights").
//!
//! At a ground point of unit direction `n`, displaced point `q`, elevation `e` and pole
//! coordinate `t`, the light's weight in 0..1 is the product of
//! - the habitable land: the forest band's weight (no sea, beach or desert sand, rock,
//!   snow or ice: `GroundField::habitable`);
//! - the coast: `smoothstep(O + COAST[0] D, O + COAST[1] D, e)`, 1 near the sea, falling
//!   to 0 inland and uphill;
//! - the towns: `smoothstep(h, h + EDGE, S3(TOWN n + o_t))`, a high-frequency simplex noise
//!   thresholded at `h = 1 - REACH density r`, where `r = smoothstep(-0.3, 0.7,
//!   S3(REGION n + o_r))` gathers them into regions.
//!
//! The offsets `o_t`, `o_r` come from the seed (shell number 4). The exporters bake it into
//! an emissive map (`bake`), the renderer evaluates it per pixel (`planet.wgsl`'s
//! `night_weight`), both from these constants.

use super::{GroundField, PLANET_RADIUS, seed_offset};
use crate::color::smoothstep;
use crate::noise::snoise3;
use crate::params::Params;
use crate::shells::BAND_ALTITUDE;

/// The constants of the weight, by their WGSL names (`LIGHTS_*` in the prelude).
pub mod consts {
    /// The towns' noise frequency, on the unit sphere.
    pub const TOWN: f32 = 70.0;
    /// The regions' noise frequency, on the unit sphere.
    pub const REGION: f32 = 6.0;
    /// Where the coast weight rises from 0 (inland) to 1 (near the sea), in band altitudes
    /// above the sea level.
    pub const COAST: [f32; 2] = [0.45, 0.1];
    /// How far the town threshold drops at density 1 in a full region.
    pub const REACH: f32 = 0.9;
    /// The width of a town's edge, in noise units.
    pub const EDGE: f32 = 0.12;
    /// The region weight's smoothstep, in noise units.
    pub const REGION_EDGES: [f32; 2] = [-0.3, 0.7];
    /// Every constant by its WGSL name.
    pub const ALL: [(&str, &[f32]); 6] = [
        ("TOWN", &[TOWN]),
        ("REGION", &[REGION]),
        ("COAST", &COAST),
        ("REACH", &[REACH]),
        ("EDGE", &[EDGE]),
        ("REGION_EDGES", &REGION_EDGES),
    ];
}

/// The night lights of a planet, where `night_lights > 0`.
#[derive(Clone, Debug, PartialEq)]
pub struct NightLights {
    /// The emission's strength (`night_lights`).
    pub intensity: f32,
    /// Their colour, sRGB display values.
    pub color: [f32; 3],
    pub density: f32,
    /// The towns' and the regions' noise offsets.
    pub town_offset: [f32; 3],
    pub region_offset: [f32; 3],
}

impl NightLights {
    /// The night lights of `params`; `None` where they are off.
    pub fn of(params: &Params) -> Option<NightLights> {
        params.has_night_lights().then(|| {
            let s = seed_offset::<6>(params.seed, 4);
            NightLights {
                intensity: params.night_lights,
                color: params.night_light_color.srgb(),
                density: params.night_light_density,
                // Apart from zero at seed 0, so the towns are not the regions' noise.
                town_offset: [s[0] + 17.0, s[1] + 31.0, s[2] + 47.0],
                region_offset: [s[3], s[4], s[5]],
            }
        })
    }

    /// The weight in 0..1 at the ground point of unit direction `n` (untilted), displaced
    /// point `q`, elevation `e` and pole coordinate `t` of `ground`.
    pub fn weight(&self, ground: &GroundField, n: [f32; 3], q: [f32; 3], e: f32, t: f32) -> f32 {
        use consts::*;
        let d = BAND_ALTITUDE;
        let o = ground.sea_level;
        let coast = smoothstep(o + COAST[0] * d, o + COAST[1] * d, e);
        if coast == 0.0 {
            return 0.0;
        }
        let land = ground.habitable(q, e, t);
        if land == 0.0 {
            return 0.0;
        }
        let at = |f: f32, off: [f32; 3]| {
            snoise3([f * n[0] + off[0], f * n[1] + off[1], f * n[2] + off[2]])
        };
        let region = smoothstep(
            REGION_EDGES[0],
            REGION_EDGES[1],
            at(REGION, self.region_offset),
        );
        let h = 1.0 - REACH * self.density * region;
        let towns = smoothstep(h, h + EDGE, at(TOWN, self.town_offset));
        land * coast * towns
    }

    /// The weight at the ground vertex `q` (untilted, displaced from the sphere of the
    /// planet's radius) with pole coordinate `t`: its direction and elevation from `q`.
    pub fn weight_at(&self, ground: &GroundField, q: [f32; 3], t: f32) -> f32 {
        let r = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt();
        let n = q.map(|x| x / r);
        self.weight(ground, n, q, r - PLANET_RADIUS, t)
    }
}
