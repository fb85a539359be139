//! The cloud cut (`src/core/src/clip/`, whose walk of the UV grid its unit tests check): the clouds
//! are cut along the iso-line of the cloud limit.

#![allow(clippy::field_reassign_with_default)]

use crate::common;

use common::{build, length};
use little_planet::Params;
use little_planet::Shell;
use little_planet::shells::{CLOUD_RADIUS, CloudField};

#[test]
fn clouds_are_cut_along_the_cloud_limit() {
    let mut params = Params::default();
    params.segments = 96;
    let planet = build(&params);
    let field = CloudField::new(&params);
    let clouds = &planet[Shell::Clouds];
    assert!(clouds.triangle_count() > 100);
    let (mut on_cut, mut inside) = (0, 0);
    for (i, q) in clouds.positions.iter().enumerate() {
        let dir = q.map(|c| c / length(*q));
        let (f, _) = field.cover_grad(dir.map(|c| c * CLOUD_RADIUS));
        assert!(
            f >= params.cloud_limit - 1e-3,
            "cloud vertex {i} has f = {f}"
        );
        // Every vertex lies at its radius: R + 50 + f * cloud height.
        assert!((length(*q) - (CLOUD_RADIUS + f * params.cloud_height)).abs() < 2e-3);
        if (f - params.cloud_limit).abs() < 1e-3 {
            on_cut += 1;
        } else {
            inside += 1;
        }
    }
    assert!(
        on_cut > 50 && inside > 50,
        "{on_cut} cut vertices, {inside} inside"
    );
    // The cut shell is welded: every edge (through the weld map, which joins the UV seam)
    // is shared by two triangles or lies on the cut.
    let weld = clouds.weld.as_ref().unwrap();
    let mut edges = std::collections::HashMap::new();
    for t in clouds.indices.chunks_exact(3) {
        for k in 0..3 {
            let (a, b) = (weld[t[k] as usize], weld[t[(k + 1) % 3] as usize]);
            *edges.entry((a.min(b), a.max(b))).or_insert(0) += 1;
        }
    }
    for (&(a, b), &c) in &edges {
        if c == 1 {
            for v in [a, b] {
                let q = clouds.positions[v as usize];
                let dir = q.map(|c| c / length(q));
                let f = field.cover_grad(dir.map(|c| c * CLOUD_RADIUS)).0;
                assert!(
                    (f - params.cloud_limit).abs() < 1e-3,
                    "open edge off the cut: f = {f}"
                );
            }
        }
    }
}
