//! The glTF document: the builder of buffer views and accessors over the [`Bin`], the
//! shells' meshes, and [`document`], which puts the scene together.

use super::buffer::{Bin, IndexWidth, f32_bytes, flip_v};
use super::material::material;
use super::{Additions, Light};
use crate::mesh::Mesh;
use crate::params::Params;
use crate::planet::Planet;
use crate::scene::{CAMERA_FAR, CAMERA_FOV_Y_DEG, CAMERA_NEAR, CAMERA_POSITION, LIGHT_POSITION};
use crate::shell::Shell;
use glam::{Quat, Vec3};
use gltf::json;
use json::validation::Checked::Valid;
use json::validation::USize64;
use std::borrow::Cow;
use std::collections::BTreeMap;

pub(super) struct Builder<'a> {
    pub(super) root: json::Root,
    pub(super) bin: Bin<'a>,
    /// Accessors already written for a shared buffer (by its address): the animation's
    /// water frames share the base sphere's indices and texture coordinates.
    pub(super) shared: BTreeMap<usize, json::Index<json::Accessor>>,
}

fn raw_extras(value: &serde_json::Value) -> json::Extras {
    Some(serde_json::value::to_raw_value(value).expect("JSON values always serialise"))
}

impl<'a> Builder<'a> {
    pub(super) fn view(
        &mut self,
        bytes: Cow<'a, [u8]>,
        target: Option<json::buffer::Target>,
    ) -> json::Index<json::buffer::View> {
        let len = bytes.len();
        let offset = self.bin.push(bytes);
        self.view_at(offset, len, target)
    }

    /// A buffer view of `len` bytes at `offset` (already pushed).
    pub(super) fn view_at(
        &mut self,
        offset: usize,
        len: usize,
        target: Option<json::buffer::Target>,
    ) -> json::Index<json::buffer::View> {
        self.root.push(json::buffer::View {
            buffer: json::Index::new(0),
            byte_length: USize64::from(len),
            byte_offset: Some(USize64::from(offset)),
            byte_stride: None,
            extensions: None,
            extras: None,
            name: None,
            target: target.map(Valid),
        })
    }

    #[allow(clippy::too_many_arguments)]
    pub(super) fn accessor(
        &mut self,
        bytes: Cow<'a, [u8]>,
        count: usize,
        component: json::accessor::ComponentType,
        type_: json::accessor::Type,
        target: Option<json::buffer::Target>,
        min: Option<serde_json::Value>,
        max: Option<serde_json::Value>,
    ) -> json::Index<json::Accessor> {
        let len = bytes.len();
        let offset = self.bin.push(bytes);
        self.accessor_at(offset, len, count, component, type_, target, min, max)
    }

    pub(super) fn floats<const N: usize>(
        &mut self,
        data: &'a [[f32; N]],
        type_: json::accessor::Type,
    ) -> json::Index<json::Accessor> {
        self.accessor(
            f32_bytes(data),
            data.len(),
            json::accessor::ComponentType::F32,
            type_,
            Some(json::buffer::Target::ArrayBuffer),
            None,
            None,
        )
    }

    /// `tangents`: the TANGENT attribute of a textured mesh, which then carries its colour
    /// in the texture rather than in COLOR_0 (glTF multiplies the two).
    pub(super) fn mesh(
        &mut self,
        mesh: &'a Mesh,
        material: json::Index<json::Material>,
        tangents: Option<&[[f32; 4]]>,
    ) -> json::Index<json::Mesh> {
        use json::accessor::Type;
        let (min, max) = mesh.bounds();
        let positions = self.accessor(
            f32_bytes(&mesh.positions),
            mesh.vertex_count(),
            json::accessor::ComponentType::F32,
            Type::Vec3,
            Some(json::buffer::Target::ArrayBuffer),
            Some(serde_json::json!(min)),
            Some(serde_json::json!(max)),
        );
        let mut attributes = BTreeMap::new();
        attributes.insert(Valid(json::mesh::Semantic::Positions), positions);
        attributes.insert(
            Valid(json::mesh::Semantic::Normals),
            self.floats(&mesh.normals, Type::Vec3),
        );
        if let (Some(c), None) = (&mesh.colors, tangents) {
            attributes.insert(
                Valid(json::mesh::Semantic::Colors(0)),
                self.floats(c, Type::Vec3),
            );
        }
        if let Some(t) = tangents {
            let unit: Vec<[f32; 4]> = t.iter().map(|&t| unit_tangent(t)).collect();
            attributes.insert(
                Valid(json::mesh::Semantic::Tangents),
                self.accessor(
                    Cow::Owned(f32_bytes(&unit).into_owned()),
                    unit.len(),
                    json::accessor::ComponentType::F32,
                    Type::Vec4,
                    Some(json::buffer::Target::ArrayBuffer),
                    None,
                    None,
                ),
            );
        }
        if let Some(uv) = &mesh.texcoords {
            let a = self.shared_texcoords(uv);
            attributes.insert(Valid(json::mesh::Semantic::TexCoords(0)), a);
        }
        let indices = self.shared_indices(&mesh.indices, mesh.vertex_count());
        self.push_mesh(&mesh.name, attributes, indices, material)
    }

    /// The accessor of a texture-coordinate buffer ([`flip_v`]), written once however
    /// many meshes share it.
    pub(super) fn shared_texcoords(
        &mut self,
        uv: &crate::mesh::Shared<[f32; 2]>,
    ) -> json::Index<json::Accessor> {
        self.shared_by(std::sync::Arc::as_ptr(uv) as usize, |b| {
            let flipped = flip_v(uv);
            b.accessor(
                Cow::Owned(f32_bytes(&flipped).into_owned()),
                flipped.len(),
                json::accessor::ComponentType::F32,
                json::accessor::Type::Vec2,
                Some(json::buffer::Target::ArrayBuffer),
                None,
                None,
            )
        })
    }

    /// The accessor `make` writes, once per shared buffer (`key`, its address).
    pub(super) fn shared_by(
        &mut self,
        key: usize,
        make: impl FnOnce(&mut Self) -> json::Index<json::Accessor>,
    ) -> json::Index<json::Accessor> {
        if let Some(&a) = self.shared.get(&key) {
            return a;
        }
        let a = make(self);
        self.shared.insert(key, a);
        a
    }

    /// The accessor of an index buffer (of meshes with `vertices` vertices), written once
    /// however many meshes share it.
    pub(super) fn shared_indices(
        &mut self,
        indices: &'a crate::mesh::Shared<u32>,
        vertices: usize,
    ) -> json::Index<json::Accessor> {
        self.shared_by(std::sync::Arc::as_ptr(indices) as usize, |b| {
            let width = IndexWidth::for_vertices(vertices);
            b.accessor(
                width.bytes(indices),
                indices.len(),
                width.component(),
                json::accessor::Type::Scalar,
                Some(json::buffer::Target::ElementArrayBuffer),
                None,
                None,
            )
        })
    }

    /// A mesh of one triangle primitive.
    pub(super) fn push_mesh(
        &mut self,
        name: &str,
        attributes: BTreeMap<
            json::validation::Checked<json::mesh::Semantic>,
            json::Index<json::Accessor>,
        >,
        indices: json::Index<json::Accessor>,
        material: json::Index<json::Material>,
    ) -> json::Index<json::Mesh> {
        self.root.push(json::Mesh {
            extensions: None,
            extras: None,
            name: Some(name.into()),
            primitives: vec![json::mesh::Primitive {
                attributes,
                extensions: None,
                extras: None,
                indices: Some(indices),
                material: Some(material),
                mode: Valid(json::mesh::Mode::Triangles),
                targets: None,
            }],
            weights: None,
        })
    }

    /// An accessor over `len` bytes at `offset` of the buffer (already pushed).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn accessor_at(
        &mut self,
        offset: usize,
        len: usize,
        count: usize,
        component: json::accessor::ComponentType,
        type_: json::accessor::Type,
        target: Option<json::buffer::Target>,
        min: Option<serde_json::Value>,
        max: Option<serde_json::Value>,
    ) -> json::Index<json::Accessor> {
        let view = self.view_at(offset, len, target);
        self.root.push(json::Accessor {
            buffer_view: Some(view),
            byte_offset: None,
            count: USize64::from(count),
            component_type: Valid(json::accessor::GenericComponentType(component)),
            extensions: None,
            extras: None,
            type_: Valid(type_),
            min,
            max,
            name: None,
            normalized: false,
            sparse: None,
        })
    }
}

/// A MikkTSpace tangent as glTF requires it: xyz unit, w exactly +-1.
fn unit_tangent(t: [f32; 4]) -> [f32; 4] {
    let v = Vec3::new(t[0], t[1], t[2]).normalize_or(Vec3::X);
    [v.x, v.y, v.z, if t[3] < 0.0 { -1.0 } else { 1.0 }]
}

/// The glTF document and its binary buffer. `bin_uri`: the `.bin` file's name for
/// `.gltf`, `None` for `.glb` (the buffer is the GLB's BIN chunk).
pub fn document<'a>(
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
    b.root.asset = json::Asset {
        copyright: None,
        extensions: None,
        extras: raw_extras(&serde_json::json!({ "little_planet": params.to_toml_table() })),
        generator: Some(concat!("little-planet ", env!("CARGO_PKG_VERSION")).into()),
        min_version: None,
        version: "2.0".into(),
    };
    let maps = textures.map(|t| b.textures(t));
    let mut nodes = Vec::new();
    let mut flipbooks = Vec::new();
    for (shell, mesh) in planet.iter() {
        if let Some((frames, info)) = add.frames.and_then(|f| {
            f.info_of(shell)
                .map(|i| (f, i.copied().collect::<Vec<_>>()))
        }) {
            let mat = b.root.push(material(shell, params, None));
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
            let mat = b
                .root
                .push(material(shell, params, maps.filter(|_| ground)));
            let tangents = textures.filter(|_| ground).map(|t| t.tangents.as_slice());
            b.mesh(mesh, mat, tangents)
        });
        let translation = shell.at_light().then_some(LIGHT_POSITION);
        nodes.push(b.root.push(json::Node {
            mesh: m,
            name: Some(mesh.name.clone()),
            translation,
            ..Default::default()
        }));
    }
    if let Some(frames) = add.frames {
        b.flipbook_animation(&flipbooks, frames);
    }

    nodes.push(b.light_node(add.light));
    nodes.push(b.camera_node());

    let scene = b.root.push(json::Scene {
        extensions: None,
        extras: None,
        name: Some("little planet".into()),
        nodes,
    });
    b.root.scene = Some(scene);
    b.root.push(json::Buffer {
        byte_length: USize64::from(b.bin.len),
        extensions: None,
        extras: None,
        name: None,
        uri: bin_uri.map(Into::into),
    });
    (b.root, b.bin)
}

impl Builder<'_> {
    /// The light, as the KHR_lights_punctual extension declares it, and its node; the
    /// extensions the document uses.
    pub(super) fn light_node(&mut self, light: Light) -> json::Index<json::Node> {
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
        if self.root.materials.iter().any(|m| m.extensions.is_some()) {
            self.root
                .extensions_used
                .push("KHR_materials_specular".into());
        }
        let l = Vec3::from(LIGHT_POSITION);
        let rot = Quat::from_rotation_arc(Vec3::NEG_Z, (-l).normalize());
        self.root.push(json::Node {
            name: Some("light".into()),
            translation: Some(LIGHT_POSITION),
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
