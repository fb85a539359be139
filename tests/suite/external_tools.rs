//! The exports against the tools users load them with: the Khronos glTF-Validator (npm
//! `gltf-validator`, installed by tests/run.sh into tests/tools) and Blender's glTF
//! importer (Debian `blender`, run in background mode).

#![allow(clippy::field_reassign_with_default)]

use crate::common;

use little_planet::Shell;
use std::path::{Path, PathBuf};
use std::process::Command;

fn tools_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/tools")
}

/// Runs `planet export --format all` with `args` into a fresh folder.
fn export_all(name: &str, args: &[&str]) -> PathBuf {
    let mut all = vec!["--format", "all"];
    all.extend_from_slice(args);
    common::export_into(name, &all)
}

fn gltf_files(dir: &Path) -> Vec<PathBuf> {
    vec![dir.join("planet.glb"), dir.join("planet.gltf")]
}

#[test]
fn validator_reports_no_errors_and_no_warnings() {
    let default = export_all("validator-default", &[]);
    let ico_flat = export_all(
        "validator-ico-flat",
        &["--sphere", "ico", "--normals", "flat", "--segments", "40"],
    );
    let average = export_all(
        "validator-average",
        &[
            "--normals",
            "average",
            "--segments",
            "64",
            "--preset",
            "poles",
            "--seed",
            "7",
            "--set",
            "time=12.5",
        ],
    );
    let no_clouds = export_all(
        "validator-no-clouds",
        &[
            "--segments",
            "32",
            "--set",
            "cloud_variation=0",
            "--set",
            "cloud_limit=1",
        ],
    );
    // Flat normals unweld the water: its frames have their own texture coordinates and
    // triangles, not the base sphere's (their counts differed, 25 errors).
    let flat_animated = export_all(
        "validator-flat-animated",
        &[
            "--normals",
            "flat",
            "--animate",
            "0.5",
            "--fps",
            "4",
            "--segments",
            "16",
        ],
    );
    let mut files = gltf_files(&default);
    files.extend(gltf_files(&flat_animated));
    files.extend(gltf_files(&no_clouds));
    files.extend(gltf_files(&ico_flat));
    files.extend(gltf_files(&average));
    common::validate(&files);
}

#[test]
fn blender_imports_the_glb_with_names_colours_normals_and_transparency() {
    let Some(blender) = common::blender() else {
        return;
    };
    let dir = export_all("blender", &["--segments", "64"]);
    let r = blender_report(&blender, &dir.join("planet.glb"));

    let params = {
        let mut p = little_planet::Params::default();
        p.segments = 64;
        p
    };
    let planet = common::build(&params);
    for mesh in planet.iter().map(|(_, m)| m) {
        let o = &r[mesh.name.as_str()];
        assert_eq!(o["type"], "MESH", "{}: {o}", mesh.name);
        assert_eq!(o["polygons"], mesh.triangle_count(), "{}", mesh.name);
        assert_eq!(
            o["custom_normals"], true,
            "{} has custom (smooth) normals",
            mesh.name
        );
        assert_eq!(o["material"], mesh.name.as_str());
    }
    for name in ["ground", "water", "atmosphere"] {
        assert_eq!(r[name]["smooth"], true, "{name} is shaded smooth");
    }
    for name in ["water", "clouds", "atmosphere"] {
        assert_eq!(r[name]["blend_method"], "BLEND", "{name} is transparent");
    }
    assert_eq!(r["ground"]["blend_method"], "OPAQUE");
    let approx = |v: &serde_json::Value, want: [f32; 3], tol: f32| {
        (0..3).all(|k| (v[k].as_f64().unwrap() as f32 - want[k]).abs() < tol)
    };
    assert!(approx(&r["water"]["base_color"], [0.0, 0.0, 1.0], 1e-6));
    assert!((r["water"]["alpha"].as_f64().unwrap() - 0.6).abs() < 1e-6);
    // The atmosphere's diffuse colour was white (its colour was its ambient and specular).
    assert!(approx(
        &r["atmosphere"]["base_color"],
        [1.0, 1.0, 1.0],
        1e-6
    ));
    assert!((r["atmosphere"]["alpha"].as_f64().unwrap() - 0.2).abs() < 1e-6);
    // Blender's ground colours are our linear vertex colours (Blender keeps them per face
    // corner, so compare means over corners).
    let colors = planet[Shell::Ground].colors.as_ref().unwrap();
    let corners = &planet[Shell::Ground].indices;
    let mean = [0, 1, 2].map(|k| {
        corners.iter().map(|&i| colors[i as usize][k]).sum::<f32>() / corners.len() as f32
    });
    assert!(
        approx(&r["ground"]["color_mean"], mean, 2e-3),
        "{} vs {mean:?}",
        r["ground"]["color_mean"]
    );
    assert_eq!(r["light"]["light_type"], "SUN");
    assert!((r["camera"]["lens_unit_fov_deg"].as_f64().unwrap() - 75.0).abs() < 1e-3);
}

/// What Blender's glTF importer makes of `glb` (`tests/tools/blender_import.py`).
fn blender_report(blender: &Path, glb: &Path) -> serde_json::Value {
    let out = Command::new(blender)
        .args([
            "-b",
            "--factory-startup",
            "--python-exit-code",
            "1",
            "--python",
        ])
        .arg(tools_dir().join("blender_import.py"))
        .arg("--")
        .arg(glb)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "blender failed: {stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let line = stdout
        .lines()
        .find_map(|l| l.strip_prefix("LITTLE_PLANET_REPORT "))
        .unwrap_or_else(|| panic!("no report from Blender: {stdout}"));
    serde_json::from_str(line).unwrap()
}

/// `--texture`: the maps pass the validator, re-import in the gltf crate and in Blender
/// with their textures, land in the OBJ set's .mtl, and the export stays deterministic.
#[test]
fn textured_exports_validate_reimport_and_stay_deterministic() {
    let args = ["--segments", "48", "--texture", "256"];
    let dir = export_all("textured", &args);
    common::validate(&gltf_files(&dir));
    let again = export_all("textured-again", &args);
    for f in [
        "planet.glb",
        "planet.bin",
        "ground_color.png",
        "ground_normal.png",
    ] {
        assert!(
            std::fs::read(dir.join(f)).unwrap() == std::fs::read(again.join(f)).unwrap(),
            "{f} differs between two runs"
        );
    }
    // The gltf crate: two 256 x 128 images, the ground's material uses both, its
    // primitive has TANGENT and no COLOR_0 (glTF would multiply it into the texture).
    let (doc, _, images) = gltf::import(dir.join("planet.glb")).unwrap();
    assert_eq!(images.len(), 2);
    for im in &images {
        assert_eq!((im.width, im.height), (256, 128));
    }
    let ground = doc.meshes().find(|m| m.name() == Some("ground")).unwrap();
    let prim = ground.primitives().next().unwrap();
    let mat = prim.material();
    let pbr = mat.pbr_metallic_roughness();
    assert!(pbr.base_color_texture().is_some() && mat.normal_texture().is_some());
    assert!(prim.get(&gltf::Semantic::Tangents).is_some());
    assert!(prim.get(&gltf::Semantic::Colors(0)).is_none());
    // Blender: the images arrive, the ground's material samples both.
    if let Some(blender) = common::blender() {
        let r = blender_report(&blender, &dir.join("planet.glb"));
        assert_eq!(
            r["images"]["ground_color"],
            serde_json::json!([256, 128]),
            "{r}"
        );
        assert_eq!(
            r["images"]["ground_normal"],
            serde_json::json!([256, 128]),
            "{r}"
        );
        assert_eq!(r["ground"]["normal_map_nodes"], 1, "{r}");
        // (Blender 3.4 adds a "Specular Tint" image of its own for KHR_materials_specular.)
        let nodes = r["ground"]["image_nodes"].as_array().unwrap();
        for name in ["ground_color", "ground_normal"] {
            assert!(nodes.iter().any(|n| n == name), "{name}: {r}");
        }
    }
    // OBJ: the .mtl names the maps, which tobj reads as the diffuse and normal textures.
    let (_, mtls) = tobj::load_obj(dir.join("ground.obj"), &tobj::LoadOptions::default()).unwrap();
    let m = &mtls.unwrap()[0];
    assert_eq!(m.diffuse_texture.as_deref(), Some("ground_color.png"));
    assert_eq!(m.normal_texture.as_deref(), Some("ground_normal.png"));
    assert!(dir.join("ground_color.png").is_file() && dir.join("ground_normal.png").is_file());
}
