//! The texels of a band of rows: each texel's direction, the shells sampled there in one
//! pass each (the ground displaced as the mesh's vertices are, the water and clouds
//! through `shells::sample_points`), and every layer computed from them.

use super::{Face, Image, Layer, Layout, MapSpec, Ranges, Scale, Texels};
use crate::bake::{texel_uv, uv_direction};
use crate::color::linear_to_srgb;
use crate::material::phong;
use crate::mesh::Mesh;
use crate::params::Params;
use crate::shells::gas::GasGiant;
use crate::shells::lights::NightLights;
use crate::shells::{Biome, CLOUD_RADIUS, GroundField, PLANET_RADIUS, Samples};
use crate::sphere::BaseSphere;
use crate::{Shell, shells};
use rayon::prelude::*;
use std::ops::Range;

/// The unit direction of texel `(x, y)`'s centre in a `width` x `height` equirectangular
/// map, and its pole coordinate `t` (the UV sphere's, [`crate::bake::uv_direction`]).
pub fn equirect_direction(x: u32, y: u32, width: u32, height: u32) -> ([f32; 3], f32) {
    let (u, t) = texel_uv(x, y, width, height);
    (uv_direction(u, t), t as f32)
}

/// The unit direction of texel `(x, y)`'s centre on cube face `face` of side `size`
/// (OpenGL's cube map, `super::CUBE`), and its pole coordinate `t`.
pub fn cube_direction(face: Face, x: u32, y: u32, size: u32) -> ([f32; 3], f32) {
    let s = 2.0 * (x as f64 + 0.5) / size as f64 - 1.0;
    let t = 2.0 * (y as f64 + 0.5) / size as f64 - 1.0;
    let v = match face {
        Face::Px => [1.0, -t, -s],
        Face::Nx => [-1.0, -t, s],
        Face::Py => [s, 1.0, t],
        Face::Ny => [s, -1.0, -t],
        Face::Pz => [s, -t, 1.0],
        Face::Nz => [-s, -t, -1.0],
    };
    let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let d = v.map(|c| c / len);
    let pole = 1.0 - d[1].clamp(-1.0, 1.0).acos() / std::f64::consts::PI;
    (d.map(|c| c as f32), pole as f32)
}

/// The `sin` and `cos` of `2 pi u` of each column of an equirectangular map `width` wide.
pub(crate) fn equirect_columns(width: u32) -> Vec<(f64, f64)> {
    (0..width)
        .map(|x| (texel_uv(x, 0, width, 1).0 * 2.0 * std::f64::consts::PI).sin_cos())
        .collect()
}

/// The texel directions and pole coordinates of rows `rows` of an equirectangular map of
/// `height` rows whose columns are `columns` ([`equirect_columns`]), made in parallel: a
/// row's latitude once, and the products [`uv_direction`] takes, so the same bits.
pub(crate) fn equirect_points(columns: &[(f64, f64)], rows: Range<u32>, height: u32) -> BaseSphere {
    let w = columns.len();
    let texels = (rows.end - rows.start) as usize * w;
    let (mut dirs, mut pole) = (vec![[0.0f32; 3]; texels], vec![0.0f32; texels]);
    dirs.par_chunks_mut(w)
        .zip(pole.par_chunks_mut(w))
        .zip(rows)
        .for_each(|((d, p), y)| {
            let (_, t) = texel_uv(0, y, 1, height);
            let (sin_t, cos_t) = ((1.0 - t) * std::f64::consts::PI).sin_cos();
            for ((d, p), &(sin_p, cos_p)) in d.iter_mut().zip(p.iter_mut()).zip(columns) {
                *d = [
                    (-cos_p * sin_t) as f32,
                    cos_t as f32,
                    (sin_p * sin_t) as f32,
                ];
                *p = t as f32;
            }
        });
    BaseSphere::points(dirs, pole)
}

/// What every band of one bake reads.
pub(super) struct Context {
    spec: MapSpec,
    field: GroundField,
    gas: Option<GasGiant>,
    lights: Option<NightLights>,
    params: Params,
    /// The clouds' parameters of each frame (the one set, without an animation).
    cloud_frames: Vec<Params>,
    water: bool,
    roughness: [u8; 2],
    /// The equirectangular columns' `sin` and `cos` of `2 pi u`.
    columns: Vec<(f64, f64)>,
}

/// One band's texels of every layer.
pub(super) struct Band {
    maps: Vec<(Layer, Option<usize>, Texels)>,
}

impl Band {
    /// The rows of `image`, taken out (each image's once a band).
    pub(super) fn take(&mut self, image: &Image) -> Texels {
        self.maps
            .iter_mut()
            .find(|(l, f, _)| *l == image.layer && *f == image.frame)
            .map(|(_, _, t)| std::mem::replace(t, Texels::U8(Vec::new())))
            .expect("every image's layer is made")
    }
}

fn to_u8(v: f32) -> u8 {
    (v.clamp(0.0, 1.0) * 255.0).round() as u8
}

/// `to_u8(linear_to_srgb(v))`, the 8-bit display value of linear `v`, by a search of the
/// 255 linear values where it steps (a `powf` a channel cost more than the ground's noise).
pub(crate) fn srgb8(v: f32) -> u8 {
    static STEPS: std::sync::LazyLock<[f32; 256]> = std::sync::LazyLock::new(|| {
        // steps[k]: the least linear value in [0, 1] whose display value is k or more; the
        // display value rises with the value, so a bisection over the f32s finds it.
        let mut steps = [f32::INFINITY; 256];
        let (mut lo_bits, one) = (0u32, 1.0f32.to_bits());
        for (k, step) in steps.iter_mut().enumerate().skip(1) {
            let (mut lo, mut hi) = (lo_bits, one + 1);
            while lo < hi {
                let mid = lo + (hi - lo) / 2;
                if to_u8(linear_to_srgb(f32::from_bits(mid))) as usize >= k {
                    hi = mid;
                } else {
                    lo = mid + 1;
                }
            }
            if lo <= one {
                *step = f32::from_bits(lo);
                lo_bits = lo;
            }
        }
        steps[0] = f32::NEG_INFINITY;
        steps
    });
    if v.is_nan() {
        return to_u8(linear_to_srgb(v));
    }
    // The count of steps at or below v, less the one at 0.
    (STEPS.partition_point(|&s| s <= v) - 1) as u8
}

/// `v` in `scale` as a 16-bit sample.
fn to_u16(v: f32, s: Scale) -> u16 {
    if s.scale <= 0.0 {
        return 0;
    }
    (((v - s.offset) / s.scale).clamp(0.0, 1.0) * 65535.0).round() as u16
}

/// The elevation of ground point `q` above the radius: `|q| - R`, as a vertex has it.
fn elevation(q: [f32; 3]) -> f32 {
    let q = q.map(|c| c as f64);
    ((q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt() - PLANET_RADIUS as f64) as f32
}

/// The water's depth over the ground at one texel (0 where the ground is above it).
fn depth(water: &Samples, ground: &Mesh, i: usize) -> f32 {
    (water.d[i] - elevation(ground.positions[i])).max(0.0)
}

impl Context {
    pub(super) fn new(params: &Params, spec: &MapSpec) -> Context {
        let cloud_frames = match spec.animation {
            Some(a) => (0..a.frame_count())
                .map(|k| a.frame_params(params, k))
                .collect(),
            None => vec![params.clone()],
        };
        let roughness = [Shell::Ground, Shell::Water].map(|s| to_u8(phong(s, params).roughness()));
        Context {
            spec: spec.clone(),
            field: GroundField::new(params),
            gas: GasGiant::of(params),
            lights: NightLights::of(params),
            params: params.clone(),
            cloud_frames,
            water: params.shells().has(Shell::Water),
            roughness,
            columns: match spec.layout {
                Layout::Equirect => equirect_columns(spec.image_size().0),
                Layout::Cube => Vec::new(),
            },
        }
    }

    fn has(&self, layer: Layer) -> bool {
        self.spec.layers.contains(&layer)
    }

    /// The bands of rows, each about [`super::BAND_TEXELS`] texels.
    pub(super) fn bands(&self) -> Vec<Range<u32>> {
        let (w, h) = self.spec.image_size();
        let rows = (super::BAND_TEXELS / w as usize).max(1) as u32;
        (0..h)
            .step_by(rows as usize)
            .map(|y| y..(y + rows).min(h))
            .collect()
    }

    /// The texel directions and pole coordinates of `rows` of `face`.
    fn points(&self, face: Option<Face>, rows: Range<u32>) -> BaseSphere {
        let (w, h) = self.spec.image_size();
        match face {
            None => equirect_points(&self.columns, rows, h),
            Some(f) => {
                let texels = (rows.end - rows.start) as usize * w as usize;
                let (mut dirs, mut pole) = (vec![[0.0f32; 3]; texels], vec![0.0f32; texels]);
                dirs.par_chunks_mut(w as usize)
                    .zip(pole.par_chunks_mut(w as usize))
                    .zip(rows)
                    .for_each(|((d, p), y)| {
                        for (x, (d, p)) in d.iter_mut().zip(p.iter_mut()).enumerate() {
                            (*d, *p) = cube_direction(f, x as u32, y, w);
                        }
                    });
                BaseSphere::points(dirs, pole)
            }
        }
    }

    /// The ground at `base`'s points: displaced, or a gas giant's sphere.
    fn ground(&self, base: &BaseSphere) -> Mesh {
        ground_at(&self.field, self.gas.as_ref(), base)
    }

    fn needs_water(&self) -> bool {
        self.water
            && [Layer::Water, Layer::Depth, Layer::Roughness, Layer::Biome]
                .iter()
                .any(|&l| self.has(l))
    }

    /// The 16-bit layers' decoding: the range of the heights and depths over every
    /// texel (a first pass), or the identity for floats.
    pub(super) fn ranges(&self) -> Ranges {
        let identity = Scale {
            scale: 1.0,
            offset: 0.0,
        };
        let wants = |l: Layer| self.has(l) && !self.spec.float;
        if !wants(Layer::Height) && !wants(Layer::Depth) {
            return Ranges {
                height: identity,
                depth: identity,
            };
        }
        let deeps = wants(Layer::Depth);
        let (mut lo, mut hi, mut deep) = (f32::INFINITY, f32::NEG_INFINITY, 0.0f32);
        for face in self.spec.faces() {
            for rows in self.bands() {
                let base = self.points(face, rows);
                let (l, h) = match self.gas {
                    Some(_) => (0.0, 0.0),
                    None => self.field.elevation_range(&base),
                };
                (lo, hi) = (lo.min(l), hi.max(h));
                if deeps {
                    // The depth's scale: the highest water over the lowest ground, a bound
                    // of every texel's depth without the ground's second displacement.
                    let water = shells::sample_points(Shell::Water, &self.params, &base);
                    let top = water.d.par_iter().copied().reduce(|| 0.0, f32::max);
                    deep = deep.max(top);
                }
            }
        }
        let choose = |l: Layer, s: Scale| if wants(l) { s } else { identity };
        Ranges {
            height: choose(
                Layer::Height,
                Scale {
                    scale: hi - lo,
                    offset: lo,
                },
            ),
            depth: choose(
                Layer::Depth,
                Scale {
                    scale: (deep - lo).max(0.0),
                    offset: 0.0,
                },
            ),
        }
    }

    /// Every layer of `rows` of `face`.
    pub(super) fn band(&self, face: Option<Face>, rows: Range<u32>, ranges: &Ranges) -> Band {
        let base = self.points(face, rows);
        let n = base.vertex_count();
        let ground = self.ground(&base);
        let water = self
            .needs_water()
            .then(|| shells::sample_points(Shell::Water, &self.params, &base));
        let covered = |i: usize| {
            water
                .as_ref()
                .is_some_and(|w| w.d[i] > elevation(ground.positions[i]))
        };
        let float = self.spec.float;
        let (w, h) = self.spec.image_size();
        let texel_angle = match self.spec.layout {
            Layout::Equirect => std::f32::consts::PI / h as f32,
            Layout::Cube => 2.0 / w as f32,
        };
        let mut maps = Vec::new();
        for &layer in &self.spec.layers {
            let one = |f: &(dyn Fn(usize) -> u8 + Sync)| {
                Texels::U8((0..n).into_par_iter().map(f).collect())
            };
            let three = |f: &(dyn Fn(usize) -> [u8; 3] + Sync)| {
                Texels::U8((0..n).into_par_iter().flat_map_iter(f).collect())
            };
            let scalar = |f: &(dyn Fn(usize) -> f32 + Sync), s: Scale| {
                if float {
                    Texels::F32((0..n).into_par_iter().map(f).collect())
                } else {
                    Texels::U16((0..n).into_par_iter().map(|i| to_u16(f(i), s)).collect())
                }
            };
            let texels = match layer {
                Layer::Height => scalar(&|i| elevation(ground.positions[i]), ranges.height),
                Layer::Albedo => {
                    let colors = ground.colors.as_ref().expect("the ground has colours");
                    three(&|i| colors[i].map(srgb8))
                }
                Layer::Normal => three(&|i| ground.normals[i].map(|c| to_u8(c * 0.5 + 0.5))),
                Layer::NormalTangent => three(&|i| {
                    tangent_normal(base.dirs[i], ground.normals[i]).map(|c| to_u8(c * 0.5 + 0.5))
                }),
                Layer::Roughness => one(&|i| self.roughness[usize::from(covered(i))]),
                Layer::Water => one(&|i| if covered(i) { 255 } else { 0 }),
                Layer::Depth => {
                    let water = water.as_ref().expect("the depth needs the water");
                    scalar(&|i| depth(water, &ground, i), ranges.depth)
                }
                Layer::Clouds => {
                    for (k, p) in self.cloud_frames.iter().enumerate() {
                        let c = shells::sample_points(Shell::Clouds, p, &base);
                        let limit = p.cloud_limit;
                        let cover =
                            one(&|i| to_u8(coverage(&c, i, base.dirs[i], limit, texel_angle)));
                        let frame = self.spec.animation.map(|_| k);
                        maps.push((layer, frame, cover));
                    }
                    continue;
                }
                Layer::Emission => {
                    let lights = self.lights.as_ref().expect("checked: the lights are on");
                    let glow = crate::color::srgb_to_linear3(lights.color);
                    three(&|i| {
                        let wgt =
                            lights.weight_at(&self.field, ground.positions[i], base.pole_t[i]);
                        glow.map(|g| srgb8(g * wgt))
                    })
                }
                Layer::Biome => one(&|i| {
                    let b = if self.gas.is_some() {
                        Biome::Gas
                    } else if covered(i) {
                        Biome::Ocean
                    } else {
                        let q = ground.positions[i];
                        self.field.biome(q, elevation(q), base.pole_t[i])
                    };
                    b as u8
                }),
            };
            maps.push((layer, None, texels));
        }
        Band { maps }
    }
}

/// The ground of `params` at the points of `base`: displaced as the mesh's vertices are,
/// or a gas giant's painted sphere (`--texture`'s bake reads it too).
pub(crate) fn ground_at(field: &GroundField, gas: Option<&GasGiant>, base: &BaseSphere) -> Mesh {
    match gas {
        Some(gas) => {
            let mut m = Mesh::empty("ground");
            gas.paint_into(base, &mut m);
            m
        }
        None => shells::displace_ground(base, field),
    }
}

/// The unit normal `n` in the UV sphere's tangent frame at direction `d`: `T` east (the
/// direction of growing `u`), `B = N x T` north, `N = d`.
fn tangent_normal(d: [f32; 3], n: [f32; 3]) -> [f32; 3] {
    let d = glam::Vec3::from(d);
    let t = glam::Vec3::new(d.z, 0.0, -d.x).normalize_or(glam::Vec3::X);
    let b = d.cross(t);
    let n = glam::Vec3::from(n);
    [n.dot(t), n.dot(b), n.dot(d)]
}

/// The clouds' coverage at texel `i` of direction `dir`: 0.5 where the noise is at the
/// limit, ramped over the noise's change across one texel (`texel_angle` radians).
fn coverage(c: &Samples, i: usize, dir: [f32; 3], limit: f32, texel_angle: f32) -> f32 {
    let g = glam::Vec3::from(c.value_grad[i]);
    let n = glam::Vec3::from(dir);
    let along = (g - g.dot(n) * n).length() * CLOUD_RADIUS * texel_angle;
    let over = c.value[i] - limit;
    if over >= 0.0 && along == 0.0 {
        return 1.0;
    }
    if along == 0.0 {
        return 0.0;
    }
    let v = 0.5 + over / along;
    // Exactly at or over the limit is kept: never below the half.
    if over >= 0.0 {
        v.max(0.5)
    } else {
        v.min(0.499)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The search gives `to_u8(linear_to_srgb(v))` everywhere: over a dense sweep of the
    /// floats of [0, 1], at every step and beside it, and outside the range.
    #[test]
    fn the_srgb_search_is_the_curve() {
        let one = 1.0f32.to_bits();
        let mut bits = 0;
        while bits <= one {
            let v = f32::from_bits(bits);
            assert_eq!(srgb8(v), to_u8(linear_to_srgb(v)), "{v}");
            bits += 61;
        }
        for v in [-1.0, -0.0, 0.0, 1.0, 1.5, f32::INFINITY, 1e-30] {
            assert_eq!(srgb8(v), to_u8(linear_to_srgb(v)), "{v}");
        }
    }
}
