//! The edges of a triangle mesh as Blender keeps them (`.edge_verts`, `.corner_edge`):
//! the add-on gives them with each new topology of the clouds, so that Blender need not
//! find them itself, which costs it most of the clouds' update (PERFORMANCE.md, "Live in
//! Blender, 2026-12-18").
//!
//! Linear in the corners: a counting sort of the corners by their edge's lower vertex (a
//! bucket per vertex), then each bucket, a handful of corners, sorted by (higher vertex,
//! corner) and its runs numbered, ranges of buckets in parallel. The result does not
//! depend on the thread count, nor on the scratch it is given. The buckets and counters
//! are scratch a caller keeps ([`EdgeScratch`]): a frame handler that asked with fresh
//! buffers every frame would have them allocated, zeroed and faulted in again each time.

use rayon::prelude::*;

/// The buffers [`triangle_edges`] works in, kept for the next call: per-chunk
/// counters (chunks x vertices), the bucket offsets, and the buckets (a u64 per corner).
/// Plain memory, no state: any scratch gives the same result.
#[derive(Debug, Default)]
pub struct EdgeScratch {
    counts: Vec<Vec<u32>>,
    start: Vec<u32>,
    keys: Vec<u64>,
}

/// The undirected edges of the triangles `indices` (three per triangle), each once, sorted
/// by (lower, higher) vertex, and each corner's edge: corner `c` of a triangle joins its
/// vertex to the next corner's. It works in `scratch`'s buffers, and leaves them grown for
/// the next call.
pub fn triangle_edges(scratch: &mut EdgeScratch, indices: &[u32]) -> (Vec<[u32; 2]>, Vec<u32>) {
    assert!(
        indices.len().is_multiple_of(3),
        "triangle_edges: three indices a triangle"
    );
    assert!(
        indices.len() < u32::MAX as usize,
        "triangle_edges: corners are numbered in u32"
    );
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
    let EdgeScratch {
        counts: slots,
        start,
        keys,
    } = scratch;
    count_corners(&chunks, vertices, slots);
    bucket_offsets(slots, vertices, start);
    fill_buckets(&chunks, chunk, slots, indices.len(), keys);
    // Vertex ranges of about equal corner counts, a few per thread.
    let ranges = ranges_of(start, rayon::current_num_threads() * 8);
    let (pieces, counts) = sort_buckets(keys, start, &ranges);
    number_edges(&pieces, &counts, start, indices.len())
}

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

/// Each chunk's corner count per lower vertex, into `slots[chunk][vertex]`.
fn count_corners(chunks: &[&[u32]], vertices: usize, slots: &mut Vec<Vec<u32>>) {
    slots.resize_with(chunks.len(), Vec::new);
    slots
        .par_iter_mut()
        .zip(chunks.par_iter())
        .for_each(|(n, part)| {
            n.clear();
            n.resize(vertices, 0);
            for_each_edge(part, |_, lo, _| n[lo as usize] += 1);
        });
}

/// The buckets' offsets into `start` (one more than vertices), and each chunk's counts
/// turned into its first slot in each bucket, after the earlier chunks'.
fn bucket_offsets(slots: &mut [Vec<u32>], vertices: usize, start: &mut Vec<u32>) {
    start.clear();
    start.resize(vertices + 1, 0);
    let mut next = 0u32;
    for v in 0..vertices {
        start[v] = next;
        for n in slots.iter_mut() {
            (n[v], next) = (next, next + n[v]);
        }
    }
    start[vertices] = next;
}

/// The buckets, `corners` keys of (higher vertex, corner) each, filled by every chunk in
/// parallel at its slots.
fn fill_buckets(
    chunks: &[&[u32]],
    chunk: usize,
    slots: &mut [Vec<u32>],
    corners: usize,
    keys: &mut Vec<u64>,
) {
    // Not zeroed: the scatter writes every one of them.
    keys.clear();
    keys.reserve(corners);
    let out = Scatter(keys.as_mut_ptr());
    slots
        .par_iter_mut()
        .zip(chunks.par_iter())
        .enumerate()
        .for_each(|(k, (at, part))| {
            for_each_edge(part, |c, lo, hi| {
                let slot = &mut at[lo as usize];
                // SAFETY: the slots of all chunks are distinct and below `corners`: chunk
                // k's slots for vertex v are its own range of v's bucket.
                unsafe { out.write(*slot as usize, (hi as u64) << 32 | (k * chunk + c) as u64) };
                *slot += 1;
            });
        });
    // SAFETY: the scatter wrote each of the `corners` slots once (the buckets' sizes are
    // the corner counts, which sum to `corners`).
    unsafe { keys.set_len(corners) };
}

/// A range of buckets `(v0, v1)` and its keys.
type Piece<'a> = (usize, usize, &'a mut [u64]);

/// Each bucket sorted, by ranges of buckets in parallel; each range's edge count.
fn sort_buckets<'a>(
    keys: &'a mut [u64],
    start: &[u32],
    ranges: &[(usize, usize)],
) -> (Vec<Piece<'a>>, Vec<u32>) {
    let mut rest = keys;
    let mut pieces = Vec::with_capacity(ranges.len());
    for &(v0, v1) in ranges {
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
    (pieces, counts)
}

/// The edges, numbered in (lower, higher) order from the sorted buckets, and each of the
/// `corners` corners' edge.
fn number_edges(
    pieces: &[Piece<'_>],
    counts: &[u32],
    start: &[u32],
    corners: usize,
) -> (Vec<[u32; 2]>, Vec<u32>) {
    let mut first = Vec::with_capacity(counts.len());
    let mut total = 0u32;
    for &n in counts {
        first.push(total);
        total += n;
    }
    let mut edges: Vec<[u32; 2]> = Vec::with_capacity(total as usize);
    let mut corner_edge: Vec<u32> = Vec::with_capacity(corners);
    let to = Scatter(corner_edge.as_mut_ptr());
    let mut rest = &mut edges.spare_capacity_mut()[..total as usize];
    let mut outs = Vec::with_capacity(counts.len());
    for &n in counts {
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
                        out[e].write([v as u32, hi as u32]);
                        e += 1;
                        last = hi;
                    }
                    // SAFETY: every corner is in exactly one bucket, once.
                    unsafe { to.write(key as u32 as usize, id0 + e as u32 - 1) };
                }
            }
        });
    // SAFETY: each piece wrote its `counts` edges (its runs, as counted above), and each
    // corner, in exactly one bucket, had its edge written.
    unsafe {
        edges.set_len(total as usize);
        corner_edge.set_len(corners);
    }
    (edges, corner_edge)
}

/// A buffer that threads write at distinct indices, each written once.
#[derive(Clone, Copy)]
struct Scatter<T>(*mut T);

// SAFETY: the writers' indices are disjoint (each `write` says why), and the buffer
// outlives them (it is read after the parallel pass).
unsafe impl<T: Send> Sync for Scatter<T> {}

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
    use super::EdgeScratch;

    /// The edges found in fresh scratch.
    fn triangle_edges(idx: &[u32]) -> (Vec<[u32; 2]>, Vec<u32>) {
        super::triangle_edges(&mut EdgeScratch::default(), idx)
    }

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
        // One scratch kept through every case, in both orders: larger meshes after
        // smaller and smaller after larger, as a handler's cut grows and shrinks.
        let mut scratch = EdgeScratch::default();
        for idx in cases.iter().chain(cases.iter().rev()) {
            let plain = sorted_edges(idx);
            assert_eq!(triangle_edges(idx), plain, "{} corners", idx.len());
            assert_eq!(
                super::triangle_edges(&mut scratch, idx),
                plain,
                "{} corners, kept scratch",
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
