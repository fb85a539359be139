//! Vertex normals from the mesh alone: angle-weighted averages over welded positions, and
//! flat (faceted) normals. The exact normals come from the shells' fields
//! (`shells::exact_normal`); which shell gets which is `shells::build`'s rule.
//!
//! Averaging: G. Thürmer and C. A. Wüthrich, "Computing vertex normals from polygonal
//! facets" (Journal of Graphics Tools 3(1), 1998): each face contributes its unit normal
//! weighted by its angle at the vertex, which makes the result independent of how the
//! surface is triangulated. Weld first, then smooth: coincident vertices (the UV seam, the
//! pole rows) accumulate into one vertex and share its normal, so no seam shows.

use crate::mesh::{Mesh, normalize};
use glam::Vec3;
use std::sync::Arc;

/// Angle-weighted vertex normals over welded positions.
pub fn angle_weighted(mesh: &Mesh) -> Vec<[f32; 3]> {
    let n = mesh.vertex_count();
    let weld = |i: u32| mesh.weld.as_ref().map_or(i, |w| w[i as usize]) as usize;
    let mut acc = vec![[0.0f64; 3]; n];
    for tri in mesh.indices.chunks_exact(3) {
        let p = [0, 1, 2].map(|k| Vec3::from(mesh.positions[tri[k] as usize]));
        let face = normalize((p[1] - p[0]).cross(p[2] - p[0]).to_array());
        for k in 0..3 {
            let e1 = Vec3::from(normalize((p[(k + 1) % 3] - p[k]).to_array()));
            let e2 = Vec3::from(normalize((p[(k + 2) % 3] - p[k]).to_array()));
            let angle = (e1.dot(e2) as f64).clamp(-1.0, 1.0).acos();
            let a = &mut acc[weld(tri[k])];
            for c in 0..3 {
                a[c] += face[c] as f64 * angle;
            }
        }
    }
    (0..n)
        .map(|i| {
            let a = acc[weld(i as u32)];
            normalize([a[0] as f32, a[1] as f32, a[2] as f32])
        })
        .collect()
}

/// The unit normal of each triangle.
pub fn face_normals(mesh: &Mesh) -> Vec<[f32; 3]> {
    mesh.indices
        .chunks_exact(3)
        .map(|t| {
            let p = [0, 1, 2].map(|k| Vec3::from(mesh.positions[t[k] as usize]));
            normalize((p[1] - p[0]).cross(p[2] - p[0]).to_array())
        })
        .collect()
}

/// The mesh unwelded into three vertices per triangle, each with its face's normal.
pub fn flat(mesh: &Mesh) -> Mesh {
    let faces = face_normals(mesh);
    let idx = &mesh.indices;
    let pick = |v: &Vec<[f32; 3]>| idx.iter().map(|&i| v[i as usize]).collect::<Vec<_>>();
    Mesh {
        name: mesh.name.clone(),
        positions: pick(&mesh.positions),
        normals: faces.iter().flat_map(|&f| [f, f, f]).collect(),
        colors: mesh.colors.as_ref().map(pick),
        texcoords: mesh
            .texcoords
            .as_ref()
            .map(|uv| Arc::new(idx.iter().map(|&i| uv[i as usize]).collect())),
        indices: Arc::new((0..idx.len() as u32).collect()),
        weld: None,
    }
}
