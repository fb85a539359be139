//! Every file an export writes re-imports: glTF with the `gltf` crate (nodes, counts,
//! bounds, attributes, materials, light, camera, extras), OBJ with tobj.

#![allow(clippy::field_reassign_with_default)]

use crate::common;

use common::{build, small_params};
use little_planet::Shell;
use little_planet::export::{self, Format};
use little_planet::{Params, Planet};

fn check_document(
    doc: &gltf::Document,
    buffers: &[gltf::buffer::Data],
    planet: &Planet,
    params: &Params,
) {
    let scene = doc.default_scene().expect("a default scene");
    let names: Vec<&str> = scene.nodes().filter_map(|n| n.name()).collect();
    assert_eq!(
        names,
        [
            "ground",
            "water",
            "clouds",
            "atmosphere",
            "sun",
            "light",
            "camera"
        ]
    );
    for mesh in planet.iter().map(|(_, m)| m) {
        let node = doc
            .nodes()
            .find(|n| n.name() == Some(mesh.name.as_str()))
            .unwrap();
        if mesh.vertex_count() == 0 {
            assert!(
                node.mesh().is_none(),
                "an empty {} has a node but no mesh",
                mesh.name
            );
            continue;
        }
        let m = node.mesh().unwrap();
        assert_eq!(m.name(), Some(mesh.name.as_str()));
        let prim = m.primitives().next().unwrap();
        let reader = prim.reader(|b| Some(&buffers[b.index()]));
        let positions: Vec<[f32; 3]> = reader.read_positions().unwrap().collect();
        assert_eq!(positions, mesh.positions, "{} positions", mesh.name);
        let normals: Vec<[f32; 3]> = reader.read_normals().unwrap().collect();
        assert_eq!(normals, mesh.normals, "{} normals", mesh.name);
        let indices: Vec<u32> = reader.read_indices().unwrap().into_u32().collect();
        assert_eq!(indices, *mesh.indices, "{} indices", mesh.name);
        let bounds = prim.bounding_box();
        assert_eq!(
            (bounds.min, bounds.max),
            mesh.bounds(),
            "{} POSITION min/max",
            mesh.name
        );
        let colors = reader
            .read_colors(0)
            .map(|c| c.into_rgb_f32().collect::<Vec<_>>());
        assert_eq!(
            colors.as_ref(),
            mesh.colors.as_ref(),
            "{} COLOR_0",
            mesh.name
        );
        // glTF's v runs down the image: TEXCOORD_0 is (u, 1 - t).
        let uv = reader
            .read_tex_coords(0)
            .map(|t| t.into_f32().collect::<Vec<_>>());
        let want: Option<Vec<[f32; 2]>> = mesh
            .texcoords
            .as_ref()
            .map(|t| t.iter().map(|&[u, t]| [u, 1.0 - t]).collect());
        assert_eq!(uv, want, "{} TEXCOORD_0", mesh.name);
        // u16 indices where they fit, u32 where they do not.
        let want = if mesh.vertex_count() < 65535 {
            gltf::accessor::DataType::U16
        } else {
            gltf::accessor::DataType::U32
        };
        assert_eq!(prim.indices().unwrap().data_type(), want);
        let mat = prim.material();
        assert_eq!(mat.name(), Some(mesh.name.as_str()));
        let blend = matches!(mesh.name.as_str(), "water" | "clouds" | "atmosphere");
        assert_eq!(
            mat.alpha_mode() == gltf::material::AlphaMode::Blend,
            blend,
            "{}",
            mesh.name
        );
    }
    // Every bufferView starts on a 4-byte boundary.
    for v in doc.views() {
        assert_eq!(v.offset() % 4, 0);
    }
    let water = doc.materials().find(|m| m.name() == Some("water")).unwrap();
    assert_eq!(
        water.pbr_metallic_roughness().base_color_factor(),
        [0.0, 0.0, 1.0, 0.6]
    );
    // The atmosphere's specular colour (#dddd00, linear) and the ground's lack of one ride
    // on KHR_materials_specular.
    let atmosphere = doc
        .materials()
        .find(|m| m.name() == Some("atmosphere"))
        .unwrap();
    let spec = atmosphere
        .specular()
        .expect("KHR_materials_specular on the atmosphere");
    let want = little_planet::color::srgb_to_linear3(params.atmosphere_color.srgb());
    assert_eq!(spec.specular_color_factor(), want);
    assert_eq!(
        atmosphere.pbr_metallic_roughness().base_color_factor(),
        [1.0, 1.0, 1.0, params.atmosphere_opacity]
    );
    let ground = doc
        .materials()
        .find(|m| m.name() == Some("ground"))
        .unwrap();
    assert_eq!(ground.specular().unwrap().specular_factor(), 0.0);
    let sun = doc.materials().find(|m| m.name() == Some("sun")).unwrap();
    assert_eq!(sun.emissive_factor(), [1.0, 1.0, 1.0]);

    let light_node = doc.nodes().find(|n| n.name() == Some("light")).unwrap();
    let light = light_node.light().expect("KHR_lights_punctual light");
    assert!(matches!(
        light.kind(),
        gltf::khr_lights_punctual::Kind::Directional
    ));
    // Aimed from the light position at the planet: local -Z is the direction L -> 0.
    let (_, rot, _) = light_node.transform().decomposed();
    let dir = glam::Quat::from_array(rot) * glam::Vec3::NEG_Z;
    let want = -glam::Vec3::from(little_planet::scene::LIGHT_POSITION).normalize();
    assert!(dir.angle_between(want) < 1e-4);

    let cam_node = doc.nodes().find(|n| n.name() == Some("camera")).unwrap();
    assert_eq!(cam_node.transform().decomposed().0, [0.0, 0.0, 1000.0]);
    match cam_node.camera().unwrap().projection() {
        gltf::camera::Projection::Perspective(p) => {
            assert!((p.yfov() - 75f32.to_radians()).abs() < 1e-6);
            assert_eq!((p.znear(), p.zfar()), (1.0, Some(100000.0)));
        }
        _ => panic!("perspective camera expected"),
    }

    // The full parameter set rides along and regenerates the planet exactly.
    let extras = doc.as_json().asset.extras.as_ref().expect("asset extras");
    let v: serde_json::Value = serde_json::from_str(extras.get()).unwrap();
    let table = &v["little_planet"];
    assert_eq!(table.as_object().unwrap().len(), Params::specs().len());
    let toml_text =
        toml::to_string(&serde_json::from_value::<toml::Table>(table.clone()).unwrap()).unwrap();
    let mut again = Params::default();
    again.apply_toml(&toml_text, "extras").unwrap();
    assert_eq!(&again, params);
}

#[test]
fn glb_reimports_with_the_same_meshes() {
    for (sphere, normals) in [("uv", "analytic"), ("ico", "average"), ("uv", "flat")] {
        let mut params = small_params();
        params.set("sphere", sphere).unwrap();
        params.set("normals", normals).unwrap();
        let planet = build(&params);
        let glb = export::gltf::encode_glb_vec(&planet, &params).unwrap();
        let (doc, buffers, _) = gltf::import_slice(&glb).unwrap();
        check_document(&doc, &buffers, &planet, &params);
    }
}

#[test]
fn a_planet_without_clouds_exports_an_empty_clouds_node() {
    let mut params = small_params();
    params.cloud_variation = 0.0; // f is one value everywhere, below a limit of 1
    params.cloud_limit = 1.0;
    let planet = build(&params);
    assert_eq!(planet[Shell::Clouds].vertex_count(), 0);
    let glb = export::gltf::encode_glb_vec(&planet, &params).unwrap();
    let (doc, buffers, _) = gltf::import_slice(&glb).unwrap();
    check_document(&doc, &buffers, &planet, &params);
    let dir = common::temp_dir("obj-no-clouds");
    export::write(&planet, &params, Format::Obj, &dir).unwrap();
    assert!(dir.join("clouds.obj").is_file());
}

#[test]
fn large_meshes_use_u32_indices() {
    let mut params = Params::default();
    params.segments = 300; // 90601 vertices
    let planet = build(&params);
    let glb = export::gltf::encode_glb_vec(&planet, &params).unwrap();
    let (doc, buffers, _) = gltf::import_slice(&glb).unwrap();
    check_document(&doc, &buffers, &planet, &params);
}

#[test]
fn gltf_with_bin_reimports_from_disk() {
    let params = small_params();
    let planet = build(&params);
    let dir = common::temp_dir("gltf-reimport");
    let files = export::write(&planet, &params, Format::Gltf, &dir).unwrap();
    let names: Vec<String> = files
        .iter()
        .map(|f| f.file_name().unwrap().to_string_lossy().into())
        .collect();
    assert_eq!(names, ["planet.gltf", "planet.bin", "planet.toml"]);
    let (doc, buffers, _) = gltf::import(dir.join("planet.gltf")).unwrap();
    check_document(&doc, &buffers, &planet, &params);
}

#[test]
fn obj_set_reimports_with_tobj() {
    let params = small_params();
    let planet = build(&params);
    let dir = common::temp_dir("obj-reimport");
    export::write(&planet, &params, Format::Obj, &dir).unwrap();
    for (shell, mesh) in planet.iter().filter(|(s, _)| s.in_obj()) {
        let path = dir.join(format!("{shell}.obj"));
        let (models, materials) = tobj::load_obj(
            &path,
            &tobj::LoadOptions {
                triangulate: true,
                ..Default::default()
            },
        )
        .unwrap();
        let materials = materials.unwrap();
        assert_eq!(models.len(), 1);
        let m = &models[0].mesh;
        assert_eq!(models[0].name, mesh.name);
        assert_eq!(m.positions.len(), mesh.vertex_count() * 3, "{}", mesh.name);
        assert_eq!(m.normals.len(), mesh.vertex_count() * 3);
        assert_eq!(m.texcoords.len(), mesh.vertex_count() * 2);
        // tobj numbers vertices in order of first use, so compare corner by corner.
        assert_eq!(m.indices.len(), mesh.indices.len(), "{} faces", mesh.name);
        let at = |v: &[f32], i: u32, n: usize| {
            (0..n).map(|k| v[n * i as usize + k]).collect::<Vec<f32>>()
        };
        for (c, (&ours, &theirs)) in mesh.indices.iter().zip(&m.indices).enumerate() {
            let o = ours as usize;
            assert!(
                at(&m.positions, theirs, 3) == mesh.positions[o],
                "{} corner {c}: position",
                mesh.name
            );
            assert!(
                at(&m.normals, theirs, 3) == mesh.normals[o],
                "{} corner {c}: normal",
                mesh.name
            );
            if let Some(uv) = &mesh.texcoords {
                assert!(
                    at(&m.texcoords, theirs, 2) == uv[o],
                    "{} corner {c}: texcoord",
                    mesh.name
                );
            }
            if let Some(colors) = &mesh.colors {
                // OBJ holds display (sRGB) values.
                let srgb = at(&m.vertex_color, theirs, 3);
                for k in 0..3 {
                    let lin = little_planet::color::srgb_to_linear(srgb[k]);
                    assert!(
                        (lin - colors[o][k]).abs() < 1e-5,
                        "{} corner {c}: colour",
                        mesh.name
                    );
                }
            }
        }
        assert_eq!(m.vertex_color.is_empty(), mesh.colors.is_none());
        assert_eq!(materials.len(), 1);
        assert_eq!(materials[0].name, mesh.name);
        let d = materials[0].dissolve.unwrap();
        let want = match mesh.name.as_str() {
            "water" => 0.6,
            "clouds" => params.effective_cloud_density(),
            "atmosphere" => params.atmosphere_opacity,
            _ => 1.0,
        };
        assert!((d - want).abs() < 1e-6, "{} opacity", mesh.name);
    }
}

#[test]
fn exports_are_deterministic() {
    let params = small_params();
    let (p1, p2) = (build(&params), build(&params));
    let bytes = |p| {
        export::encode(p, &params, Format::All)
            .unwrap()
            .iter()
            .map(|f| (f.name.clone(), f.bytes()))
            .collect::<Vec<_>>()
    };
    assert!(bytes(&p1) == bytes(&p2));
}

/// `--light` states the sun's intensity for its clients: pi x 683 lux for Blender's
/// importer (the default), pi for the web's viewers; the viewers' file validates; a bad
/// value is one message and exit 2, with nothing written.
#[test]
fn the_light_is_stated_for_its_clients() {
    let intensity = |dir: &std::path::Path| {
        let (doc, _, _) = gltf::import(dir.join("planet.glb")).unwrap();
        let light = doc.lights().expect("KHR_lights_punctual").next().unwrap();
        light.intensity()
    };
    let blender = common::export_into("light-blender", &["--segments", "16"]);
    let viewer = common::export_into("light-viewer", &["--segments", "16", "--light", "viewer"]);
    let pi = std::f32::consts::PI;
    assert_eq!(intensity(&blender), pi * 683.0);
    assert_eq!(intensity(&viewer), pi);
    common::validate(&[viewer.join("planet.glb")]);
    let dir = common::temp_dir("light-bad");
    let out = common::planet(&dir, &["export", "--light", "sun"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("blender") && err.contains("viewer"), "{err}");
    assert!(!dir.join("out").exists());
}
