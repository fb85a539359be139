//! Cutting a mesh along an iso-line of a scalar field ("marching triangles").
//!
//! Each triangle is clipped against `value >= limit` (Sutherland-Hodgman against one
//! plane in value space). Where an edge crosses the limit, the cut point is found on the
//! base sphere's arc by the Illinois variant of regula falsi (Dowell and Jarratt, BIT 11,
//! 1971) on the true field, so the cut lies on the iso-line itself rather than on a linear
//! guess. `ROOT_STEPS` = 8 was tuned on the default clouds at 96 segments: 4 steps left
//! level errors up to 5e-3, 6 up to 2e-4, 8 under 3e-6.
//!
//! Three passes: find the crossing edges (once per welded edge, in order of first use),
//! compute their cut points in parallel and in SIMD lanes, then assemble the triangles.
//! A cut point is shared by the triangles on both sides, so the cut shell stays welded.
//! Vertices no kept triangle uses are dropped, in order.

use crate::mesh::{Mesh, Shared};
use crate::simd::{LaneFn, Real, Simd, dispatch, gather3_by};
use glam::Vec3;
use rayon::prelude::*;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use std::sync::Arc;

/// A multiplicative hash for the edge map's `(u32, u32)` keys (Fibonacci hashing, Knuth
/// TAOCP 6.4): the keys are vertex numbers, not attacker-chosen, so SipHash's protection
/// is not needed and its cost (a fifth of the clip) is.
#[derive(Default)]
struct EdgeHasher(u64);

impl Hasher for EdgeHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(b as u64);
        }
    }
    fn write_u32(&mut self, v: u32) {
        self.write_u64(v as u64);
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = (self.0.rotate_left(32) ^ v).wrapping_mul(0x9e37_79b9_7f4a_7c15);
    }
}

type EdgeMap = HashMap<(u32, u32), u32, BuildHasherDefault<EdgeHasher>>;

const ROOT_STEPS: usize = 8;

/// The field a mesh is cut by, evaluated at unit directions of the base sphere, over any
/// [`Real`].
pub trait IsoSurface: Sync {
    /// The scalar the limit applies to.
    fn level<R: Real>(&self, dir: [R; 3]) -> R;
    /// The displaced position and exact normal at a direction.
    fn point<R: Real>(&self, dir: [R; 3]) -> ([R; 3], [R; 3]);
}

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
/// `t`).
#[inline(always)]
fn root<R: Real>(field: &impl IsoSurface, a: [R; 3], b: [R; 3], fa: R, fb: R, limit: R) -> R {
    let (zero, one, half) = (R::splat(0.0), R::splat(1.0), R::splat(0.5));
    let (mut t0, mut t1) = (zero, one);
    let (mut f0, mut f1) = (fa, fb);
    // side: +1 after the last step replaced t1, -1 after it replaced t0, 0 at first.
    let mut side = zero;
    let mut t = f0.div(f0 - f1);
    let mut done = zero;
    for _ in 0..ROOT_STEPS {
        let ft = field.level(lerp_unit(a, b, t)) - limit;
        done = done.max(R::splat(1e-7).gt(ft.abs()));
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
    }
    t.max(zero).min(one)
}

/// A crossing edge: from its inside vertex to its outside vertex.
#[derive(Clone, Copy)]
struct Crossing {
    inside: u32,
    outside: u32,
}

/// A cut point: position, exact normal and the parameter along its edge.
#[derive(Clone, Copy, Default)]
struct CutPoint {
    q: [f32; 3],
    n: [f32; 3],
    t: f32,
}

/// Cut points of a run of crossings, in lanes.
struct CutRun<'a, F> {
    field: &'a F,
    dirs: &'a [[f32; 3]],
    values: &'a [f32],
    limit: f32,
    edges: &'a [Crossing],
    out: &'a mut [CutPoint],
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
            let fa = V::from_fn(|l| self.values[e(l).inside as usize] - self.limit);
            let fb = V::from_fn(|l| self.values[e(l).outside as usize] - self.limit);
            let t = root(self.field, a, b, fa, fb, limit);
            let (q, nrm) = self.field.point(lerp_unit(a, b, t));
            let q = [q[0].to_array(), q[1].to_array(), q[2].to_array()];
            let nrm = [nrm[0].to_array(), nrm[1].to_array(), nrm[2].to_array()];
            let t = t.to_array();
            for l in 0..V::LANES.min(n - i) {
                self.out[i + l] = CutPoint {
                    q: [q[0][l], q[1][l], q[2][l]],
                    n: [nrm[0][l], nrm[1][l], nrm[2][l]],
                    t: t[l],
                };
            }
            i += V::LANES;
        }
    }
}

/// An empty attribute buffer (its allocation kept) where `keep`, else none.
fn reset<T>(v: &mut Option<Vec<T>>, keep: bool) {
    match v {
        Some(v) if keep => v.clear(),
        _ => *v = keep.then(Vec::new),
    }
}

/// The buffer of `v` to write anew: its allocation where `v` holds the only reference,
/// else a new one.
fn take_shared<T>(v: Shared<T>) -> Vec<T> {
    let mut v = Arc::try_unwrap(v).unwrap_or_default();
    v.clear();
    v
}

/// The working buffers of a cut, kept between calls so that cutting the animated clouds
/// every frame allocates nothing once they have grown.
#[derive(Default)]
pub struct ClipScratch {
    chunks: Vec<EdgeChunk>,
    remap: Vec<u32>,
    crossings: Vec<Crossing>,
    edge_ids: EdgeMap,
    polygons: Vec<[u32; 4]>,
    cuts: Vec<CutPoint>,
    renumber: Vec<u32>,
    origin: Vec<u32>,
    first: Vec<u32>,
}

/// Triangles per chunk of pass 1.
const TRIANGLE_CHUNK: usize = 8192;

/// No vertex: the unused corners of a polygon, and vertices not (yet) renumbered.
const NONE: u32 = u32::MAX;

/// Pass 1 over one chunk of triangles: its crossing edges in order of first use in the
/// chunk, with their weld keys, and its kept polygons, whose cut numbers (>= n) are the
/// chunk's own.
#[derive(Default)]
struct EdgeChunk {
    keys: Vec<(u32, u32)>,
    crossings: Vec<Crossing>,
    polygons: Vec<[u32; 4]>,
    ids: EdgeMap,
}

impl EdgeChunk {
    fn find(
        &mut self,
        indices: &[u32],
        n: u32,
        inside: impl Fn(u32) -> bool,
        weld_of: impl Fn(u32) -> u32,
    ) {
        self.keys.clear();
        self.crossings.clear();
        self.polygons.clear();
        self.ids.clear();
        for tri in indices.chunks_exact(3) {
            let ins = [inside(tri[0]), inside(tri[1]), inside(tri[2])];
            if !ins.iter().any(|&b| b) {
                continue;
            }
            let mut poly = [NONE; 4];
            let mut len = 0;
            for k in 0..3 {
                let (a, b) = (tri[k], tri[(k + 1) % 3]);
                if ins[k] {
                    poly[len] = a;
                    len += 1;
                }
                if ins[k] != ins[(k + 1) % 3] {
                    let (wa, wb) = (weld_of(a), weld_of(b));
                    let key = (wa.min(wb), wa.max(wb));
                    let (i, o) = if ins[k] { (a, b) } else { (b, a) };
                    let id = *self.ids.entry(key).or_insert_with(|| {
                        self.keys.push(key);
                        self.crossings.push(Crossing {
                            inside: i,
                            outside: o,
                        });
                        self.crossings.len() as u32 - 1
                    });
                    poly[len] = n + id;
                    len += 1;
                }
            }
            self.polygons.push(poly);
        }
    }
}

/// A cut of `mesh` along `value = limit`, keeping the part where `values[i] >= limit`.
pub struct Cut<'a, F> {
    pub mesh: &'a Mesh,
    /// The base sphere's directions of `mesh`'s vertices.
    pub dirs: &'a [[f32; 3]],
    /// The field's value at each vertex.
    pub values: &'a [f32],
    pub limit: f32,
    pub field: &'a F,
    /// Cut points get the field's exact normal when set, else the normalised
    /// interpolation of their edge's normals.
    pub exact_normals: bool,
}

impl<F: IsoSurface> Cut<'_, F> {
    /// The cut mesh, into `out`, reusing its buffers and `scratch`'s.
    pub fn clip_into(&self, scratch: &mut ClipScratch, out: &mut Mesh) {
        self.find_crossings(scratch);
        self.cut_points(scratch);
        self.assemble(scratch, out);
        self.weld_map(scratch, out);
    }

    fn inside(&self, i: u32) -> bool {
        self.values[i as usize] >= self.limit
    }

    fn weld_of(&self, i: u32) -> u32 {
        self.mesh.weld.as_ref().map_or(i, |w| w[i as usize])
    }

    /// Pass 1: the crossing edges, once per welded edge, numbered in order of first use;
    /// for each kept triangle its polygon, as vertex numbers (< n) or cut numbers (>= n).
    /// Chunks of triangles in parallel, then, in chunk order, the chunks' edges get their
    /// numbers: first use in the earliest chunk is first use overall.
    fn find_crossings(&self, scratch: &mut ClipScratch) {
        let n = self.mesh.vertex_count() as u32;
        let ClipScratch {
            chunks,
            remap,
            crossings,
            edge_ids,
            polygons,
            ..
        } = scratch;
        let indices = &self.mesh.indices;
        chunks.resize_with(indices.len().div_ceil(3 * TRIANGLE_CHUNK), Default::default);
        chunks
            .par_iter_mut()
            .zip(indices.par_chunks(3 * TRIANGLE_CHUNK))
            .for_each(|(chunk, indices)| {
                chunk.find(indices, n, |i| self.inside(i), |i| self.weld_of(i))
            });
        crossings.clear();
        edge_ids.clear();
        polygons.clear();
        for chunk in chunks.iter() {
            remap.clear();
            for (key, crossing) in chunk.keys.iter().zip(&chunk.crossings) {
                let id = *edge_ids.entry(*key).or_insert_with(|| {
                    crossings.push(*crossing);
                    crossings.len() as u32 - 1
                });
                remap.push(id);
            }
            let remap: &[u32] = remap;
            polygons.extend(chunk.polygons.iter().map(|poly| {
                poly.map(|v| {
                    if v != NONE && v >= n {
                        n + remap[(v - n) as usize]
                    } else {
                        v
                    }
                })
            }));
        }
    }

    /// Pass 2: the cut points, in parallel chunks, each in SIMD lanes.
    fn cut_points(&self, scratch: &mut ClipScratch) {
        let (cuts, crossings) = (&mut scratch.cuts, &scratch.crossings);
        cuts.clear();
        cuts.resize(crossings.len(), CutPoint::default());
        cuts.par_chunks_mut(256)
            .zip(crossings.par_chunks(256))
            .for_each(|(out, edges)| {
                dispatch(CutRun {
                    field: self.field,
                    dirs: self.dirs,
                    values: self.values,
                    limit: self.limit,
                    edges,
                    out,
                });
            });
    }

    /// Pass 3: the kept triangles, fan-triangulated from the polygons, skipping slivers of
    /// zero area where a cut landed on a corner. Kept vertices and cut points get new
    /// numbers in order of use.
    fn assemble(&self, scratch: &mut ClipScratch, out: &mut Mesh) {
        let mesh = self.mesh;
        let n = mesh.vertex_count() as u32;
        out.name.clone_from(&mesh.name);
        out.positions.clear();
        out.normals.clear();
        let mut indices = take_shared(std::mem::take(&mut out.indices));
        reset(&mut out.colors, mesh.colors.is_some());
        let mut texcoords = mesh
            .texcoords
            .as_ref()
            .map(|_| out.texcoords.take().map(take_shared).unwrap_or_default());
        let ClipScratch {
            renumber,
            origin,
            cuts,
            crossings,
            polygons,
            ..
        } = scratch;
        renumber.clear();
        renumber.resize(n as usize + crossings.len(), NONE);
        origin.clear();
        let corner = |id: u32| {
            if id < n {
                mesh.positions[id as usize]
            } else {
                cuts[(id - n) as usize].q
            }
        };
        for poly in polygons.iter() {
            let len = poly.iter().filter(|&&v| v != NONE).count();
            for j in 1..len - 1 {
                let corners = [poly[0], poly[j], poly[j + 1]];
                let [a, b, c] = corners.map(|id| Vec3::from(corner(id)));
                if (b - a).cross(c - a) == Vec3::ZERO {
                    continue;
                }
                for id in corners {
                    if renumber[id as usize] == NONE {
                        renumber[id as usize] = out.positions.len() as u32;
                        // origin[new]: the old vertex a new one keeps (NONE for cut points).
                        origin.push(if id < n { id } else { NONE });
                        match id.checked_sub(n) {
                            None => self.keep_vertex(id as usize, out, texcoords.as_mut()),
                            Some(c) => self.push_cut(
                                crossings[c as usize],
                                cuts[c as usize],
                                out,
                                texcoords.as_mut(),
                            ),
                        }
                    }
                    indices.push(renumber[id as usize]);
                }
            }
        }
        out.indices = Arc::new(indices);
        out.texcoords = texcoords.map(Arc::new);
    }

    /// Appends kept vertex `k` of the mesh to `out`.
    fn keep_vertex(&self, k: usize, out: &mut Mesh, texcoords: Option<&mut Vec<[f32; 2]>>) {
        let mesh = self.mesh;
        out.positions.push(mesh.positions[k]);
        out.normals.push(mesh.normals[k]);
        if let (Some(o), Some(c)) = (out.colors.as_mut(), mesh.colors.as_ref()) {
            o.push(c[k]);
        }
        if let (Some(o), Some(uv)) = (texcoords, mesh.texcoords.as_ref()) {
            o.push(uv[k]);
        }
    }

    /// Appends the cut point of edge `e` to `out`, its attributes interpolated along the
    /// edge.
    fn push_cut(
        &self,
        e: Crossing,
        cut: CutPoint,
        out: &mut Mesh,
        texcoords: Option<&mut Vec<[f32; 2]>>,
    ) {
        let mesh = self.mesh;
        let (i, o, t) = (e.inside as usize, e.outside as usize, cut.t);
        let lerp = |a: [f32; 3], b: [f32; 3]| [0, 1, 2].map(|k| a[k] + t * (b[k] - a[k]));
        out.positions.push(cut.q);
        out.normals.push(if self.exact_normals {
            cut.n
        } else {
            crate::mesh::normalize(lerp(mesh.normals[i], mesh.normals[o]))
        });
        if let (Some(oc), Some(c)) = (out.colors.as_mut(), mesh.colors.as_ref()) {
            oc.push(lerp(c[i], c[o]));
        }
        if let (Some(ou), Some(uv)) = (texcoords, mesh.texcoords.as_ref()) {
            let (ui, uo) = (uv[i], uv[o]);
            ou.push([ui[0] + t * (uo[0] - ui[0]), ui[1] + t * (uo[1] - ui[1])]);
        }
    }

    /// The cut mesh's weld map: each kept vertex goes to the first kept vertex of its old
    /// weld class; cut points are their own (they are shared already).
    fn weld_map(&self, scratch: &mut ClipScratch, out: &mut Mesh) {
        let Some(old) = self.mesh.weld.as_ref() else {
            out.weld = None;
            return;
        };
        let (first, origin) = (&mut scratch.first, &scratch.origin);
        first.clear();
        first.resize(self.mesh.vertex_count(), NONE);
        let mut weld = out.weld.take().map(take_shared).unwrap_or_default();
        weld.extend(origin.iter().enumerate().map(|(new, &o)| {
            let new = new as u32;
            if o == NONE {
                return new;
            }
            let class = &mut first[old[o as usize] as usize];
            if *class == NONE {
                *class = new;
            }
            *class
        }));
        out.weld = Some(Arc::new(weld));
    }
}
