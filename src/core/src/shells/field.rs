//! Radial displacement of a base sphere, and the exact normal of the displaced surface.
//!
//! A shell is `q = p + n d(p)` for base points `p = r n` on a sphere of radius `r`. With
//! `X(n) = (r + d(r n)) n`, the normal is `N ~ n - r (g - (g.n) n) / (r + d)` where `g` is
//! the 3D gradient of `d` at `p`: the tangential gradient of the radius, divided by it.
//!
//! [`displace`] evaluates a field over every vertex in one pass: chunks of `CHUNK`
//! vertices spread over the cores (rayon), each chunk in SIMD lanes (`noise::batch`).

use crate::color::srgb_to_linear_r;
use crate::mesh::Mesh;
use crate::noise::choice::{self, Family};
use crate::shell::Shell;
use crate::simd::{LaneFn, Real, Simd, load_each};
use crate::sphere::BaseSphere;
use rayon::prelude::*;

/// A field's value at one base point (or at N, in lanes).
#[derive(Clone, Copy, Debug)]
pub struct Sample<R = f32> {
    /// Displacement `d(p)` along the base normal.
    pub d: R,
    /// The 3D gradient of `d` at `p`.
    pub grad: [R; 3],
    /// The shell's noise value (ground: the elevation; water: the wave noise; clouds: the
    /// cloud noise `f` that the cloud limit cuts).
    pub value: R,
}

/// A displacement field over a base sphere: what a shell computes per vertex. Methods are
/// generic over [`Real`] so the same code runs on one point or on SIMD lanes.
pub trait RadialField: Sync {
    /// The simplex noise the field evaluates, whose kernel variant it runs on
    /// (`noise::choice`).
    const NOISE: Family;
    /// The base sphere's radius `r`.
    fn radius(&self) -> f32;
    /// The field at base point `p`.
    fn sample<R: Real>(&self, p: [R; 3]) -> Sample<R>;
    /// Whether the shell has vertex colours ([`RadialField::color_srgb`]).
    fn has_color(&self) -> bool {
        false
    }
    /// The vertex colour as sRGB display values in 0..1, at displaced point `q` with
    /// displacement `d` and pole coordinate `t` (only called where `has_color`).
    fn color_srgb<R: Real>(&self, _q: [R; 3], _d: R, _t: R) -> [R; 3] {
        [R::splat(1.0); 3]
    }
    /// The craters the field adds to [`RadialField::sample`]'s displacement (the
    /// ground's), which the lanes find apart.
    fn craters(&self) -> Option<&super::craters::Craters> {
        None
    }
}

/// The exact unit normal of the displaced surface at direction `n` (the vector is at
/// least 1 long along `n`, so it always normalises).
#[inline(always)]
pub fn exact_normal<R: Real>(n: [R; 3], r: R, d: R, g: [R; 3]) -> [R; 3] {
    let gn = g[0] * n[0] + g[1] * n[1] + g[2] * n[2];
    let k = r.div(r + d);
    let v = [
        n[0] - k * (g[0] - gn * n[0]),
        n[1] - k * (g[1] - gn * n[1]),
        n[2] - k * (g[2] - gn * n[2]),
    ];
    let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    [v[0].div(len), v[1].div(len), v[2].div(len)]
}

/// Vertices per parallel chunk: a chunk's outputs (about 64 bytes a vertex) stay in L2.
const CHUNK: usize = 2048;

/// One chunk of [`displace`], run in lanes.
struct Chunk<'a, F> {
    field: &'a F,
    /// The chunk's direction components.
    dirs: [&'a [f32]; 3],
    pole_t: &'a [f32],
    pos: &'a mut [[f32; 3]],
    nor: &'a mut [[f32; 3]],
    col: &'a mut [[f32; 3]],
}

impl<F: RadialField> LaneFn for Chunk<'_, F> {
    type Output = ();
    #[inline(always)]
    fn call<V: Simd>(self) {
        let n = self.pos.len();
        let r = self.field.radius();
        let rl = V::splat(r);
        let has_color = !self.col.is_empty();
        let mut i = 0;
        while i < n {
            let dir: [V; 3] = load_each(self.dirs, i);
            let p = [dir[0] * rl, dir[1] * rl, dir[2] * rl];
            let mut s = self.field.sample(p);
            if let Some(c) = self.field.craters() {
                let mut h = V::splat(0.0);
                let mut g = [V::splat(0.0); 3];
                c.add_lanes(dir, &mut h, &mut g);
                s.d = s.d + h;
                s.value = s.value + h;
                for a in 0..3 {
                    s.grad[a] = s.grad[a] + g[a];
                }
            }
            let q = [
                p[0] + dir[0] * s.d,
                p[1] + dir[1] * s.d,
                p[2] + dir[2] * s.d,
            ];
            let nrm = exact_normal(dir, rl, s.d, s.grad);
            let k = V::LANES.min(n - i);
            V::write_points(q, &mut self.pos[i..i + k]);
            V::write_points(nrm, &mut self.nor[i..i + k]);
            if has_color {
                let t = V::load(self.pole_t, i);
                let c = self.field.color_srgb(q, s.d, t);
                let c = [
                    srgb_to_linear_r(c[0]),
                    srgb_to_linear_r(c[1]),
                    srgb_to_linear_r(c[2]),
                ];
                V::write_points(c, &mut self.col[i..i + k]);
            }
            i += V::LANES;
        }
    }
}

/// Displaces `base` by `field`: positions, exact normals, and linear colours if the field
/// has them. Deterministic for any thread count and instruction set: every vertex is a
/// pure function of its base point.
/// The ground of `field` displaced from `base`, with its exact normals: `displace`
/// instantiated here, in the kernels' crate, for the callers outside it (the texture bake,
/// the accuracy measure), which would otherwise compile the SIMD kernels again.
pub fn displace_ground(base: &BaseSphere, field: &super::GroundField) -> Mesh {
    displace(Shell::Ground, base, field)
}

pub(crate) fn displace<F: RadialField>(shell: Shell, base: &BaseSphere, field: &F) -> Mesh {
    let mut mesh = Mesh {
        name: shell.name().to_string(),
        positions: Vec::new(),
        normals: Vec::new(),
        colors: None,
        texcoords: base.uv.clone(),
        indices: base.indices.clone(),
        weld: Some(base.weld.clone()),
    };
    displace_into(base, field, &mut mesh);
    mesh
}

/// [`displace`] into an existing mesh made by [`displace`] from the same `base`: only the
/// vertex attributes are rewritten, in place, so an animated shell allocates nothing per
/// frame (the index, weld and texture-coordinate buffers are kept).
pub(crate) fn displace_into<F: RadialField>(base: &BaseSphere, field: &F, mesh: &mut Mesh) {
    let n = base.vertex_count();
    let has_color = field.has_color();
    mesh.positions.resize(n, [0.0; 3]);
    mesh.normals.resize(n, [0.0; 3]);
    if has_color {
        mesh.colors.get_or_insert_with(Vec::new).resize(n, [0.0; 3]);
    } else {
        mesh.colors = None;
    }
    let color_chunks: Vec<&mut [[f32; 3]]> = match mesh.colors.as_mut() {
        Some(c) => c.chunks_mut(CHUNK).collect(),
        None => (0..n.div_ceil(CHUNK)).map(|_| &mut [][..]).collect(),
    };
    let columns = base.dir_columns();
    mesh.positions
        .par_chunks_mut(CHUNK)
        .zip(mesh.normals.par_chunks_mut(CHUNK))
        .zip(color_chunks.into_par_iter())
        .enumerate()
        .for_each(|(c, ((pos, nor), col))| {
            let range = c * CHUNK..c * CHUNK + pos.len();
            let chunk = Chunk {
                field,
                dirs: std::array::from_fn(|k| &columns[k][range.clone()]),
                pole_t: &base.pole_t[range],
                pos,
                nor,
                col,
            };
            choice::run_chosen(F::NOISE, chunk);
        });
}

/// A field sampled at bare points ([`sample_points`]): per point, the displacement `d`,
/// the noise value, and a 3D gradient (the water's of `d`, the clouds' of the value).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Samples {
    pub d: Vec<f32>,
    pub value: Vec<f32>,
    pub value_grad: Vec<[f32; 3]>,
}

/// One chunk of [`sample_points`], run in lanes.
struct SampleChunk<'a, F> {
    field: &'a F,
    dirs: [&'a [f32]; 3],
    d: &'a mut [f32],
    value: &'a mut [f32],
    grad: &'a mut [[f32; 3]],
}

impl<F: RadialField> LaneFn for SampleChunk<'_, F> {
    type Output = ();
    #[inline(always)]
    fn call<V: Simd>(self) {
        let n = self.d.len();
        let rl = V::splat(self.field.radius());
        let mut i = 0;
        while i < n {
            let dir: [V; 3] = load_each(self.dirs, i);
            let s = self.field.sample([dir[0] * rl, dir[1] * rl, dir[2] * rl]);
            let k = V::LANES.min(n - i);
            s.d.store(self.d, i);
            s.value.store(self.value, i);
            V::write_points(s.grad, &mut self.grad[i..i + k]);
            i += V::LANES;
        }
    }
}

fn sample_with<F: RadialField>(base: &BaseSphere, field: &F) -> Samples {
    let n = base.vertex_count();
    let mut out = Samples {
        d: vec![0.0; n],
        value: vec![0.0; n],
        value_grad: vec![[0.0; 3]; n],
    };
    let columns = base.dir_columns();
    out.d
        .par_chunks_mut(CHUNK)
        .zip(out.value.par_chunks_mut(CHUNK))
        .zip(out.value_grad.par_chunks_mut(CHUNK))
        .enumerate()
        .for_each(|(c, ((d, value), grad))| {
            let range = c * CHUNK..c * CHUNK + d.len();
            let chunk = SampleChunk {
                field,
                dirs: std::array::from_fn(|k| &columns[k][range.clone()]),
                d,
                value,
                grad,
            };
            choice::run_chosen(F::NOISE, chunk);
        });
    out
}

/// The water's or the clouds' field of `params` at the points of `base` (their
/// directions), through the meshes' lane kernels: the water's `d` is its surface's height
/// above the radius `R`, the clouds' `value` the noise `f` their cut keeps where
/// `f >= cloud_limit`, with the gradient of `f` in space. The texture maps sample the
/// shells here.
pub fn sample_points(shell: Shell, params: &crate::params::Params, base: &BaseSphere) -> Samples {
    match shell {
        Shell::Water => sample_with(base, &super::WaterField::new(params)),
        Shell::Clouds => {
            let field = super::CloudField::new(params);
            let mut s = sample_with(base, &CloudGradient(field));
            // `CloudGradient` sampled `d` as `f`; the displacement is `f ch`.
            let h = params.cloud_height;
            s.d.iter_mut().for_each(|d| *d *= h);
            s
        }
        other => panic!("sample_points samples the water or the clouds, not {other}"),
    }
}

/// The clouds with a height of 1, so that the sampled gradient is the noise's own.
struct CloudGradient(super::CloudField);

impl RadialField for CloudGradient {
    const NOISE: Family = Family::Simplex4;
    fn radius(&self) -> f32 {
        self.0.radius()
    }
    #[inline(always)]
    fn sample<R: Real>(&self, p: [R; 3]) -> Sample<R> {
        let (f, grad) = self.0.cover_grad_r(p);
        Sample {
            d: f,
            grad,
            value: f,
        }
    }
}
