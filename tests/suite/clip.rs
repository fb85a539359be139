//! The cloud cut (`src/clip/`): the clouds are cut along the iso-line of the cloud limit,
//! and the UV grid's walk gives the triangles the index buffer holds.

#![allow(clippy::field_reassign_with_default)]

use crate::common;

use common::{build, length};
use little_planet::Shell;
use little_planet::shells::{CLOUD_RADIUS, CloudField};
use little_planet::sphere::BaseSphere;
use little_planet::{Mesh, Params, SphereKind};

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

#[test]
fn the_cut_walks_the_uv_grid_as_it_reads_the_index_buffer() {
    use little_planet::clip::{ClipScratch, Cut, CutVertices};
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
        let shell = little_planet::shells::displace(Shell::Clouds, &base, &field);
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
