//! The ground ("surface") shell: nine octaves of 3D simplex noise, biome and pole colours.
//! The octaves follow either loop of the original (`Params::octaves`): `s / k`, as the
//! paper's figures were made (the default), or `s k`, as the paper prints it.

use super::craters::Craters;
use super::field::{RadialField, Sample};
use super::{PLANET_RADIUS, seed_offset};
use crate::color::{mix3, smoothstep};
use crate::noise::choice::{self, Family};
use crate::noise::{cnoise3_r, snoise3_grad_r, snoise3_r, snoise3_simplex};
use crate::params::{Octaves, Params};
use crate::simd::{LaneFn, Real, Simd, gather3, splat_each};
use std::sync::Arc;

/// Octaves of the elevation sum, as the paper's loop (`i = 1..9`).
pub const OCTAVES: usize = 9;

/// Each octave's weight in the sum: `1/k` for octave `k` = 1..9, as the original's loop
/// divided (one division each, correctly rounded, so the same bits wherever it is made).
pub const OCTAVE_WEIGHTS: [f32; OCTAVES] = {
    let mut w = [0.0; OCTAVES];
    let mut k = 0;
    while k < OCTAVES {
        w[k] = 1.0 / (k + 1) as f32;
        k += 1;
    }
    w
};
/// `D`: the default altitude, which fixes the colour bands (it does not follow `altitude`).
pub const BAND_ALTITUDE: f32 = 40.0;

/// The ground's palette and bands (`MODEL.md`, "Ground"): the one source of the CPU's
/// colour and the per-pixel one in WGSL, whose prelude declares each as `GROUND_<NAME>`
/// (`render::wgsl::constants`).
pub mod palette {
    /// Sand, before the noise dims it.
    pub(crate) const SAND: [f32; 3] = [0.75, 0.68, 0.39];
    /// Rock, and the bottom below every band: a grey.
    pub const ROCK: f32 = 0.3;
    /// The grey palette's one colour (`palette = grey`), dimmed as rock is.
    pub const GREY: f32 = 0.55;
    /// The forest's green, and how far the half-frequency noise moves it.
    pub const FOREST: f32 = 0.3;
    pub(crate) const FOREST_NOISE: f32 = 0.2;
    /// The noise's frequency for the forest, relative to the colour noise's.
    pub(crate) const FOREST_SCALE: f32 = 0.5;
    /// How far the colour noise dims sand and rock, and snow.
    pub const DIM: f32 = 0.2;
    pub(crate) const SNOW_DIM: f32 = 0.1;
    /// Sand's weight rises over this range, in band altitudes (not moved by the sea).
    pub(crate) const SAND_BAND: [f32; 2] = [-0.5, 0.1];
    /// The bands forest, rock and snow hold, in band altitudes above the sea level.
    pub(crate) const FOREST_BAND: [f32; 2] = [0.1, 0.6];
    pub(crate) const ROCK_BAND: [f32; 2] = [0.6, 0.8];
    pub(crate) const SNOW_BAND: [f32; 2] = [0.8, 10.0];
    /// A band's blend width, in band altitudes.
    pub const BLEND: f32 = 0.1;
    /// Every constant by its WGSL name, for the prelude.
    pub const ALL: [(&str, &[f32]); 13] = [
        ("SAND", &SAND),
        ("ROCK", &[ROCK]),
        ("GREY", &[GREY]),
        ("FOREST", &[FOREST]),
        ("FOREST_NOISE", &[FOREST_NOISE]),
        ("FOREST_SCALE", &[FOREST_SCALE]),
        ("DIM", &[DIM]),
        ("SNOW_DIM", &[SNOW_DIM]),
        ("SAND_BAND", &SAND_BAND),
        ("FOREST_BAND", &FOREST_BAND),
        ("ROCK_BAND", &ROCK_BAND),
        ("SNOW_BAND", &SNOW_BAND),
        ("BLEND", &[BLEND]),
    ];
}

/// The ground's elevation and colour as functions of the parameters.
#[derive(Clone, Debug)]
pub struct GroundField {
    /// `A`, which multiplies the octave sum.
    pub altitude: f32,
    /// Each octave's frequency: `s / k` (figures) or `s k` (listing), in f32 as the GLSL
    /// computed it.
    pub frequencies: [f32; OCTAVES],
    /// `o` (plus the seed's offset), added to every octave's noise input.
    pub offset: [f32; 3],
    /// The sea level the colour bands follow (`Params::effective_sea_level`).
    pub sea_level: f32,
    pub pole_size: f32,
    /// One grey in place of the bands (`Params::palette`).
    pub grey: bool,
    /// The craters (`Params::craters`), which add to the elevation.
    pub craters: Option<Arc<Craters>>,
}

impl GroundField {
    pub fn new(params: &Params) -> GroundField {
        let o = params.noise_offset;
        let s = seed_offset::<3>(params.seed, 0);
        GroundField {
            altitude: params.altitude,
            frequencies: std::array::from_fn(|i| {
                let (s, k) = (params.surface_intensity, (i + 1) as f32);
                match params.octaves {
                    Octaves::Figures => s / k,
                    Octaves::Listing => s * k,
                }
            }),
            offset: [o + s[0], o + s[1], o + s[2]],
            sea_level: params.effective_sea_level(),
            pole_size: params.pole_size,
            grey: params.palette == crate::params::Palette::Grey,
            craters: Craters::new(params, PLANET_RADIUS).map(Arc::new),
        }
    }

    #[inline(always)]
    fn octave_point(&self, p: [f32; 3], k: usize) -> [f32; 3] {
        let f = self.frequencies[k - 1];
        let o = self.offset;
        [f * p[0] + o[0], f * p[1] + o[1], f * p[2] + o[2]]
    }

    /// `e(p) = A * sum_{k=1..9} (1/k) S3(f_k p + o)`, `f_k` = `s / k` or `s k`
    /// (`Params::octaves`).
    pub fn elevation(&self, p: [f32; 3]) -> f32 {
        self.elevation_r(p) + self.craters_at(p).0
    }

    /// The craters' height and gradient at base point `p` (zero without craters).
    fn craters_at(&self, p: [f32; 3]) -> (f32, [f32; 3]) {
        match &self.craters {
            Some(c) => c.height_grad(p.map(|x| x / PLANET_RADIUS)),
            None => (0.0, [0.0; 3]),
        }
    }

    /// The simplex of every octave that contains `p` (see `noise::snoise3_simplex`).
    pub fn simplices(&self, p: [f32; 3]) -> [([f32; 3], [f32; 3]); OCTAVES] {
        std::array::from_fn(|k| snoise3_simplex(self.octave_point(p, k + 1)))
    }

    /// `out[i] = e(points[i])`, in SIMD lanes on this thread (the noise alone: what the
    /// peer comparison benchmark times).
    pub fn elevation_batch(&self, points: &[[f32; 3]], out: &mut [f32]) {
        assert_eq!(
            points.len(),
            out.len(),
            "elevation_batch: one output per point"
        );
        if !points.is_empty() {
            let run = ElevationRun {
                field: self,
                points,
                out,
            };
            choice::run_chosen(Family::Simplex3, run);
        }
    }

    /// `e(p)` over any [`Real`].
    #[inline(always)]
    pub(crate) fn elevation_r<R: Real>(&self, p: [R; 3]) -> R {
        let mut sum = R::splat(0.0);
        let o: [R; _] = splat_each(self.offset);
        for k in 1..=OCTAVES {
            let f = R::splat(self.frequencies[k - 1]);
            let x = [f * p[0] + o[0], f * p[1] + o[1], f * p[2] + o[2]];
            sum = sum + R::splat(OCTAVE_WEIGHTS[k - 1]) * snoise3_r(x);
        }
        R::splat(self.altitude) * sum
    }

    /// `e(p)` and its gradient `A * sum (1/k) f_k grad S3(f_k p + o)`.
    pub fn elevation_grad(&self, p: [f32; 3]) -> (f32, [f32; 3]) {
        let (e, g) = self.elevation_grad_r(p);
        let (h, hg) = self.craters_at(p);
        (e + h, [g[0] + hg[0], g[1] + hg[1], g[2] + hg[2]])
    }

    /// `e(p)` and its gradient over any [`Real`] (one point, or SIMD lanes).
    #[inline(always)]
    pub(crate) fn elevation_grad_r<R: Real>(&self, p: [R; 3]) -> (R, [R; 3]) {
        let zero = R::splat(0.0);
        let mut sum = zero;
        let mut g = [zero; 3];
        let o: [R; _] = splat_each(self.offset);
        for k in 1..=OCTAVES {
            let f = R::splat(self.frequencies[k - 1]);
            let x = [f * p[0] + o[0], f * p[1] + o[1], f * p[2] + o[2]];
            let (v, d) = snoise3_grad_r(x);
            let w = R::splat(OCTAVE_WEIGHTS[k - 1]);
            sum = sum + w * v;
            let wf = w * f;
            for a in 0..3 {
                g[a] = g[a] + wf * d[a];
            }
        }
        let a = R::splat(self.altitude);
        (a * sum, [a * g[0], a * g[1], a * g[2]])
    }

    /// The original's ground colour (sRGB display values) at displaced point `q` with
    /// elevation `e` and pole coordinate `t` (1 north, 0 south).
    ///
    /// The pole rule's `isPole = step(d, P)` is taken as `d < P` (and `notPole` as
    /// `d >= P`): the two differ only where `d == P`, which for `P > 0` is a line, but for
    /// `P = 0` is the pole points themselves, where the original's per-pixel rule
    /// whitened no pixel and a per-vertex rule would whiten the whole pole fan.
    pub fn color_srgb(&self, q: [f32; 3], e: f32, t: f32) -> [f32; 3] {
        self.color_srgb_r(q, e, t)
    }

    /// [`GroundField::color_srgb`] over any [`Real`].
    ///
    /// The forest's noise (`cnoise3(q / 2)`) is evaluated only where some lane has a
    /// forest weight: elsewhere `mix3` adds `0 * (forest - col)` to a positive colour,
    /// which leaves its bits as they are, so the skip changes no value.
    #[inline(always)]
    pub(crate) fn color_srgb_r<R: Real>(&self, q: [R; 3], e: R, t: R) -> [R; 3] {
        use palette::*;
        let k = R::splat;
        let c = cnoise3_r(q);
        let dim = k(1.0) - k(DIM) * c;
        if self.grey {
            return [(k(GREY) * dim).max(k(0.0)).min(k(1.0)); 3];
        }
        let sand = SAND.map(|s| k(s) * dim);
        let rock = [k(ROCK) * dim; 3];
        let snow = [k(1.0) - k(SNOW_DIM) * c; 3];

        let d = BAND_ALTITUDE;
        let o = self.sea_level;
        let w = BLEND * d;
        let mut w_sand = smoothstep(k(SAND_BAND[0] * d), k(SAND_BAND[1] * d), e);
        let mut w_ground = band(FOREST_BAND, d, o, w, e);
        let mut w_rock = band(ROCK_BAND, d, o, w, e);
        let mut w_snow = band(SNOW_BAND, d, o, w, e);

        let is_pole = self.is_pole_r(c, t);
        let not_pole = k(1.0) - is_pole;
        w_sand = w_sand * not_pole;
        w_ground = w_ground * not_pole;
        w_rock = w_rock * not_pole;
        w_snow = w_snow + is_pole;

        let mut col = rock;
        col = mix3(col, sand, w_sand);
        if w_ground.any_nonzero() {
            let s = k(FOREST_SCALE);
            let forest = [
                k(0.0),
                k(FOREST) + k(FOREST_NOISE) * cnoise3_r([s * q[0], s * q[1], s * q[2]]),
                k(0.0),
            ];
            col = mix3(col, forest, w_ground);
        }
        col = mix3(col, rock, w_rock);
        col = mix3(col, snow, w_snow);
        let (zero, one) = (k(0.0), k(1.0));
        [
            col[0].max(zero).min(one),
            col[1].max(zero).min(one),
            col[2].max(zero).min(one),
        ]
    }
}

impl GroundField {
    /// The pole rule: 1 where the ice cap is, at colour noise `c = cnoise3(q)` and pole
    /// coordinate `t`, else 0.
    #[inline(always)]
    pub(crate) fn is_pole_r<R: Real>(&self, c: R, t: R) -> R {
        let k = R::splat;
        let p = self.pole_size;
        let pd = smoothstep(k(0.5 - p), k(0.0), (k(0.5) - t).abs()) + k(p / 2.0) * c;
        k(p).gt(pd)
    }

    /// The weight of the forest band (land neither sand, rock, snow nor ice: where the
    /// night lights may be) at displaced point `q`, elevation `e`, pole coordinate `t`.
    pub(crate) fn habitable(&self, q: [f32; 3], e: f32, t: f32) -> f32 {
        let d = BAND_ALTITUDE;
        let w = band(
            palette::FOREST_BAND,
            d,
            self.sea_level,
            palette::BLEND * d,
            e,
        );
        if w == 0.0 {
            return 0.0;
        }
        w * (1.0 - self.is_pole_r(cnoise3_r(q), t))
    }
}

/// What covers the ground at a point: the colour band that shows most there, the ice, or
/// the sea over it. The texture maps' `biome` layer writes the number (`Biome as u8`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum Biome {
    /// Under the water shell.
    Ocean = 0,
    /// Dry ground below the sand band: the palette's bottom rock.
    Lowland = 1,
    Sand = 2,
    Forest = 3,
    Rock = 4,
    Snow = 5,
    /// The pole rule's ice cap.
    Ice = 6,
    /// A gas giant's clouds (`surface = gas`), which have no bands of ground.
    Gas = 7,
}

impl Biome {
    pub const ALL: [Biome; 8] = [
        Biome::Ocean,
        Biome::Lowland,
        Biome::Sand,
        Biome::Forest,
        Biome::Rock,
        Biome::Snow,
        Biome::Ice,
        Biome::Gas,
    ];

    pub const fn name(self) -> &'static str {
        match self {
            Biome::Ocean => "ocean",
            Biome::Lowland => "lowland",
            Biome::Sand => "sand",
            Biome::Forest => "forest",
            Biome::Rock => "rock",
            Biome::Snow => "snow",
            Biome::Ice => "ice",
            Biome::Gas => "gas",
        }
    }
}

impl GroundField {
    /// The band that shows most in [`GroundField::color_srgb`] at displaced point `q`,
    /// elevation `e` and pole coordinate `t`: each band's share of the colour after the
    /// bands mixed over it (the ocean is the water shell's to say).
    pub fn biome(&self, q: [f32; 3], e: f32, t: f32) -> Biome {
        use palette::*;
        let (d, o, w) = (BAND_ALTITUDE, self.sea_level, BLEND * BAND_ALTITUDE);
        // The pole rule's noise moves its edge by at most `p / 2` (the noise stays within
        // +-1.1; 2 is safe): beyond that it cannot be ice, and the noise is not needed.
        let p = self.pole_size;
        let edge = smoothstep(0.5 - p, 0.0, (0.5 - t).abs());
        if p > 0.0 && edge - p < p && self.is_pole_r(cnoise3_r(q), t) > 0.0 {
            return Biome::Ice;
        }
        let sand = smoothstep(SAND_BAND[0] * d, SAND_BAND[1] * d, e);
        let forest = band(FOREST_BAND, d, o, w, e);
        let rock = band(ROCK_BAND, d, o, w, e);
        let snow = band(SNOW_BAND, d, o, w, e).min(1.0);
        // Mixed in this order, each band hides a share of those before it.
        let mut left = 1.0;
        let mut best = (0.0, Biome::Lowland);
        for (weight, biome) in [
            (snow, Biome::Snow),
            (rock, Biome::Rock),
            (forest, Biome::Forest),
            (sand, Biome::Sand),
            (1.0, Biome::Lowland),
        ] {
            let share = left * weight;
            if share > best.0 {
                best = (share, biome);
            }
            left *= 1.0 - weight;
        }
        best.1
    }
}

impl GroundField {
    /// The least and the greatest elevation, craters included, over the points of `base`,
    /// in lanes across the cores: the range the 16-bit height maps are scaled to, without
    /// the colours and normals of a displacement.
    pub fn elevation_range(&self, base: &crate::sphere::BaseSphere) -> (f32, f32) {
        use rayon::prelude::*;
        const CHUNK: usize = 4096;
        let dirs = base.dir_columns();
        let n = base.vertex_count();
        (0..n.div_ceil(CHUNK))
            .into_par_iter()
            .map(|c| {
                let range = c * CHUNK..(c * CHUNK + CHUNK).min(n);
                let run = RangeRun {
                    field: self,
                    dirs: std::array::from_fn(|k| &dirs[k][range.clone()]),
                };
                choice::run_chosen(Family::Simplex3, run)
            })
            .reduce(
                || (f32::INFINITY, f32::NEG_INFINITY),
                |a, b| (a.0.min(b.0), a.1.max(b.1)),
            )
    }
}

/// [`GroundField::elevation_range`] on one chunk, in lanes.
struct RangeRun<'a> {
    field: &'a GroundField,
    dirs: [&'a [f32]; 3],
}

impl LaneFn for RangeRun<'_> {
    type Output = (f32, f32);
    #[inline(always)]
    fn call<V: Simd>(self) -> (f32, f32) {
        let n = self.dirs[0].len();
        let r = V::splat(PLANET_RADIUS);
        let (mut lo, mut hi) = (V::splat(f32::INFINITY), V::splat(f32::NEG_INFINITY));
        let mut i = 0;
        while i < n {
            // Past the end, `load` repeats the last point, which changes no extreme.
            let dir: [V; 3] = crate::simd::load_each(self.dirs, i);
            let mut e = self.field.elevation_r([dir[0] * r, dir[1] * r, dir[2] * r]);
            if let Some(c) = &self.field.craters {
                let mut h = V::splat(0.0);
                let mut g = [V::splat(0.0); 3];
                c.add_lanes(dir, &mut h, &mut g);
                e = e + h;
            }
            lo = lo.min(e);
            hi = hi.max(e);
            i += V::LANES;
        }
        let (lo, hi) = (lo.to_array(), hi.to_array());
        (
            lo[..V::LANES].iter().copied().fold(f32::INFINITY, f32::min),
            hi[..V::LANES]
                .iter()
                .copied()
                .fold(f32::NEG_INFINITY, f32::max),
        )
    }
}

/// [`GroundField::elevation_batch`] on one chunk, in lanes.
struct ElevationRun<'a> {
    field: &'a GroundField,
    points: &'a [[f32; 3]],
    out: &'a mut [f32],
}

impl LaneFn for ElevationRun<'_> {
    type Output = ();
    #[inline(always)]
    fn call<V: Simd>(self) {
        let n = self.points.len();
        let mut i = 0;
        while i < n {
            let p: [V; 3] = gather3(self.points, i);
            self.field.elevation_r(p).store(self.out, i);
            i += V::LANES;
        }
    }
}

/// The weight at elevation `e` of the colour band `[a, b] d + o` (band altitude `d`, sea
/// level `o`) with blend width `w`.
#[inline(always)]
fn band<R: Real>([a, b]: [f32; 2], d: f32, o: f32, w: f32, e: R) -> R {
    let (a, b) = (a * d + o, b * d + o);
    smoothstep(R::splat(a - w), R::splat(a), e) - smoothstep(R::splat(b - w), R::splat(b), e)
}

impl RadialField for GroundField {
    const NOISE: Family = Family::Simplex3;
    fn radius(&self) -> f32 {
        PLANET_RADIUS
    }
    #[inline(always)]
    fn sample<R: Real>(&self, p: [R; 3]) -> Sample<R> {
        let (e, grad) = self.elevation_grad_r(p);
        Sample {
            d: e,
            grad,
            value: e,
        }
    }
    fn has_color(&self) -> bool {
        true
    }
    #[inline(always)]
    fn color_srgb<R: Real>(&self, q: [R; 3], e: R, t: R) -> [R; 3] {
        self.color_srgb_r(q, e, t)
    }
    fn craters(&self) -> Option<&Craters> {
        self.craters.as_deref()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simd::Lanes;

    /// The forest skip changes no bit: two lanes, the first in the forest band, so the
    /// pair mixes the forest into the second lane too (with its zero weight), where the
    /// scalar colour of that lane alone skips it.
    #[test]
    fn skipping_the_forest_noise_changes_no_bit() {
        let poles = Params {
            pole_size: 0.3,
            ..Params::default()
        };
        for params in [Params::default(), poles] {
            let field = GroundField::new(&params);
            let (mut skipped, mut seen) = (0, 0);
            for i in 0..4000 {
                let f = i as f32;
                let q = [
                    170.0 * (0.37 * f).sin(),
                    170.0 * (0.11 * f).cos(),
                    170.0 * (0.07 * f).sin(),
                ];
                let e = -80.0 + 0.05 * f;
                let t = (0.013 * f).fract();
                let lanes = field.color_srgb_r(
                    [Lanes([q[0]; 2]), Lanes([q[1]; 2]), Lanes([q[2]; 2])],
                    Lanes([10.0, e]),
                    Lanes([0.5, t]),
                );
                let alone = field.color_srgb(q, e, t);
                assert_eq!(lanes.map(|c| c.0[1].to_bits()), alone.map(f32::to_bits));
                let (d, o) = (BAND_ALTITUDE, field.sea_level);
                let w = band(palette::FOREST_BAND, d, o, palette::BLEND * d, e);
                seen += 1;
                skipped += usize::from(w == 0.0);
            }
            assert!(
                skipped > seen / 4,
                "the skip is exercised: {skipped} of {seen}"
            );
        }
    }
}
