//! The normal methods (`src/core/src/normals.rs` and the fields' exact normals): each gives what it
//! promises, and welded vertices share one normal.

#![allow(clippy::field_reassign_with_default)]

use crate::common;

use common::{angle_deg, base_for, build, length, small_params};
use glam::Vec3;
use little_planet::Shell;
use little_planet::shells::{GroundField, PLANET_RADIUS, exact_normal};
use little_planet::{Mesh, NormalMethod};

fn check_welded_normals_agree(mesh: &Mesh) {
    let weld = mesh.weld.as_ref().unwrap();
    for (i, &w) in weld.iter().enumerate() {
        assert_eq!(mesh.positions[i], mesh.positions[w as usize]);
        assert_eq!(
            mesh.normals[i], mesh.normals[w as usize],
            "{} vertex {i} (seam or pole)",
            mesh.name
        );
    }
}

#[test]
fn coincident_vertices_share_one_normal() {
    for method in [NormalMethod::Analytic, NormalMethod::Average] {
        let mut params = small_params();
        params.normals = method;
        let planet = build(&params);
        for mesh in [
            &planet[Shell::Ground],
            &planet[Shell::Water],
            &planet[Shell::Atmosphere],
        ] {
            check_welded_normals_agree(mesh);
            for n in &mesh.normals {
                assert!((length(*n) - 1.0).abs() < 1e-6, "normals are unit length");
            }
        }
    }
}

#[test]
fn analytic_normals_are_the_surface_normals() {
    // Against the normal of the finely triangulated surface: the average normals of a
    // 1024-segment ground converge to the true normal, analytic ones are it at any size.
    let params = small_params();
    let planet = build(&params);
    let acc = little_planet::accuracy::measure(&params, 48, NormalMethod::Analytic);
    assert!(
        acc.max_deg < 0.2,
        "analytic normals off by up to {} deg",
        acc.max_deg
    );
    let avg = little_planet::accuracy::measure(&params, 48, NormalMethod::Average);
    assert!(
        avg.mean_deg > 10.0 * acc.mean_deg,
        "average {} vs analytic {}",
        avg.mean_deg,
        acc.mean_deg
    );
    // And the ground's exported normals are exactly the field's exact normals.
    let base = base_for(&params);
    let field = GroundField::new(&params);
    for (i, n) in planet[Shell::Ground].normals.iter().enumerate() {
        let dir = base.dirs[i];
        let (e, g) = field.elevation_grad(dir.map(|c| c * PLANET_RADIUS));
        assert_eq!(*n, exact_normal(dir, PLANET_RADIUS, e, g));
    }
}

#[test]
fn flat_normals_are_one_per_triangle() {
    let mut params = small_params();
    params.normals = NormalMethod::Flat;
    let planet = build(&params);
    let g = &planet[Shell::Ground];
    assert_eq!(g.vertex_count(), g.indices.len());
    for t in g.indices.chunks_exact(3) {
        let n = [0, 1, 2].map(|k| g.normals[t[k] as usize]);
        assert!(n[0] == n[1] && n[1] == n[2]);
        let p = [0, 1, 2].map(|k| Vec3::from(g.positions[t[k] as usize]));
        let face = (p[1] - p[0]).cross(p[2] - p[0]).to_array();
        assert!(angle_deg(face, n[0]) < 0.1);
    }
}
