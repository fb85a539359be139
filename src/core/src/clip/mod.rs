//! Cutting a mesh along an iso-line of a scalar field ("marching triangles").
//!
//! Each triangle is clipped against `level >= limit` (Sutherland-Hodgman against one
//! plane in value space). Where an edge crosses the limit, the cut point is found on the
//! true field by root finding (`kernels`), so the cut lies on the iso-line itself rather
//! than on a linear guess.
//!
//! Six passes, all but the second in parallel over chunks of triangles or vertices:
//! 1. evaluate the field's level at every vertex (`kernels`), then classify each chunk's
//!    triangles: kept whole (their corners marked used), dropped, or crossing, which
//!    become polygons with the chunk's crossing edges;
//! 2. number the crossing edges once per welded edge, in order of first use;
//! 3. compute their cut points, in SIMD lanes;
//! 4. fan-triangulate the polygons, marking the vertices and cut points they use;
//! 5. number and write the used ones: the old vertices in their order, then the cut
//!    points in theirs;
//! 6. walk the triangles again and write the kept ones in the new numbers.
//!
//! The kept triangles are not stored between passes 1 and 6 but found again: at 1024
//! segments they are half a million, and moving them through memory cost more than
//! classifying them twice. On a UV sphere the triangles are computed from the grid, not
//! read (`walk`, [`UvGrid`]).
//! A cut point is shared by the triangles on both sides, so the cut shell stays welded.
//! Every pass is a pure function of its input, so the result is the same for any number
//! of threads.

mod kernels;
mod levels;
mod walk;

use crate::mesh::{Mesh, Shared};
use crate::simd::{Real, dispatch};
use crate::sphere::UvGrid;
use glam::Vec3;
use kernels::{CUT_RUN, Crossing, CutPoint, CutRun, KeptRun};
pub(crate) use levels::TaylorBound;
use levels::{LevelScratch, inside_flags};
use rayon::prelude::*;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use std::mem::MaybeUninit;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use walk::{SKIP, Triangles, Visit, word};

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

/// The field a mesh is cut by, evaluated at unit directions of the base sphere, over any
/// [`Real`].
pub(crate) trait IsoSurface: Sync {
    /// The scalar the limit applies to.
    fn level<R: Real>(&self, dir: [R; 3]) -> R;
    /// The level (the bits of [`IsoSurface::level`]) and its gradient with respect to
    /// the direction.
    fn level_grad<R: Real>(&self, dir: [R; 3]) -> (R, [R; 3]);
    /// A bound on the remainder of the level's first-order Taylor expansion, if the field
    /// has one: with it, a cut on a UV grid evaluates the level at few vertices (see
    /// `levels`).
    fn level_taylor(&self) -> Option<TaylorBound>;
    /// The displaced position and exact normal at a direction.
    fn point<R: Real>(&self, dir: [R; 3]) -> ([R; 3], [R; 3]);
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

/// `v` split into consecutive pieces of the given lengths (which sum to at most its
/// length), so that the pieces can be written in parallel.
fn split_lengths<'a, T>(mut v: &'a mut [T], lengths: &[usize]) -> Vec<&'a mut [T]> {
    lengths
        .iter()
        .map(|&len| {
            let (piece, rest) = std::mem::take(&mut v).split_at_mut(len);
            v = rest;
            piece
        })
        .collect()
}

/// The working buffers of a cut, kept between calls so that cutting the animated clouds
/// every frame allocates none of its large buffers once they have grown (only the passes'
/// small lists: chunk lengths, the level pass's rows and anchors, a few kilobytes).
#[derive(Default)]
pub(crate) struct ClipScratch {
    /// For each vertex: 1 where the field's level is at or above the limit, else 0.
    inside: Vec<u8>,
    levels: LevelScratch,
    chunks: Vec<EdgeChunk>,
    crossings: Vec<Crossing>,
    edge_ids: EdgeMap,
    cuts: Vec<CutPoint>,
    /// For each old number (vertices, then cut points as n + their number): whether a
    /// kept triangle uses it.
    used: Vec<AtomicBool>,
    /// The used old numbers of each block of `VERTEX_BLOCK` old numbers.
    blocks: Vec<Vec<u32>>,
    /// For each used old number: its new number (elsewhere stale).
    renumber: Vec<u32>,
    /// For each new vertex: its old number.
    origin: Vec<u32>,
}

/// Old numbers per block of pass 5.
const VERTEX_BLOCK: usize = 16384;

/// No vertex: the unused corners of a polygon.
const NONE: u32 = u32::MAX;

/// One chunk of triangles through the passes: its crossing edges in order of first use in
/// the chunk, with their weld keys; its polygons where a triangle crosses the limit,
/// whose cut numbers (>= n) are the chunk's own until `remap` gives their numbers over the
/// whole mesh; how many fan triangles of each survive, and those triangles (old numbers,
/// cut points as n + their number); and how many triangles the chunk keeps.
#[derive(Default)]
struct EdgeChunk {
    keys: Vec<(u32, u32)>,
    crossings: Vec<Crossing>,
    ids: EdgeMap,
    remap: Vec<u32>,
    polygons: Vec<[u32; 4]>,
    fan_counts: Vec<u8>,
    fans: Vec<[u32; 3]>,
    kept: usize,
}

/// The inside corners of a triangle, a bit each.
#[inline(always)]
fn corner_mask(inside: &[u8], tri: [u32; 3]) -> u8 {
    inside[tri[0] as usize] | inside[tri[1] as usize] << 1 | inside[tri[2] as usize] << 2
}

impl EdgeChunk {
    /// Pass 1 over the chunk's triangles: the kept triangles whole are counted and their
    /// corners marked used; the crossing ones become polygons.
    fn find(
        &mut self,
        triangles: Triangles,
        c: usize,
        n: u32,
        inside: &[u8],
        used: &[AtomicBool],
        weld_of: impl Fn(u32) -> u32,
    ) {
        self.keys.clear();
        self.crossings.clear();
        self.polygons.clear();
        self.ids.clear();
        let mut kept = 0;
        triangles.for_each_touching(c, inside, |visit| match visit {
            Visit::Triangle(tri) => match corner_mask(inside, tri) {
                0 => {}
                7 => {
                    kept += 1;
                    for v in tri {
                        used[v as usize].store(true, Ordering::Relaxed);
                    }
                }
                mask => self.cross(tri, mask, n, &weld_of),
            },
            Visit::Full(run) => {
                kept += run.triangle_count();
                let (top, bottom) = run.used();
                for v in top.chain(bottom) {
                    used[v as usize].store(true, Ordering::Relaxed);
                }
            }
        });
        self.kept = kept;
    }

    /// A triangle of pass 1 with `mask`'s corners inside, and not all: its polygon, with
    /// its crossing edges numbered (out of line, so that the loop over the many whole or
    /// dropped triangles stays small).
    #[inline(never)]
    fn cross(&mut self, tri: [u32; 3], mask: u8, n: u32, weld_of: &impl Fn(u32) -> u32) {
        let ins = [mask & 1 != 0, mask & 2 != 0, mask & 4 != 0];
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

    /// Pass 4 over the chunk's polygons: fan-triangulated, skipping slivers of zero area
    /// where a cut landed on a corner, and their corners marked used.
    fn triangulate(&mut self, n: u32, cuts: &[CutPoint], used: &[AtomicBool]) {
        let EdgeChunk {
            polygons,
            remap,
            fan_counts,
            fans,
            kept,
            ..
        } = self;
        fan_counts.clear();
        fans.clear();
        for poly in polygons.iter() {
            let poly = poly.map(|v| {
                if v != NONE && v >= n {
                    n + remap[(v - n) as usize]
                } else {
                    v
                }
            });
            let len = poly.iter().filter(|&&v| v != NONE).count();
            // A vertex corner's position: the inner end of a cut point beside it (each
            // vertex of a crossing triangle is the inside end of a crossing edge next to it
            // in the polygon; across the UV seam that end is its twin, at the same place).
            let position: [[f32; 3]; 4] = std::array::from_fn(|j| {
                let cut = |id: u32| &cuts[(id - n) as usize];
                match poly[j] {
                    NONE => [0.0; 3],
                    id if id >= n => cut(id).q,
                    _ => {
                        let next = poly[(j + 1) % len];
                        cut(if next >= n {
                            next
                        } else {
                            poly[(j + len - 1) % len]
                        })
                        .inner
                    }
                }
            });
            let mut count = 0;
            for j in 1..len - 1 {
                let [a, b, c] = [0, j, j + 1].map(|k| Vec3::from(position[k]));
                if (b - a).cross(c - a) == Vec3::ZERO {
                    continue;
                }
                let corners = [poly[0], poly[j], poly[j + 1]];
                for id in corners {
                    used[id as usize].store(true, Ordering::Relaxed);
                }
                fans.push(corners);
                count += 1;
            }
            fan_counts.push(count);
        }
        *kept += fans.len();
    }

    /// Pass 6 over the chunk's triangles: the kept ones in the new numbers, into `dst`.
    fn emit(
        &self,
        triangles: Triangles,
        c: usize,
        inside: &[u8],
        renumber: &[u32],
        dst: &mut [MaybeUninit<u32>],
    ) {
        let (mut next, mut polygon, mut fan) = (0, 0, 0);
        let mut put = |t: [u32; 3]| {
            for (k, v) in t.into_iter().enumerate() {
                dst[next + k].write(v);
            }
            next += 3;
        };
        triangles.for_each_touching(c, inside, |visit| match visit {
            Visit::Triangle(tri) => match corner_mask(inside, tri) {
                0 => {}
                7 => put(tri.map(|v| renumber[v as usize])),
                _ => {
                    let count = self.fan_counts[polygon] as usize;
                    for &t in &self.fans[fan..fan + count] {
                        put(t.map(|v| renumber[v as usize]));
                    }
                    polygon += 1;
                    fan += count;
                }
            },
            Visit::Full(run) => {
                // Every corner is used, so the run's top corners have consecutive new
                // numbers, and so do its bottom ones: its triangles are written by
                // arithmetic (the first bottom corner may be unused, so its number is
                // taken from the second).
                let t = renumber[run.top as usize];
                let b = renumber[run.bottom as usize + 1] - 1;
                for d in 0..SKIP {
                    if run.upper {
                        put([t + d + 1, t + d, b + d + 1]);
                    }
                    if run.lower {
                        put([t + d, b + d, b + d + 1]);
                    }
                }
            }
        });
        assert_eq!(next, dst.len(), "the chunk's kept triangles were counted");
    }
}

/// Where a cut's vertices get their positions and normals.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum CutVertices {
    /// Displaced by the cut, with the field's exact normal ([`IsoSurface::point`]): only
    /// the kept vertices are displaced, and the mesh's positions and normals are not read
    /// (it may have none).
    Exact,
    /// The mesh's own (a displaced shell, with its normals); cut points get the field's
    /// position and the normalised interpolation of their edge's normals.
    FromMesh,
}

/// A cut of `mesh` along `level = limit`, keeping the part where the field's level
/// ([`IsoSurface::level`]) at the vertex's direction is at least `limit`.
pub(crate) struct Cut<'a, F> {
    /// The triangles, texture coordinates, colours and weld map (and with
    /// [`CutVertices::FromMesh`], positions and normals) of the shell being cut.
    pub mesh: &'a Mesh,
    /// The base sphere's directions of `mesh`'s vertices, and their components
    /// (`BaseSphere::dir_columns`).
    pub dirs: &'a [[f32; 3]],
    pub columns: &'a [Vec<f32>; 3],
    /// The kept part is where the field's level is at or above `limit`.
    pub limit: f32,
    pub field: &'a F,
    pub vertices: CutVertices,
    /// The UV grid whose triangles `mesh.indices` holds, if it does: they are then
    /// computed instead of read (the result is the same).
    pub grid: Option<UvGrid>,
}

impl<F: IsoSurface> Cut<'_, F> {
    /// The cut mesh, into `out`, reusing its buffers and `scratch`'s.
    pub(crate) fn clip_into(&self, scratch: &mut ClipScratch, out: &mut Mesh) {
        self.find_crossings(scratch);
        self.cut_points(scratch);
        self.triangulate(scratch);
        self.vertices(scratch, out);
        self.indices(scratch, out);
        self.weld_map(scratch, out);
    }

    /// The vertex count of the shell being cut.
    fn n(&self) -> usize {
        self.dirs.len()
    }

    fn weld_of(&self, i: u32) -> u32 {
        self.mesh.weld.as_ref().map_or(i, |w| w[i as usize])
    }

    fn triangles(&self) -> Triangles<'_> {
        Triangles {
            indices: &self.mesh.indices,
            grid: self.grid,
        }
    }

    /// Passes 1 and 2: the field's level at every vertex; the crossing edges, once per
    /// welded edge, numbered in order of first use; the kept triangles whole, counted and their corners marked used; the
    /// others kept in part as polygons of vertex numbers (< n) and cut numbers (>= n).
    /// Chunks of triangles in parallel, then, in chunk order, the chunks' edges get their
    /// numbers: first use in the earliest chunk is first use overall.
    fn find_crossings(&self, scratch: &mut ClipScratch) {
        let n = self.n();
        let ClipScratch {
            inside,
            levels,
            chunks,
            crossings,
            edge_ids,
            used,
            ..
        } = scratch;
        inside_flags(
            self.field,
            self.columns,
            self.grid,
            self.limit,
            levels,
            inside,
        );
        used.clear();
        used.resize_with(n, || AtomicBool::new(false));
        let (inside, used) = (&*inside, &*used);
        let triangles = self.triangles();
        chunks.resize_with(triangles.chunk_count(), Default::default);
        chunks.par_iter_mut().enumerate().for_each(|(c, chunk)| {
            chunk.find(triangles, c, n as u32, inside, used, |i| self.weld_of(i))
        });
        crossings.clear();
        edge_ids.clear();
        for chunk in chunks.iter_mut() {
            chunk.remap.clear();
            for (key, crossing) in chunk.keys.iter().zip(&chunk.crossings) {
                let id = *edge_ids.entry(*key).or_insert_with(|| {
                    crossings.push(*crossing);
                    crossings.len() as u32 - 1
                });
                chunk.remap.push(id);
            }
        }
    }

    /// Pass 3: the cut points, in parallel chunks, each in SIMD lanes.
    fn cut_points(&self, scratch: &mut ClipScratch) {
        let (cuts, crossings) = (&mut scratch.cuts, &scratch.crossings);
        cuts.clear();
        cuts.resize(crossings.len(), CutPoint::default());
        cuts.par_chunks_mut(CUT_RUN)
            .zip(crossings.par_chunks(CUT_RUN))
            .for_each(|(out, edges)| {
                dispatch(CutRun {
                    field: self.field,
                    dirs: self.dirs,
                    limit: self.limit,
                    edges,
                    out,
                });
            });
    }

    /// Pass 4: the kept part of each chunk's crossing triangles, in parallel, and which
    /// vertices and cut points it uses.
    fn triangulate(&self, scratch: &mut ClipScratch) {
        let n = self.n() as u32;
        let ClipScratch {
            chunks, cuts, used, ..
        } = scratch;
        used.resize_with(n as usize + cuts.len(), || AtomicBool::new(false));
        let (cuts, used) = (&*cuts, &*used);
        chunks
            .par_iter_mut()
            .for_each(|chunk| chunk.triangulate(n, cuts, used));
    }

    /// Pass 5: the new vertices, the used old vertices in their order and then the used
    /// cut points in theirs: each block's used numbers in parallel, then, in block order,
    /// the new numbers, then the attributes of the new vertices in parallel.
    fn vertices(&self, scratch: &mut ClipScratch, out: &mut Mesh) {
        let ClipScratch {
            inside,
            used,
            blocks,
            renumber,
            origin,
            ..
        } = scratch;
        blocks.resize_with(used.len().div_ceil(VERTEX_BLOCK), Vec::new);
        let (inside, n) = (&*inside, inside.len());
        blocks
            .par_iter_mut()
            .zip(used.par_chunks(VERTEX_BLOCK))
            .enumerate()
            .for_each(|(b, (ids, used))| {
                ids.clear();
                let start = b * VERTEX_BLOCK;
                let mut k = 0;
                while k < used.len() {
                    let id = start + k;
                    // A used vertex is inside: the clear sky is passed over a word at a time.
                    if id + 8 <= n && k + 8 <= used.len() && word(inside, id) == 0 {
                        k += 8;
                        continue;
                    }
                    if (id >= n || inside[id] != 0) && used[k].load(Ordering::Relaxed) {
                        ids.push(id as u32);
                    }
                    k += 1;
                }
            });
        origin.clear();
        let mut offsets = Vec::with_capacity(blocks.len());
        for ids in blocks.iter() {
            offsets.push(origin.len() as u32);
            origin.extend_from_slice(ids);
        }
        renumber.resize(used.len(), NONE);
        renumber
            .par_chunks_mut(VERTEX_BLOCK)
            .zip(blocks.par_iter().zip(offsets))
            .enumerate()
            .for_each(|(b, (renumber, (ids, offset)))| {
                let start = (b * VERTEX_BLOCK) as u32;
                for (new, &id) in (offset..).zip(ids) {
                    renumber[(id - start) as usize] = new;
                }
            });
        self.write_attributes(origin, &scratch.cuts, &scratch.crossings, out);
    }

    /// The attributes of the new vertices, from their old numbers `origin`: a kept
    /// vertex's own, a cut point's interpolated along its edge.
    fn write_attributes(
        &self,
        origin: &[u32],
        cuts: &[CutPoint],
        crossings: &[Crossing],
        out: &mut Mesh,
    ) {
        let mesh = self.mesh;
        let n = self.n() as u32;
        // For a new vertex: Ok(old vertex) or Err((inside end, outside end, t)).
        let source = |o: u32| match o.checked_sub(n) {
            None => Ok(o as usize),
            Some(c) => {
                let e = crossings[c as usize];
                Err((e.inside as usize, e.outside as usize, cuts[c as usize]))
            }
        };
        fn lerp<const K: usize>(a: [f32; K], b: [f32; K], t: f32) -> [f32; K] {
            std::array::from_fn(|k| a[k] + t * (b[k] - a[k]))
        }
        out.name.clone_from(&mesh.name);
        out.positions.clear();
        out.normals.clear();
        match self.vertices {
            CutVertices::Exact => {
                // The old vertices come first: displace them, then append the cut points.
                let kept = origin.partition_point(|&o| o < n);
                out.positions.resize(kept, [0.0; 3]);
                out.normals.resize(kept, [0.0; 3]);
                out.positions
                    .par_chunks_mut(CUT_RUN)
                    .zip(out.normals.par_chunks_mut(CUT_RUN))
                    .zip(origin[..kept].par_chunks(CUT_RUN))
                    .for_each(|((positions, normals), ids)| {
                        dispatch(KeptRun {
                            field: self.field,
                            columns: self.columns.each_ref().map(|c| &c[..]),
                            ids,
                            positions,
                            normals,
                        })
                    });
                let cut_points = &origin[kept..];
                out.positions
                    .extend(cut_points.iter().map(|&o| cuts[(o - n) as usize].q));
                out.normals
                    .extend(cut_points.iter().map(|&o| cuts[(o - n) as usize].n));
            }
            CutVertices::FromMesh => {
                out.positions
                    .par_extend(origin.par_iter().map(|&o| match source(o) {
                        Ok(v) => mesh.positions[v],
                        Err((_, _, cut)) => cut.q,
                    }));
                out.normals
                    .par_extend(origin.par_iter().map(|&o| match source(o) {
                        Ok(v) => mesh.normals[v],
                        Err((i, o, cut)) => {
                            crate::mesh::normalize(lerp(mesh.normals[i], mesh.normals[o], cut.t))
                        }
                    }));
            }
        }
        reset(&mut out.colors, mesh.colors.is_some());
        if let (Some(dst), Some(c)) = (out.colors.as_mut(), mesh.colors.as_ref()) {
            dst.par_extend(origin.par_iter().map(|&o| match source(o) {
                Ok(v) => c[v],
                Err((i, o, cut)) => lerp(c[i], c[o], cut.t),
            }));
        }
        out.texcoords = mesh.texcoords.as_ref().map(|uv| {
            let mut dst = out.texcoords.take().map(take_shared).unwrap_or_default();
            dst.par_extend(origin.par_iter().map(|&o| match source(o) {
                Ok(v) => uv[v],
                Err((i, o, cut)) => lerp(uv[i], uv[o], cut.t),
            }));
            Arc::new(dst)
        });
    }

    /// Pass 6: the kept triangles in the new numbers, each chunk's written in parallel.
    fn indices(&self, scratch: &mut ClipScratch, out: &mut Mesh) {
        let ClipScratch {
            inside,
            chunks,
            renumber,
            ..
        } = scratch;
        let lengths: Vec<usize> = chunks.iter().map(|c| 3 * c.kept).collect();
        let total = lengths.iter().sum();
        let mut indices = take_shared(std::mem::take(&mut out.indices));
        indices.reserve(total);
        let (inside, renumber) = (&*inside, &*renumber);
        split_lengths(&mut indices.spare_capacity_mut()[..total], &lengths)
            .into_par_iter()
            .zip(chunks.par_iter())
            .enumerate()
            .for_each(|(c, (dst, chunk))| {
                if chunk.kept > 0 {
                    chunk.emit(self.triangles(), c, inside, renumber, dst);
                }
            });
        // SAFETY: each chunk wrote every element of its piece (`emit` asserts it), and
        // the pieces cover 0..total.
        unsafe { indices.set_len(total) };
        out.indices = Arc::new(indices);
    }

    /// The cut mesh's weld map: each kept vertex goes to the first kept vertex of its old
    /// weld class (the class's first vertex where that is kept, as it nearly always is:
    /// the new numbers keep the old order); cut points are their own (they are shared
    /// already).
    fn weld_map(&self, scratch: &mut ClipScratch, out: &mut Mesh) {
        let Some(old) = self.mesh.weld.as_ref() else {
            out.weld = None;
            return;
        };
        let n = self.n() as u32;
        let ClipScratch {
            used,
            renumber,
            origin,
            ..
        } = scratch;
        let is_used = |id: u32| used[id as usize].load(Ordering::Relaxed);
        let mut weld = out.weld.take().map(take_shared).unwrap_or_default();
        weld.par_extend(origin.par_iter().enumerate().map(|(new, &o)| {
            if o >= n || !is_used(old[o as usize]) {
                new as u32
            } else {
                renumber[old[o as usize] as usize]
            }
        }));
        // The rare classes whose first vertex was dropped: their first kept vertex.
        let mut orphans: Vec<(u32, u32)> = origin
            .par_iter()
            .enumerate()
            .filter(|&(_, &o)| o < n && !is_used(old[o as usize]))
            .map(|(new, &o)| (old[o as usize], new as u32))
            .collect();
        orphans.sort_unstable();
        for group in orphans.chunk_by(|a, b| a.0 == b.0) {
            for &(_, new) in group {
                weld[new as usize] = group[0].1;
            }
        }
        out.weld = Some(Arc::new(weld));
    }
}

#[cfg(test)]
#[allow(clippy::field_reassign_with_default)]
mod tests {
    use super::{ClipScratch, Cut, CutVertices};
    use crate::shells::CloudField;
    use crate::sphere::BaseSphere;
    use crate::{Mesh, Params, Shell, SphereKind};

    #[test]
    fn the_cut_walks_the_uv_grid_as_it_reads_the_index_buffer() {
        // On a UV sphere the cut computes the triangles from the grid (with its shortcuts for
        // runs of cells wholly in or out of the clouds); without the grid it reads the index
        // buffer (which `uv_sphere_is_three_js_sphere_geometry` checks): the same mesh either
        // way. A limit of -2 keeps the whole shell (every run of cells is whole, the pole rows'
        // too), 2 keeps nothing.
        for (segments, time, limit) in [
            (64, 0.0, None),
            (100, 3.5, None),
            (256, 11.0, None),
            (40, 0.0, Some(-2.0)),
            (40, 0.0, Some(2.0)),
        ] {
            let mut p = Params::default();
            p.segments = segments;
            p.time = time;
            if let Some(l) = limit {
                p.cloud_limit = l;
            }
            let base = BaseSphere::new(SphereKind::Uv, segments);
            let field = CloudField::new(&p);
            let shell = crate::shells::field::displace(Shell::Clouds, &base, &field);
            for vertices in [CutVertices::Exact, CutVertices::FromMesh] {
                let cut = |grid| {
                    let mut out = Mesh::default();
                    Cut {
                        mesh: &shell,
                        dirs: &base.dirs,
                        columns: base.dir_columns(),
                        limit: p.cloud_limit,
                        field: &field,
                        vertices,
                        grid,
                    }
                    .clip_into(&mut ClipScratch::default(), &mut out);
                    out
                };
                let (computed, read) = (cut(base.grid), cut(None));
                match limit {
                    Some(l) if l < 0.0 => assert_eq!(read.triangle_count(), base.indices.len() / 3),
                    Some(_) => assert_eq!(read.triangle_count(), 0),
                    None => assert!(read.triangle_count() > 100),
                }
                assert_eq!(computed, read, "{segments} segments, {vertices:?}");
            }
        }
    }
}
