//! The shells lie where ORIGINAL.md's formulas put them, with the normals each method
//! promises.

#![allow(clippy::field_reassign_with_default)]

use crate::common;

use common::{angle_deg, build, length, small_params};
use glam::Vec3;
use little_planet::Shell;
use little_planet::shells::{
    CLOUD_RADIUS, CloudField, GroundField, PLANET_RADIUS, WaterField, exact_normal,
};
use little_planet::sphere::{BaseSphere, ico_frequency, ico_sphere, uv_sphere};
use little_planet::{Mesh, NormalMethod, Params, Planet, SphereKind};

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

fn base_for(p: &Params) -> BaseSphere {
    BaseSphere::new(p.sphere, p.segments)
}

#[test]
fn ground_vertices_lie_at_p_plus_n_times_elevation() {
    for sphere in [SphereKind::Uv, SphereKind::Ico] {
        let mut params = small_params();
        params.sphere = sphere;
        let base = base_for(&params);
        let planet = build(&params);
        let field = GroundField::new(&params);
        for (i, q) in planet[Shell::Ground].positions.iter().enumerate() {
            let n = base.dirs[i];
            let p = n.map(|c| c * PLANET_RADIUS);
            let e = field.elevation(p);
            let want = [0, 1, 2].map(|k| p[k] + n[k] * e);
            assert_eq!(*q, want, "ground vertex {i}");
        }
    }
}

/// The elevation of the original program at `p`, written out from `ORIGINAL.md` with the
/// unmodified original noise (`snoise3_webgl`): `A sum_k (1/k) S3(f_k p + o)`, `f_k` the
/// float32 `s / k` (figures) or `s k` (listing).
fn original_elevation(params: &Params, p: [f32; 3]) -> f32 {
    let mut sum = 0.0f32;
    for k in 1..=9 {
        let (s, kf) = (params.surface_intensity, k as f32);
        let f = match params.octaves {
            little_planet::Octaves::Figures => s / kf,
            little_planet::Octaves::Listing => s * kf,
        };
        let o = params.noise_offset;
        let x = p.map(|c| f * c + o);
        sum += (1.0 / kf) * little_planet::noise::snoise3_webgl(x);
    }
    params.altitude * sum
}

/// A UV sphere puts two whole meridians on simplex faces (every vertex with x = z has
/// x0.x = x0.z at every octave, with no noise offset): there the exported ground is the
/// original's, bit for bit, for both octave loops (only the triple tie, the poles, may
/// differ).
#[test]
fn the_x_equals_z_meridians_get_the_originals_elevation() {
    for octaves in [
        little_planet::Octaves::Figures,
        little_planet::Octaves::Listing,
    ] {
        let mut params = Params::default();
        params.octaves = octaves;
        let base = base_for(&params);
        let planet = build(&params);
        let mut on_meridians = 0;
        for (i, q) in planet[Shell::Ground].positions.iter().enumerate() {
            let n = base.dirs[i];
            if n[0] != n[2] || n[0] == 0.0 {
                continue;
            }
            on_meridians += 1;
            let p = n.map(|c| c * PLANET_RADIUS);
            let e = original_elevation(&params, p);
            let want = [0, 1, 2].map(|k| p[k] + n[k] * e);
            assert_eq!(*q, want, "{octaves:?}: ground vertex {i} at {n:?}");
        }
        assert!(on_meridians > 400, "{on_meridians} vertices with x = z");
    }
}

#[test]
fn the_poles_have_no_spike() {
    // The original's snoise3 tie defect put -22 (north) and +21 (south) at the poles.
    let params = Params::default();
    let field = GroundField::new(&params);
    for y in [PLANET_RADIUS, -PLANET_RADIUS] {
        let pole = field.elevation([0.0, y, 0.0]);
        let near = field.elevation([1e-3, y, 1e-3]);
        assert!(
            (pole - near).abs() < 0.05,
            "pole {y}: {pole} vs {near} next to it"
        );
    }
}

#[test]
fn water_and_atmosphere_lie_at_their_radii() {
    let mut params = small_params();
    params.time = 3.7;
    params.temperature = 21.0; // sea level + 3
    let base = base_for(&params);
    let planet = build(&params);
    let field = WaterField::new(&params);
    use little_planet::shells::RadialField;
    for (i, q) in planet[Shell::Water].positions.iter().enumerate() {
        let p = base.dirs[i].map(|c| c * PLANET_RADIUS);
        let s = field.sample(p);
        let r = PLANET_RADIUS + s.d;
        assert!((length(*q) - r).abs() < 1e-3, "water vertex {i}");
        assert!((s.d - (1.5 * s.value + 3.0)).abs() < 1e-5, "d = rho S4 + O");
    }
    for q in &planet[Shell::Atmosphere].positions {
        assert!((length(*q) - 400.0).abs() < 1e-3);
    }
}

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

#[test]
fn ground_colours_follow_the_biome_rules() {
    let params = Params::default();
    let field = GroundField::new(&params);
    let q = [123.0, 45.0, 67.0];
    // Deep below the sand band: rock. On a pole with P = 0: not snow (see color_srgb).
    let low = field.color_srgb(q, -60.0, 0.5);
    assert!(low.iter().all(|&c| (0.2..0.4).contains(&c)), "{low:?}");
    let mid = field.color_srgb(q, 10.0, 0.5);
    assert!(
        mid[1] > 0.15 && mid[0] < 0.05 && mid[2] < 0.05,
        "forest is green: {mid:?}"
    );
    let high = field.color_srgb(q, 100.0, 0.5);
    assert!(high.iter().all(|&c| c > 0.8), "snow: {high:?}");
    assert_eq!(
        field.color_srgb(q, 10.0, 1.0),
        mid,
        "P = 0: the pole is not white"
    );
    let mut poles = params.clone();
    poles.pole_size = 0.3;
    let polar = GroundField::new(&poles).color_srgb(q, 10.0, 0.98);
    assert!(polar.iter().all(|&c| c > 0.8), "polar cap: {polar:?}");
    // Exported colours are linear: sRGB 0.5 is linear 0.214.
    assert!((little_planet::color::srgb_to_linear(0.5) - 0.2140).abs() < 1e-3);
}

#[test]
fn the_build_is_the_same_for_any_thread_count() {
    let params = small_params();
    let with = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| {
                little_planet::export::gltf::encode_glb_vec(&build(&params), &params).unwrap()
            })
    };
    let one = with(1);
    assert_eq!(one, with(2));
    assert_eq!(one, with(3));
}

#[test]
fn seeds_make_other_planets_and_seed_0_is_the_original() {
    let params = small_params();
    let original = build(&params);
    let mut p1 = params.clone();
    p1.seed = 1;
    let other = build(&p1);
    assert_ne!(
        original[Shell::Ground].positions,
        other[Shell::Ground].positions
    );
    assert_ne!(
        original[Shell::Water].positions,
        other[Shell::Water].positions
    );
    assert_ne!(
        original[Shell::Clouds].positions,
        other[Shell::Clouds].positions
    );
    let again: Planet = build(&params);
    assert_eq!(original[Shell::Ground], again[Shell::Ground]);
}

#[test]
fn the_srgb_table_is_the_srgb_curve() {
    use little_planet::color::{srgb_to_linear, srgb_to_linear_exact};
    for i in 0..=100_000 {
        let c = i as f32 / 100_000.0;
        let err = (srgb_to_linear(c) as f64 - srgb_to_linear_exact(c as f64)).abs();
        assert!(err < 1e-7, "sRGB {c}: error {err}");
    }
    assert_eq!(srgb_to_linear(0.0), 0.0);
    assert_eq!(srgb_to_linear(1.0), 1.0);
}

#[test]
fn averaged_cloud_normals_are_taken_over_the_whole_shell() {
    let mut params = Params::default();
    params.segments = 64;
    params.normals = NormalMethod::Average;
    let planet = build(&params);
    let base = base_for(&params);
    let field = little_planet::shells::CloudField::new(&params);
    let mut shell = little_planet::shells::displace(Shell::Clouds, &base, &field);
    shell.normals = little_planet::normals::angle_weighted(&shell);
    let by_position: std::collections::HashMap<[u32; 3], [f32; 3]> = shell
        .positions
        .iter()
        .zip(&shell.normals)
        .map(|(p, n)| (p.map(f32::to_bits), *n))
        .collect();
    let mut kept = 0;
    for (p, n) in planet[Shell::Clouds]
        .positions
        .iter()
        .zip(&planet[Shell::Clouds].normals)
    {
        if let Some(want) = by_position.get(&p.map(f32::to_bits)) {
            kept += 1;
            assert_eq!(
                n, want,
                "a kept cloud vertex keeps the whole shell's averaged normal"
            );
        }
    }
    assert!(kept > 100, "{kept} kept vertices");
}

#[test]
fn the_animator_gives_the_same_water_and_clouds_as_a_fresh_build() {
    use little_planet::NormalMethod;
    for method in [
        NormalMethod::Analytic,
        NormalMethod::Average,
        NormalMethod::Flat,
    ] {
        let mut p = common::small_params();
        p.normals = method;
        let mut animator = little_planet::shells::Animator::new(&p);
        // Several frames, so that the reused buffers (grown and shrunk cuts) are checked.
        for t in [0.0f32, 3.7, 0.4, 11.0] {
            p.time = t;
            let planet = common::build(&p);
            let (water, clouds) = animator.update(&p);
            assert_eq!(water, &planet[Shell::Water], "{method:?} water at t={t}");
            assert_eq!(clouds, &planet[Shell::Clouds], "{method:?} clouds at t={t}");
        }
        // A new base sphere starts over.
        p.segments = 20;
        let planet = common::build(&p);
        let (water, clouds) = animator.update(&p);
        assert_eq!(
            (water, clouds),
            (&planet[Shell::Water], &planet[Shell::Clouds])
        );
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
