//! Gas giants (`surface = gas`): the ground is the sphere of the planet's radius, without
//! relief or sea, coloured by latitude bands and storms (MODEL.md, "Gas giants").
//!
//! At a unit direction `n` (untilted) of latitude `phi = asin(n_y)` and longitude
//! `lambda = atan2(n_z, n_x)`, at time `tau`:
//! - the bands drift: the band at `phi` has turned by
//!   `theta(phi) = gas_drift DRIFT tau cos(2 bands phi)` about +Y (alternating jets), so the
//!   pattern is read at `x = R_y(-theta) n`;
//! - the edges wave: `phi' = phi + turbulence WARP (S3(k) + S3(2k + (5.2, 1.3, 7.7)) / 2)`
//!   with `k = WARP_FREQUENCY (x_x, STRETCH x_y, x_z) + o` (a noise stretched along the
//!   bands), `o` the seed's offset of shell number 5;
//! - the profile `s = ((1 - PROFILE) + PROFILE cos phi') cos(bands phi')^2` mixes the belt
//!   colour (0) to the zone colour (1), as sRGB display values;
//! - each storm (centre latitude `phi_s`, longitude `lambda_s + theta(phi_s)`, radius `r`,
//!   spin `+-1`), at local east and north offsets `(e, u) = ((lambda - lambda_c) cos phi_s,
//!   phi - phi_s)` and `d = |(e / OVAL, u)| / r`, mixes in the storm colour by
//!   `smoothstep(1, 0.3, d) (0.7 + 0.3 cos(ARMS d - 2 spin atan2(u, e)))`.
//!
//! With a loop (`loop_period`) the colour is the loop's two windows, `(a C(tau') + b
//! C(tau' - T)) / (a + b)` (`looping::Fade`). Trigonometry is in f64, rounded once, so the
//! colours are the same on every target.

use super::looping::Fade;
use super::{PLANET_RADIUS, SplitMix, seed_offset};
use crate::color::{mix3, smoothstep, srgb_to_linear};
use crate::mesh::Mesh;
use crate::noise::snoise3;
use crate::params::{Params, Surface};
use crate::sphere::BaseSphere;
use rayon::prelude::*;

/// The constants of the bands and storms, by their WGSL names (`GAS_*` in the prelude).
pub mod consts {
    /// How much darker the bands are towards the poles.
    pub const PROFILE: f32 = 0.35;
    /// Radians of latitude the edges wave by per unit of turbulence.
    pub const WARP: f32 = 0.12;
    /// The wave noise's frequency on the unit sphere, and how much faster it varies across
    /// the bands than along them.
    pub const WARP_FREQUENCY: f32 = 2.5;
    pub const STRETCH: f32 = 6.0;
    /// Radians per unit of tau a jet's band turns at `gas_drift` 1.
    pub const DRIFT: f32 = 0.02;
    /// The storms' radii (radians), their latitudes' bound, their ovals' aspect and their
    /// spirals' arms.
    pub const STORM_RADII: [f32; 2] = [0.05, 0.14];
    pub const STORM_LATITUDE: f32 = 1.0;
    pub const OVAL: f32 = 1.7;
    pub const ARMS: f32 = 7.0;
    /// The most storms (the renderer's uniform holds this many).
    pub const MAX_STORMS: usize = 16;
    /// The constants the shader's colour reads, by their WGSL names (the storms' radii and
    /// latitudes only draw the catalogue, on the CPU).
    pub const ALL: [(&str, &[f32]); 7] = [
        ("PROFILE", &[PROFILE]),
        ("WARP", &[WARP]),
        ("WARP_FREQUENCY", &[WARP_FREQUENCY]),
        ("STRETCH", &[STRETCH]),
        ("DRIFT", &[DRIFT]),
        ("OVAL", &[OVAL]),
        ("ARMS", &[ARMS]),
    ];
}
use consts::*;

/// One storm: where its centre is at tau 0, its radius and which way it turns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Storm {
    pub latitude: f32,
    pub longitude: f32,
    pub radius: f32,
    pub spin: f32,
}

/// A gas giant's bands and storms, where `surface = gas`.
#[derive(Clone, Debug, PartialEq)]
pub struct GasGiant {
    pub bands: f32,
    /// Zone, belt and storm colours, sRGB display values.
    pub zone: [f32; 3],
    pub belt: [f32; 3],
    pub storm: [f32; 3],
    pub turbulence: f32,
    pub drift: f32,
    pub offset: [f32; 3],
    pub storms: Vec<Storm>,
    /// The colour's time windows now (`GasGiant::time_windows`).
    windows: [f32; 4],
}

impl GasGiant {
    /// The gas giant of `params`; `None` for a rocky planet.
    pub fn of(params: &Params) -> Option<GasGiant> {
        (params.surface == Surface::Gas).then(|| {
            let mut rng = SplitMix(0x0073_746f_726d ^ ((params.seed as u64) << 32));
            let storms = (0..params.gas_storms.min(MAX_STORMS as u32))
                .map(|_| {
                    let (a, b, c, d) = (rng.unit(), rng.unit(), rng.unit(), rng.next());
                    Storm {
                        latitude: ((a * 2.0 - 1.0) * STORM_LATITUDE as f64) as f32,
                        longitude: ((b * 2.0 - 1.0) * std::f64::consts::PI) as f32,
                        radius: (STORM_RADII[0] as f64
                            + c * (STORM_RADII[1] - STORM_RADII[0]) as f64)
                            as f32,
                        spin: if d & 1 == 0 { 1.0 } else { -1.0 },
                    }
                })
                .collect();
            GasGiant {
                bands: params.gas_bands as f32,
                zone: params.gas_zone_color.srgb(),
                belt: params.gas_belt_color.srgb(),
                storm: params.gas_storm_color.srgb(),
                turbulence: params.gas_turbulence,
                drift: params.gas_drift,
                offset: seed_offset::<3>(params.seed, 5),
                storms,
                windows: match Fade::new(params.time, params.loop_period) {
                    None => [params.time, 0.0, 1.0, 0.0],
                    Some(f) => [f.times[0], f.times[1], f.weights[0], f.weights[1]],
                },
            }
        })
    }

    /// The times and weights of the colour's windows now: `[tau, 0, 1, 0]` without a loop,
    /// the loop's `[tau', tau' - T, a, b]` with one.
    pub fn time_windows(&self) -> [f32; 4] {
        self.windows
    }

    /// The angle the band at latitude `phi` has turned by at time `tau`.
    pub fn drift_angle(&self, phi: f32, tau: f32) -> f32 {
        let c = (2.0 * self.bands as f64 * phi as f64).cos() as f32;
        self.drift * DRIFT * tau * c
    }

    /// The colour, sRGB display values, at unit direction `n` (untilted) now.
    pub fn color_srgb(&self, n: [f32; 3]) -> [f32; 3] {
        let [t0, t1, wa, wb] = self.time_windows();
        let a = self.color_at(n, t0);
        if wb == 0.0 {
            return a;
        }
        let b = self.color_at(n, t1);
        std::array::from_fn(|i| (wa * a[i] + wb * b[i]) / (wa + wb))
    }

    /// The colour at unit direction `n` at time `tau` (no loop).
    pub fn color_at(&self, n: [f32; 3], tau: f32) -> [f32; 3] {
        let phi = (n[1].clamp(-1.0, 1.0) as f64).asin() as f32;
        let (s, c) = sin_cos(-self.drift_angle(phi, tau));
        let x = [n[0] * c - n[2] * s, n[1], n[0] * s + n[2] * c];
        let (f, o) = (WARP_FREQUENCY, self.offset);
        let k = [f * x[0] + o[0], f * STRETCH * x[1] + o[1], f * x[2] + o[2]];
        let k2 = [2.0 * k[0] + 5.2, 2.0 * k[1] + 1.3, 2.0 * k[2] + 7.7];
        let warped = phi + self.turbulence * WARP * (snoise3(k) + 0.5 * snoise3(k2));
        let band = cos(self.bands * warped);
        let profile = ((1.0 - PROFILE) + PROFILE * cos(warped)) * band * band;
        let mut col = mix3(self.belt, self.zone, profile);
        if self.storms.is_empty() {
            return col;
        }
        let lambda = (n[2] as f64).atan2(n[0] as f64);
        for st in &self.storms {
            let centre = st.longitude as f64 + self.drift_angle(st.latitude, tau) as f64;
            let dl = (lambda - centre + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            let e = (dl * (st.latitude as f64).cos()) as f32;
            let u = phi - st.latitude;
            let d = ((e / OVAL) * (e / OVAL) + u * u).sqrt() / st.radius;
            if d < 1.0 {
                let arm = cos(ARMS * d - 2.0 * st.spin * (u as f64).atan2(e as f64) as f32);
                col = mix3(
                    col,
                    self.storm,
                    smoothstep(1.0f32, 0.3, d) * (0.7 + 0.3 * arm),
                );
            }
        }
        col
    }

    /// The gas ground over `base` into `mesh` (made from `base`): the sphere of the planet's
    /// radius, its normals the directions, its colours linear.
    pub fn paint_into(&self, base: &BaseSphere, mesh: &mut Mesh) {
        let n = base.vertex_count();
        mesh.positions.resize(n, [0.0; 3]);
        mesh.normals.resize(n, [0.0; 3]);
        let colors = mesh.colors.get_or_insert_with(Vec::new);
        colors.resize(n, [0.0; 3]);
        mesh.positions
            .par_iter_mut()
            .zip(mesh.normals.par_iter_mut())
            .zip(colors.par_iter_mut())
            .zip(base.dirs.par_iter())
            .for_each(|(((p, nm), c), d)| {
                *p = d.map(|v| v * PLANET_RADIUS);
                *nm = *d;
                *c = self.color_srgb(*d).map(srgb_to_linear);
            });
    }
}

/// `cos` in f64, rounded once.
fn cos(x: f32) -> f32 {
    (x as f64).cos() as f32
}

/// `sin_cos` in f64, rounded once.
fn sin_cos(x: f32) -> (f32, f32) {
    let (s, c) = (x as f64).sin_cos();
    (s as f32, c as f32)
}
