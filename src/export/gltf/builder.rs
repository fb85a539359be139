//! The builder of the glTF document's buffer views and accessors over the [`Bin`]: each
//! shell's mesh, with the buffers the animation's frames share written once.

use super::buffer::{Bin, IndexWidth, f32_bytes, flip_v};
use crate::mesh::Mesh;
use glam::Vec3;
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
