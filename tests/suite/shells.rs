//! The shells (`src/core/src/shells/`) lie where `MODEL.md`'s formulas put them, build the same
//! on any thread count, and follow the seed.

#![allow(clippy::field_reassign_with_default)]

use crate::common;

use common::{base_for, build, length, small_params};
use little_planet::Shell;
use little_planet::shells::{GroundField, PLANET_RADIUS, WaterField};
use little_planet::{Params, Planet, SphereKind};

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

/// The elevation of the original program at `p`, written out from `MODEL.md` with the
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
            for (shell, mesh) in animator.update(&p) {
                assert_eq!(mesh, &planet[shell], "{method:?} {shell} at t={t}");
            }
        }
        // A new base sphere starts over.
        p.segments = 20;
        let planet = common::build(&p);
        for (shell, mesh) in animator.update(&p) {
            assert_eq!(mesh, &planet[shell], "{shell} on the new base sphere");
        }
    }
}

#[test]
fn buffers_whose_mesh_was_taken_build_the_same_shells_again() {
    use little_planet::shells::{ShellBuffers, build as build_shell, build_into};
    // The Python module's path: each build's mesh is taken out, the cut's scratch kept.
    let mut p = small_params();
    let base = base_for(&p);
    let mut kept: Vec<ShellBuffers> = (0..2).map(|_| ShellBuffers::default()).collect();
    let mut cloud_vertices = 0;
    for t in [0.0f32, 3.7, 0.4, 11.0] {
        p.time = t;
        for (shell, buffers) in [Shell::Water, Shell::Clouds].into_iter().zip(&mut kept) {
            build_into(shell, &p, &base, buffers);
            let mesh = buffers.take_mesh();
            assert_eq!(mesh, build_shell(shell, &p, &base), "{shell} at t={t}");
            if shell == Shell::Clouds {
                cloud_vertices += mesh.positions.len();
            }
        }
    }
    assert!(cloud_vertices > 0, "some frame has clouds to cut");
}
