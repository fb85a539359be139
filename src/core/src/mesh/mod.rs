//! The mesh every shell is built into and every exporter writes.

mod edges;

pub use edges::{EdgeScratch, triangle_edges};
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
