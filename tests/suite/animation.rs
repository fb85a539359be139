//! The animation export (`planet export --animate`): frame k is the still export at its
//! time, the loop closes, the glTF is one valid animation that Blender plays, and the OBJ
//! set is a sequence.

use crate::common;

use gltf::animation::util::ReadOutputs;
use little_planet::animation::{Animation, Frames};
use little_planet::scene::TAU_PER_SECOND;
use little_planet::shells::build;
use little_planet::sphere::BaseSphere;
use little_planet::{Params, Shell};

fn params(segments: u32) -> Params {
    Params {
        segments,
        time: 1.5,
        ..Params::default()
    }
}

fn export(name: &str, args: &[&str]) -> std::path::PathBuf {
    common::export_into(name, args)
}

use common::blender;

fn max_diff(a: &[[f32; 3]], b: &[[f32; 3]]) -> f32 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .flat_map(|(x, y)| (0..3).map(move |i| (x[i] - y[i]).abs()))
        .fold(0.0, f32::max)
}

/// Frame k of the `.glb` is `planet export --set time=tau_k`'s water and clouds:
/// positions and normals within 1e-4 (they are the same function: bit for bit here).
#[test]
fn frame_k_of_the_glb_is_the_still_export_at_its_time() {
    let dir = export(
        "anim-frames",
        &[
            "--animate",
            "0.5",
            "--fps",
            "8",
            "--segments",
            "24",
            "--set",
            "time=1.5",
        ],
    );
    let (doc, buffers, _) = gltf::import(dir.join("planet.glb")).unwrap();
    assert_eq!(
        doc.animations().count(),
        1,
        "one animation holds both shells"
    );
    let anim = doc.animations().next().unwrap();
    assert_eq!(anim.channels().count(), 2 * 5);
    let base = BaseSphere::new(params(24).sphere, 24);
    for k in 0..5 {
        let mut p = params(24);
        p.time = 1.5 + k as f32 / 8.0 * TAU_PER_SECOND;
        for shell in [Shell::Water, Shell::Clouds] {
            let want = build(shell, &p, &base);
            let name = format!("{shell}_{:04}", k + 1);
            let node = doc.nodes().find(|n| n.name() == Some(&name)).unwrap();
            let prim = node.mesh().unwrap().primitives().next().unwrap();
            let r = prim.reader(|b| Some(&buffers[b.index()]));
            let pos: Vec<[f32; 3]> = r.read_positions().unwrap().collect();
            let nor: Vec<[f32; 3]> = r.read_normals().unwrap().collect();
            assert!(max_diff(&pos, &want.positions) <= 1e-4, "{name} positions");
            assert!(max_diff(&nor, &want.normals) <= 1e-4, "{name} normals");
            // Shown on its own frame only: scale 1 at k / fps, 0 at the next key.
            let ch = anim
                .channels()
                .find(|c| c.target().node().index() == node.index())
                .unwrap();
            let r = ch.reader(|b| Some(&buffers[b.index()]));
            let times: Vec<f32> = r.read_inputs().unwrap().collect();
            let Some(ReadOutputs::Scales(scales)) = r.read_outputs() else {
                panic!("{name}: a scale channel")
            };
            let shown: Vec<f32> = times
                .iter()
                .zip(scales)
                .filter(|(_, s)| s[0] == 1.0)
                .map(|(t, _)| *t)
                .collect();
            assert_eq!(shown, vec![k as f32 / 8.0], "{name} is shown at its frame");
        }
    }
    // The water frames share one index and one texture-coordinate accessor.
    let water: Vec<_> = doc
        .nodes()
        .filter(|n| n.name().is_some_and(|s| s.starts_with("water_")))
        .map(|n| {
            n.mesh()
                .unwrap()
                .primitives()
                .next()
                .unwrap()
                .indices()
                .unwrap()
                .index()
        })
        .collect();
    assert!(water.windows(2).all(|w| w[0] == w[1]));
}

/// With `--loop` the last frame is the first, and the looped field has no jump where the
/// period closes: the frame before the end is as near the first as the second is.
#[test]
fn a_loop_closes_without_a_jump() {
    let p = params(32);
    let a = Animation::new(2.0, 12, true).unwrap();
    let frames = Frames::new(&p, a, |_| {});
    let n = a.steps();
    assert_eq!(frames.info.len(), n + 1);
    let water: Vec<_> = (0..=n).map(|k| frames.mesh(Shell::Water, k)).collect();
    assert_eq!(water[n], water[0]);
    assert_eq!(frames.mesh(Shell::Clouds, n), frames.mesh(Shell::Clouds, 0));
    // The frame just before the end against frame 0, as frame 1 against frame 0.
    let before = max_diff(&water[n - 1].positions, &water[0].positions);
    let after = max_diff(&water[1].positions, &water[0].positions);
    assert!(before < 2.0 * after + 1e-3, "{before} against {after}");
    // And the looped field at the period equals it at 0 (the fade's own closure).
    let base = BaseSphere::new(p.sphere, 32);
    let lp = a.params(&p);
    let mut at_end = lp.clone();
    at_end.time = p.time + lp.loop_period;
    let d = max_diff(
        &build(Shell::Water, &at_end, &base).positions,
        &build(Shell::Water, &a.frame_params(&p, 0), &base).positions,
    );
    assert!(d < 1e-3, "{d}");
    // Without a loop, frames are plain time steps of the original.
    let plain = Animation::new(2.0, 12, false).unwrap();
    let frames = Frames::new(&p, plain, |_| {});
    let mut q = p.clone();
    q.time = p.time + 2.0 * TAU_PER_SECOND;
    assert_eq!(frames.mesh(Shell::Water, n), build(Shell::Water, &q, &base));
}

/// The looped fields keep the original's variance: the water's wave noise over the
/// sphere, at the middle of the loop against its start.
#[test]
fn the_loop_keeps_the_fields_variance() {
    let p = params(64);
    let a = Animation::new(4.0, 4, true).unwrap();
    let base = BaseSphere::new(p.sphere, 64);
    let var = |k: usize| {
        let m = build(Shell::Water, &a.frame_params(&p, k), &base);
        let r: Vec<f64> = m
            .positions
            .iter()
            .map(|q| (q[0] as f64).hypot(q[1] as f64).hypot(q[2] as f64))
            .collect();
        let mean = r.iter().sum::<f64>() / r.len() as f64;
        r.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / r.len() as f64
    };
    let (start, middle) = (var(0), var(a.steps() / 2));
    eprintln!("water radius variance: start {start:.4}, middle of the loop {middle:.4}");
    assert!(
        middle > 0.6 * start && middle < 1.6 * start,
        "{middle} against {start}"
    );
}

/// The animated `.glb` and `.gltf` pass the Khronos validator; the OBJ set is a sequence.
#[test]
fn the_animation_validates_and_obj_is_a_sequence() {
    let dir = export(
        "anim-all",
        &[
            "--animate",
            "0.25",
            "--fps",
            "8",
            "--segments",
            "16",
            "--format",
            "all",
            "--loop",
        ],
    );
    for k in 1..=3 {
        for shell in ["water", "clouds"] {
            assert!(
                dir.join(format!("{shell}_{k:04}.obj")).is_file(),
                "{shell} {k}"
            );
        }
    }
    assert!(!dir.join("water_0004.obj").exists() && !dir.join("water.obj").exists());
    assert!(dir.join("ground.obj").is_file() && dir.join("atmosphere.obj").is_file());
    common::validate(&[dir.join("planet.glb"), dir.join("planet.gltf")]);
}

/// Blender 3.4 imports the animation and, stepping through the frames, shows frame k's
/// water and clouds on frame k, the water moving; the `.blend` plays frames 1 to N at the
/// animation's rate.
#[test]
fn blender_plays_the_animation() {
    let Some(blender) = blender() else { return };
    let dir = export("anim-blender", &common::SHORT_LOOP);
    let text = common::run_blender_script(
        &blender,
        None,
        "gltf_frames.py",
        &[dir.join("planet.glb").as_os_str()],
    );
    let lines: Vec<Vec<&str>> = text
        .lines()
        .filter_map(|l| l.strip_prefix("LP_FRAME "))
        .map(|l| l.split(' ').collect())
        .collect();
    assert_eq!(lines.len(), 5, "{text}");
    let base = BaseSphere::new(params(24).sphere, 24);
    let a = Animation::new(0.5, 8, true).unwrap();
    let p = Params {
        segments: 24,
        ..Params::default()
    };
    for (f, l) in lines.iter().enumerate() {
        assert_eq!(l[1], format!("clouds_{:04}", f + 1), "frame {f}: {l:?}");
        assert_eq!(l[2], format!("water_{:04}", f + 1), "frame {f}: {l:?}");
        // Frame f's water vertex 100 where the library puts it (Blender: Z up, so glTF's
        // (x, y, z) is Blender's (x, -z, y)).
        let want = build(Shell::Water, &a.frame_params(&p, f), &base).positions[100];
        let got: Vec<f32> = l[3..6].iter().map(|v| v.parse().unwrap()).collect();
        let want = [want[0], -want[2], want[1]];
        for i in 0..3 {
            assert!(
                (got[i] - want[i]).abs() < 1e-3,
                "frame {f}: {got:?} against {want:?}"
            );
        }
    }
    assert_ne!(lines[0][3..], lines[1][3..], "the water moves");
    assert_eq!(
        lines[0][3..],
        lines[4][3..],
        "the loop's last frame is its first"
    );
}

/// `--format blend` with `--animate --loop`: the scene runs at the animation's rate and
/// plays frames 1 to N, frame k showing `water_000k` and `clouds_000k`.
#[test]
fn the_blend_plays_frames_one_to_n() {
    let Some(blender) = blender() else { return };
    let dir = export(
        "anim-blend",
        &[
            &common::SHORT_LOOP[..],
            &["--format", "blend", "--size", "32x32"],
        ]
        .concat(),
    );
    let text = common::run_blender_script(
        &blender,
        Some(&dir.join("planet.blend")),
        "blend_frames.py",
        &[],
    );
    assert!(text.contains("LP_RANGE 1 4 8"), "{text}");
    for f in 1..=4 {
        let want = format!("LP_FRAME {f} clouds_{f:04} water_{f:04}");
        assert!(text.contains(&want), "{want}: {text}");
    }
}

/// Flat normals unweld the water, so its frames are not on the base sphere's topology:
/// each frame's texture coordinates and triangles are its own (they were the base
/// sphere's, whose counts differ: 25 validator errors, and triangles over the wrong
/// vertices).
#[test]
fn flat_water_frames_carry_their_own_topology() {
    let dir = export(
        "anim-flat",
        &[
            "--normals",
            "flat",
            "--animate",
            "0.25",
            "--fps",
            "8",
            "--segments",
            "12",
        ],
    );
    let mut p = params(12);
    p.time = 0.0;
    p.normals = little_planet::NormalMethod::Flat;
    let frames = Frames::new(&p, Animation::new(0.25, 8, false).unwrap(), |_| {});
    let (doc, buffers, _) = gltf::import(dir.join("planet.glb")).unwrap();
    for k in 0..frames.animation.frame_count() {
        let want = frames.mesh(Shell::Water, k);
        let name = format!("water_{:04}", k + 1);
        let node = doc.nodes().find(|n| n.name() == Some(&name)).unwrap();
        let prim = node.mesh().unwrap().primitives().next().unwrap();
        let r = prim.reader(|b| Some(&buffers[b.index()]));
        let pos: Vec<[f32; 3]> = r.read_positions().unwrap().collect();
        let uv: Vec<[f32; 2]> = r.read_tex_coords(0).unwrap().into_f32().collect();
        let indices: Vec<u32> = r.read_indices().unwrap().into_u32().collect();
        assert!(pos == want.positions, "{name} positions");
        assert_eq!(
            uv.len(),
            pos.len(),
            "{name}: a texture coordinate per vertex"
        );
        assert_eq!(
            Some(uv.len()),
            want.texcoords.as_ref().map(|t| t.len()),
            "{name} uv"
        );
        assert!(indices == *want.indices, "{name} triangles");
    }
}
