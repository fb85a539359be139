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
#[cfg(any(feature = "python", test))]
pub fn triangle_edges(indices: &[u32]) -> (Vec<[u32; 2]>, Vec<u32>) {
    use rayon::prelude::*;
    assert!(
        indices.len().is_multiple_of(3),
        "triangle_edges: three indices a triangle"
    );
    let mut keys: Vec<(u64, u32)> = (0..indices.len())
        .into_par_iter()
        .map(|c| {
            let first = c - c % 3;
            let (a, b) = (indices[c], indices[first + (c % 3 + 1) % 3]);
            let (lo, hi) = (a.min(b) as u64, a.max(b) as u64);
            ((lo << 32) | hi, c as u32)
        })
        .collect();
    keys.par_sort_unstable();
    let mut edges: Vec<[u32; 2]> = Vec::with_capacity(keys.len() / 2 + 1);
    let mut corner_edge = vec![0u32; indices.len()];
    let mut last = u64::MAX;
    for &(key, corner) in &keys {
        if key != last {
            edges.push([(key >> 32) as u32, key as u32]);
            last = key;
        }
        corner_edge[corner as usize] = (edges.len() - 1) as u32;
    }
    (edges, corner_edge)
}

#[cfg(test)]
mod tests {
    use super::triangle_edges;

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
