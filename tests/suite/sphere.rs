//! The base spheres (`src/core/src/sphere.rs`): the UV sphere is three.js's `SphereGeometry`, the
//! ico sphere is closed, and every triangle faces outwards.

#![allow(clippy::field_reassign_with_default)]

use crate::common;

use common::length;
use glam::Vec3;
use little_planet::sphere::{ico_frequency, ico_sphere, uv_sphere};

fn assert_outward(mesh_dirs: &[[f32; 3]], indices: &[u32]) {
    for t in indices.chunks_exact(3) {
        let p = [0, 1, 2].map(|k| Vec3::from(mesh_dirs[t[k] as usize]));
        let n = (p[1] - p[0]).cross(p[2] - p[0]);
        assert!(
            n.dot(p[0] + p[1] + p[2]) > 0.0,
            "triangle {t:?} faces inwards or is degenerate"
        );
    }
}

#[test]
fn uv_sphere_is_three_js_sphere_geometry() {
    let s = uv_sphere(16, 12);
    assert_eq!(s.vertex_count(), 17 * 13 - 2);
    // No triangles between coincident pole vertices: 2 w (h - 1).
    assert_eq!(s.indices.len() / 3, 2 * 16 * 11);
    assert_outward(&s.dirs, &s.indices);
    let uv = s.uv.as_ref().unwrap();
    for (i, d) in s.dirs.iter().enumerate() {
        assert!((length(*d) - 1.0).abs() < 1e-6);
        // t runs from 1 at the north pole (+Y) to 0 at the south pole.
        assert!((uv[i][1] - s.pole_t[i]).abs() < 1e-7);
        assert!(
            ((2.0 * s.pole_t[i] - 1.0) - (d[1].asin() / std::f32::consts::FRAC_PI_2)).abs() < 1e-5
        );
        // Welded vertices are bit-identical to their representative.
        let w = s.weld[i] as usize;
        assert_eq!(s.dirs[w], *d, "vertex {i} and its weld target {w} differ");
        assert_eq!(s.weld[w] as usize, w);
    }
    // The seam column and both pole rows weld; nothing else does.
    let welded = s
        .weld
        .iter()
        .enumerate()
        .filter(|(i, w)| **w as usize != *i)
        .count();
    assert_eq!(welded, 2 * (16 - 1) + (13 - 2));
    // Every vertex is used.
    let mut used = vec![false; s.vertex_count()];
    s.indices.iter().for_each(|&i| used[i as usize] = true);
    assert!(used.iter().all(|&u| u));
}

#[test]
fn ico_sphere_is_closed_and_matches_the_uv_vertex_count() {
    let f = ico_frequency(256);
    let s = ico_sphere(f);
    assert_eq!(s.vertex_count(), 10 * (f * f) as usize + 2);
    let uv_count = uv_sphere(256, 256).vertex_count();
    assert!((s.vertex_count() as f64 / uv_count as f64 - 1.0).abs() < 0.02);
    let small = ico_sphere(5);
    assert_outward(&small.dirs, &small.indices);
    // Closed: V - E + F = 2 and every edge shared by exactly two triangles.
    let mut edges = std::collections::HashMap::new();
    for t in small.indices.chunks_exact(3) {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            *edges.entry((a.min(b), a.max(b))).or_insert(0) += 1;
        }
    }
    assert!(edges.values().all(|&c| c == 2));
    let (v, e, f) = (
        small.vertex_count() as i64,
        edges.len() as i64,
        (small.indices.len() / 3) as i64,
    );
    assert_eq!(v - e + f, 2);
    assert!(
        s.weld.iter().enumerate().all(|(i, &w)| w as usize == i),
        "ico vertices are all distinct"
    );
    assert!(s.uv.is_none());
}
