//! The glTF document: [`document`] puts the scene together from the shells' meshes
//! (through the `builder`), their materials, the light and the camera.

use super::buffer::Bin;
use super::builder::Builder;
use super::material::material;
use super::{Additions, Light};
use crate::params::Params;
use crate::planet::Planet;
use crate::scene::{CAMERA_FAR, CAMERA_FOV_Y_DEG, CAMERA_NEAR, CAMERA_POSITION, light_position};
use crate::shell::Shell;
use glam::{Quat, Vec3};
use gltf::json;
use json::validation::Checked::Valid;
use json::validation::USize64;
use std::collections::BTreeMap;

fn raw_extras(value: &serde_json::Value) -> json::Extras {
    Some(serde_json::value::to_raw_value(value).expect("JSON values always serialise"))
}

/// The glTF document and its binary buffer. `bin_uri`: the `.bin` file's name for
/// `.gltf`, `None` for `.glb` (the buffer is the GLB's BIN chunk).
pub(crate) fn document<'a>(
    planet: &'a Planet,
    params: &Params,
    bin_uri: Option<&str>,
    add: Additions<'_, 'a>,
) -> (json::Root, Bin<'a>) {
    let mut b = Builder {
        root: json::Root::default(),
        bin: Bin::default(),
        shared: BTreeMap::new(),
    };
    let textures = add.textures;
    b.root.asset = asset(params);
    let maps = textures.map(|t| b.textures(t));
    let mut nodes = Vec::new();
    let mut flipbooks = Vec::new();
    for (shell, mesh) in planet.iter() {
        if let Some((frames, info)) = add.frames.and_then(|f| {
            f.info_of(shell)
                .map(|i| (f, i.copied().collect::<Vec<_>>()))
        }) {
            let mat = b.root.push(material(shell, params, None, None));
            let children: Vec<_> = info
                .iter()
                .enumerate()
                .map(|(k, m)| b.frame_node(shell, k, m, mat, frames))
                .collect();
            flipbooks.extend(children.iter().copied());
            nodes.push(b.root.push(json::Node {
                name: Some(shell.name().into()),
                children: Some(children),
                ..Default::default()
            }));
            continue;
        }
        // A shell can be empty (no cloud reaches a cloud limit of 1): glTF has no empty
        // accessors, so its node is kept, named, without a mesh.
        let m = (mesh.vertex_count() > 0).then(|| {
            let ground = shell == Shell::Ground;
            let ring = (shell == Shell::Rings).then(|| b.ring_texture(params));
            let mat = b
                .root
                .push(material(shell, params, maps.filter(|_| ground), ring));
            let tangents = textures.filter(|_| ground).map(|t| t.tangents.as_slice());
            b.mesh(mesh, mat, tangents)
        });
        let translation = shell.at_light().then_some(light_position(params));
        let extras = match shell {
            Shell::Ground => crate::export::crater_catalogue(params)
                .and_then(|c| raw_extras(&serde_json::json!({ "craters": c }))),
            _ => None,
        };
        nodes.push(b.root.push(json::Node {
            mesh: m,
            name: Some(mesh.name.clone()),
            translation,
            extras,
            ..Default::default()
        }));
    }
    // With every animated shell switched off there is nothing to play: no animation.
    if let Some(frames) = add.frames.filter(|_| !flipbooks.is_empty()) {
        b.flipbook_animation(&flipbooks, frames);
    }

    nodes.push(b.light_node(add.light, light_position(params)));
    nodes.push(b.camera_node());

    b.finish(nodes, bin_uri)
}

/// The asset block: the generator, and the parameters as extras so that a reader can
/// rebuild the planet.
fn asset(params: &Params) -> json::Asset {
    json::Asset {
        copyright: None,
        extensions: None,
        extras: raw_extras(&serde_json::json!({ "little_planet": params.to_toml_table() })),
        generator: Some(concat!("little-planet ", env!("CARGO_PKG_VERSION")).into()),
        min_version: None,
        version: "2.0".into(),
    }
}

impl<'a> Builder<'a> {
    /// The scene of `nodes` and the one buffer: the document is complete.
    fn finish(
        mut self,
        nodes: Vec<json::Index<json::Node>>,
        bin_uri: Option<&str>,
    ) -> (json::Root, Bin<'a>) {
        let scene = self.root.push(json::Scene {
            extensions: None,
            extras: None,
            name: Some("little planet".into()),
            nodes,
        });
        self.root.scene = Some(scene);
        self.root.push(json::Buffer {
            byte_length: USize64::from(self.bin.len),
            extensions: None,
            extras: None,
            name: None,
            uri: bin_uri.map(Into::into),
        });
        (self.root, self.bin)
    }

    /// The light, as the KHR_lights_punctual extension declares it, and its node; the
    /// extensions the document uses.
    pub(super) fn light_node(&mut self, light: Light, at: [f32; 3]) -> json::Index<json::Node> {
        // The original's light was a point light without falloff: every surface got the same
        // intensity, from the direction of L. A glTF point light falls off with the square of
        // the distance (from 10000 away the planet would be lit 1e-8 as bright, and unevenly),
        // so a directional light along L -> origin matches the original better.
        use json::extensions::scene::khr_lights_punctual as klp;
        let light = klp::Light {
            color: [1.0, 1.0, 1.0],
            extensions: None,
            extras: None,
            intensity: light.intensity(),
            name: Some("light".into()),
            range: None,
            spot: None,
            type_: Valid(klp::Type::Directional),
        };
        self.root.extensions = Some(json::extensions::root::Root {
            khr_lights_punctual: Some(json::extensions::root::KhrLightsPunctual {
                lights: vec![light],
            }),
        });
        self.root.extensions_used.push("KHR_lights_punctual".into());
        let used = |f: fn(&json::extensions::material::Material) -> bool| {
            self.root
                .materials
                .iter()
                .any(|m| m.extensions.as_ref().is_some_and(f))
        };
        let (specular, strength) = (
            used(|e| e.specular.is_some()),
            used(|e| e.emissive_strength.is_some()),
        );
        if specular {
            self.root
                .extensions_used
                .push("KHR_materials_specular".into());
        }
        if strength {
            self.root
                .extensions_used
                .push("KHR_materials_emissive_strength".into());
        }
        let l = Vec3::from(at);
        let rot = Quat::from_rotation_arc(Vec3::NEG_Z, (-l).normalize());
        self.root.push(json::Node {
            name: Some("light".into()),
            translation: Some(at),
            rotation: Some(json::scene::UnitQuaternion(rot.to_array())),
            extensions: Some(json::extensions::scene::Node {
                khr_lights_punctual: Some(klp::KhrLightsPunctual {
                    light: json::Index::new(0),
                }),
            }),
            ..Default::default()
        })
    }

    /// The original's camera and its node.
    pub(super) fn camera_node(&mut self) -> json::Index<json::Node> {
        // The original's camera at (0, 0, 1000) looking at the origin: along -Z, as glTF's
        // cameras look, so it needs no rotation.
        let camera = self.root.push(json::Camera {
            name: Some("camera".into()),
            orthographic: None,
            perspective: Some(json::camera::Perspective {
                aspect_ratio: None,
                yfov: CAMERA_FOV_Y_DEG.to_radians(),
                zfar: Some(CAMERA_FAR),
                znear: CAMERA_NEAR,
                extensions: None,
                extras: None,
            }),
            type_: Valid(json::camera::Type::Perspective),
            extensions: None,
            extras: None,
        });
        self.root.push(json::Node {
            camera: Some(camera),
            name: Some("camera".into()),
            translation: Some(CAMERA_POSITION),
            ..Default::default()
        })
    }
}
