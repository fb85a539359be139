//! The mesh every shell is built into and every exporter writes.

use glam::Vec3;
use std::sync::Arc;

/// A buffer that meshes share with their base sphere (the triangles, texture coordinates
/// and weld map of the displaced shells are the sphere's own): cloning it is free, and a
/// mesh that builds its own (the cloud cut) takes its buffer back with `Arc::try_unwrap`
/// when no one else holds it.
pub type Shared<T> = Arc<Vec<T>>;

/// An indexed triangle mesh with per-vertex attributes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// The shell's name: the glTF node and mesh name, the OBJ file's stem.
    pub name: String,
    pub positions: Vec<[f32; 3]>,
    /// Unit vertex normals.
    pub normals: Vec<[f32; 3]>,
    /// Linear RGB vertex colours, where the shell has them (the ground).
    pub colors: Option<Vec<[f32; 3]>>,
    /// TEXCOORD_0, where the base sphere has them (the UV sphere).
    pub texcoords: Option<Shared<[f32; 2]>>,
    /// Counter-clockwise triangles.
    pub indices: Shared<u32>,
    /// For each vertex, the first vertex at the same position (`None`: all distinct).
    pub weld: Option<Shared<u32>>,
}

impl Mesh {
    /// A mesh with no vertices, named `name`.
    pub fn empty(name: &str) -> Mesh {
        Mesh {
            name: name.to_string(),
            positions: Vec::new(),
            normals: Vec::new(),
            colors: None,
            texcoords: None,
            indices: Shared::default(),
            weld: None,
        }
    }

    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// Component-wise minimum and maximum of the positions (glTF POSITION min/max).
    pub fn bounds(&self) -> ([f32; 3], [f32; 3]) {
        let mut min = [f32::INFINITY; 3];
        let mut max = [f32::NEG_INFINITY; 3];
        for p in &self.positions {
            for k in 0..3 {
                min[k] = min[k].min(p[k]);
                max[k] = max[k].max(p[k]);
            }
        }
        (min, max)
    }
}

/// `v / |v|`, computed in f64 so the result is unit length to f32 precision; `(0, 1, 0)`
/// for a zero vector.
#[inline]
pub fn normalize(v: [f32; 3]) -> [f32; 3] {
    let v = Vec3::from(v).as_dvec3();
    let len = v.length();
    if len > 0.0 && len.is_finite() {
        (v / len).as_vec3().to_array()
    } else {
        [0.0, 1.0, 0.0]
    }
}

/// The undirected edges of the triangles `indices` (three per triangle), each once, sorted
/// by (lower, higher) vertex, and each corner's edge: corner `c` of a triangle joins its
/// vertex to the next corner's. This is how Blender keeps a mesh's edges (`.edge_verts`,
/// `.corner_edge`); the add-on gives them with a new topology, so that Blender need not
/// find them itself (about 180 ms for the clouds at 1024 segments in Blender 4.5).
///
/// Linear in the corners: a counting sort of the corners by their edge's lower vertex (a
/// bucket per vertex), then each bucket, a handful of corners, sorted by (higher vertex,
/// corner) and its runs numbered, ranges of buckets in parallel. The result does not
/// depend on the thread count.
#[cfg(any(feature = "python", test))]
pub fn triangle_edges(indices: &[u32]) -> (Vec<[u32; 2]>, Vec<u32>) {
    use rayon::prelude::*;
    assert!(
        indices.len().is_multiple_of(3),
        "triangle_edges: three indices a triangle"
    );
    assert!(
        indices.len() < u32::MAX as usize,
        "triangle_edges: corners are numbered in u32"
    );
    /// `f(corner, lower, higher)` for each corner's edge, in corner order.
    #[inline(always)]
    fn for_each_edge(indices: &[u32], mut f: impl FnMut(usize, u32, u32)) {
        for (t, v) in indices.chunks_exact(3).enumerate() {
            for (k, (a, b)) in [(v[0], v[1]), (v[1], v[2]), (v[2], v[0])]
                .into_iter()
                .enumerate()
            {
                f(3 * t + k, a.min(b), a.max(b));
            }
        }
    }
    let vertices = indices
        .par_iter()
        .copied()
        .max()
        .map_or(0, |m| m as usize + 1);
    // The corners in a few chunks of whole triangles; each chunk counts its corners per
    // lower vertex, and its slots in a bucket follow the earlier chunks' (so a bucket is
    // in corner order, whatever the thread count), and fills them. Memory: chunks x
    // vertices counters, at most 8 (1 M vertices: 32 MB).
    let chunk = (indices.len() / 3)
        .div_ceil(rayon::current_num_threads().clamp(1, 8))
        .max(1)
        * 3;
    let chunks: Vec<&[u32]> = indices.chunks(chunk).collect();
    let mut slots: Vec<Vec<u32>> = chunks
        .par_iter()
        .map(|part| {
            let mut n = vec![0u32; vertices];
            for_each_edge(part, |_, lo, _| n[lo as usize] += 1);
            n
        })
        .collect();
    let mut start = vec![0u32; vertices + 1];
    let mut next = 0u32;
    for v in 0..vertices {
        start[v] = next;
        for n in slots.iter_mut() {
            (n[v], next) = (next, next + n[v]);
        }
    }
    start[vertices] = next;
    // The buckets: (higher vertex, corner) each.
    let mut keys = vec![0u64; indices.len()];
    let out = Scatter(keys.as_mut_ptr());
    slots
        .par_iter_mut()
        .zip(chunks.par_iter())
        .enumerate()
        .for_each(|(k, (at, part))| {
            for_each_edge(part, |c, lo, hi| {
                let slot = &mut at[lo as usize];
                // SAFETY: the slots of all chunks are distinct and below indices.len():
                // chunk k's slots for vertex v are its own range of v's bucket.
                unsafe { out.write(*slot as usize, (hi as u64) << 32 | (k * chunk + c) as u64) };
                *slot += 1;
            });
        });
    drop(slots);
    // Vertex ranges of about equal corner counts, a few per thread.
    let ranges = ranges_of(&start, rayon::current_num_threads() * 8);
    // Each bucket sorted, and its edges counted.
    let mut rest: &mut [u64] = &mut keys;
    let mut pieces = Vec::with_capacity(ranges.len());
    for &(v0, v1) in &ranges {
        let (piece, tail) = rest.split_at_mut((start[v1] - start[v0]) as usize);
        pieces.push((v0, v1, piece));
        rest = tail;
    }
    let counts: Vec<u32> = pieces
        .par_iter_mut()
        .map(|(v0, v1, piece)| {
            let base = start[*v0];
            let mut edges = 0;
            for v in *v0..*v1 {
                let bucket = &mut piece[(start[v] - base) as usize..(start[v + 1] - base) as usize];
                bucket.sort_unstable();
                edges += runs(bucket);
            }
            edges
        })
        .collect();
    let mut first = Vec::with_capacity(counts.len());
    let mut total = 0u32;
    for &n in &counts {
        first.push(total);
        total += n;
    }
    // The edges, numbered in (lower, higher) order, and each corner's.
    let mut edges = vec![[0u32; 2]; total as usize];
    let mut corner_edge = vec![0u32; indices.len()];
    let to = Scatter(corner_edge.as_mut_ptr());
    let mut rest: &mut [[u32; 2]] = &mut edges;
    let mut outs = Vec::with_capacity(counts.len());
    for &n in &counts {
        let (out, tail) = rest.split_at_mut(n as usize);
        outs.push(out);
        rest = tail;
    }
    pieces
        .par_iter()
        .zip(outs.par_iter_mut())
        .zip(first.par_iter())
        .for_each(|(((v0, v1, piece), out), &id0)| {
            let base = start[*v0];
            let mut e = 0usize;
            for v in *v0..*v1 {
                let bucket = &piece[(start[v] - base) as usize..(start[v + 1] - base) as usize];
                let mut last = u64::MAX;
                for &key in bucket {
                    let hi = key >> 32;
                    if hi != last {
                        out[e] = [v as u32, hi as u32];
                        e += 1;
                        last = hi;
                    }
                    // SAFETY: every corner is in exactly one bucket, once.
                    unsafe { to.write(key as u32 as usize, id0 + e as u32 - 1) };
                }
            }
        });
    (edges, corner_edge)
}

/// A buffer that threads write at distinct indices, each written once.
#[cfg(any(feature = "python", test))]
#[derive(Clone, Copy)]
struct Scatter<T>(*mut T);

// SAFETY: the writers' indices are disjoint (each `write` says why), and the buffer
// outlives them (it is read after the parallel pass).
#[cfg(any(feature = "python", test))]
unsafe impl<T: Send> Sync for Scatter<T> {}

#[cfg(any(feature = "python", test))]
impl<T> Scatter<T> {
    /// # Safety
    /// `i` is in bounds of the buffer, and no other thread writes or reads index `i`
    /// during the parallel pass.
    #[inline(always)]
    unsafe fn write(&self, i: usize, value: T) {
        unsafe { self.0.add(i).write(value) }
    }
}

/// The number of distinct higher vertices in a sorted bucket.
#[cfg(any(feature = "python", test))]
fn runs(bucket: &[u64]) -> u32 {
    let mut n = 0;
    let mut last = u64::MAX;
    for &key in bucket {
        if key >> 32 != last {
            n += 1;
            last = key >> 32;
        }
    }
    n
}

/// `start` (bucket offsets, one more than buckets) split into at most `pieces` ranges of
/// buckets `(v0, v1)` holding about equal numbers of entries, covering every bucket.
#[cfg(any(feature = "python", test))]
fn ranges_of(start: &[u32], pieces: usize) -> Vec<(usize, usize)> {
    let buckets = start.len() - 1;
    let total = start[buckets] as u64;
    let mut ranges = Vec::with_capacity(pieces);
    let mut v0 = 0;
    for k in 1..=pieces as u64 {
        let goal = (total * k).div_ceil(pieces as u64) as u32;
        let v1 = if k == pieces as u64 {
            buckets
        } else {
            start.partition_point(|&s| s < goal).min(buckets).max(v0)
        };
        if v1 > v0 {
            ranges.push((v0, v1));
            v0 = v1;
        }
    }
    ranges
}

#[cfg(test)]
mod tests {
    use super::triangle_edges;

    /// The edges as a plain sort of every corner's (edge, corner) finds them.
    fn sorted_edges(idx: &[u32]) -> (Vec<[u32; 2]>, Vec<u32>) {
        let mut keys: Vec<([u32; 2], usize)> = (0..idx.len())
            .map(|c| {
                let (a, b) = (idx[c], idx[c - c % 3 + (c % 3 + 1) % 3]);
                ([a.min(b), a.max(b)], c)
            })
            .collect();
        keys.sort();
        let mut edges: Vec<[u32; 2]> = Vec::new();
        let mut corner = vec![0; idx.len()];
        for (e, c) in keys {
            if edges.last() != Some(&e) {
                edges.push(e);
            }
            corner[c] = edges.len() as u32 - 1;
        }
        (edges, corner)
    }

    /// On the UV and ico spheres' triangles, in their order and shuffled, and on a strip
    /// with repeated and degenerate triangles, the counting sort finds what the plain sort
    /// finds, edge for edge and corner for corner.
    #[test]
    fn edges_equal_a_plain_sort_of_the_corners() {
        let mut cases: Vec<Vec<u32>> = Vec::new();
        for kind in [crate::SphereKind::Uv, crate::SphereKind::Ico] {
            let sphere = crate::sphere::BaseSphere::new(kind, 24);
            cases.push(sphere.indices.to_vec());
        }
        let mut shuffled: Vec<[u32; 3]> = bytemuck::cast_slice(&cases[0]).to_vec();
        let mut state = 0x9e37_79b9_u32;
        for i in (1..shuffled.len()).rev() {
            state ^= state << 13;
            state ^= state >> 17;
            state ^= state << 5;
            shuffled.swap(i, state as usize % (i + 1));
        }
        cases.push(bytemuck::cast_slice(&shuffled).to_vec());
        cases.push(vec![0, 1, 2, 2, 1, 0, 3, 3, 4, 0, 1, 2, 7, 7, 7]);
        cases.push(Vec::new());
        for idx in &cases {
            assert_eq!(
                triangle_edges(idx),
                sorted_edges(idx),
                "{} corners",
                idx.len()
            );
        }
    }

    /// Two triangles sharing the edge 1-2: five edges, the shared one once, and every
    /// corner's edge joins its vertex to the next corner's.
    #[test]
    fn edges_are_found_once_and_corners_point_at_theirs() {
        let idx = [0, 1, 2, 2, 1, 3];
        let (edges, corner) = triangle_edges(&idx);
        assert_eq!(edges, vec![[0, 1], [0, 2], [1, 2], [1, 3], [2, 3]]);
        for c in 0..idx.len() {
            let next = idx[c - c % 3 + (c % 3 + 1) % 3];
            let e = edges[corner[c] as usize];
            assert_eq!(e, [idx[c].min(next), idx[c].max(next)], "corner {c}");
        }
    }
}
