//! The animation as a glTF flipbook: one node per frame of water and clouds, whose bytes
//! are built when the file is written, and one animation that shows each on its frame.

use super::buffer::{Attr, IndexWidth, Piece, f32_bytes};
use super::builder::Builder;
use crate::animation::{Frames, MeshInfo};
use crate::shell::Shell;
use gltf::json;
use json::validation::Checked::Valid;
use std::borrow::Cow;
use std::collections::BTreeMap;

impl<'a> Builder<'a> {
    /// Frame `k` of an animated shell: a node `water_0001` (numbered from 1, as Blender's
    /// frames and the OBJ sequence), shown (scale 1) on its frame only; frame 0's is
    /// shown when nothing plays. An empty frame (no cloud) is a node without a mesh.
    pub(super) fn frame_node(
        &mut self,
        shell: Shell,
        k: usize,
        info: &MeshInfo,
        material: json::Index<json::Material>,
        frames: &'a Frames,
    ) -> json::Index<json::Node> {
        let m = (info.vertices > 0).then(|| self.frame_mesh(shell, k, info, material, frames));
        self.root.push(json::Node {
            mesh: m,
            name: Some(crate::animation::frame_name(shell, k)),
            scale: (k != 0).then_some([0.0; 3]),
            ..Default::default()
        })
    }

    /// Frame `k`'s mesh of `shell`, its bytes made when written: POSITION (with the
    /// bounds [`Frames::new`] measured) and NORMAL per frame; a frame on the base sphere's
    /// topology (the water, unless flat) shares its indices and texture coordinates, written
    /// once for every frame.
    fn frame_mesh(
        &mut self,
        shell: Shell,
        k: usize,
        info: &MeshInfo,
        material: json::Index<json::Material>,
        frames: &'a Frames,
    ) -> json::Index<json::Mesh> {
        use json::accessor::{ComponentType, Type};
        let array = Some(json::buffer::Target::ArrayBuffer);
        let deferred = |b: &mut Self, attr: Attr, len: usize, count: usize, ty, min, max| {
            let offset = b.bin.push_piece(Piece::Frame { shell, k, attr }, len);
            b.accessor_at(offset, len, count, ComponentType::F32, ty, array, min, max)
        };
        let n = info.vertices;
        let (lo, hi) = info.bounds;
        let positions = deferred(
            self,
            Attr::Positions,
            n * 12,
            n,
            Type::Vec3,
            Some(serde_json::json!(lo)),
            Some(serde_json::json!(hi)),
        );
        let normals = deferred(self, Attr::Normals, n * 12, n, Type::Vec3, None, None);
        let mut attributes = BTreeMap::new();
        attributes.insert(Valid(json::mesh::Semantic::Positions), positions);
        attributes.insert(Valid(json::mesh::Semantic::Normals), normals);
        if info.colors {
            let c = deferred(self, Attr::Colors, n * 12, n, Type::Vec3, None, None);
            attributes.insert(Valid(json::mesh::Semantic::Colors(0)), c);
        }
        let shared = info.base_topology;
        if info.texcoords {
            let uv = if shared {
                self.shared_texcoords(frames.base.uv.as_ref().expect("a UV sphere"))
            } else {
                deferred(self, Attr::Texcoords, n * 8, n, Type::Vec2, None, None)
            };
            attributes.insert(Valid(json::mesh::Semantic::TexCoords(0)), uv);
        }
        let indices = if shared {
            self.shared_indices(&frames.base.indices, n)
        } else {
            let width = IndexWidth::for_vertices(n);
            let len = info.indices * width.size();
            let offset = self.bin.push_piece(
                Piece::Frame {
                    shell,
                    k,
                    attr: Attr::Indices(width),
                },
                len,
            );
            self.accessor_at(
                offset,
                len,
                info.indices,
                width.component(),
                Type::Scalar,
                Some(json::buffer::Target::ElementArrayBuffer),
                None,
                None,
            )
        };
        self.push_mesh(shell.name(), attributes, indices, material)
    }

    /// One animation, "little planet", that plays every flipbook: each frame node's scale
    /// steps to 1 at its frame's time and back to 0 at the next (STEP interpolation, which
    /// Blender imports as constant keyframes).
    pub(super) fn flipbook_animation(
        &mut self,
        nodes: &[json::Index<json::Node>],
        frames: &Frames,
    ) {
        use json::accessor::{ComponentType, Type};
        use json::animation::{Channel, Interpolation, Property, Sampler, Target};
        let a = frames.animation;
        let n = a.steps();
        let mut samplers = Vec::new();
        let mut channels = Vec::new();
        for (i, &node) in nodes.iter().enumerate() {
            let k = i % (n + 1);
            // Keys: 0 (hidden or, for frame 0, shown), its own time, the next frame's.
            let mut keys: Vec<(f32, f32)> = Vec::new();
            if k > 0 {
                keys.push((0.0, 0.0));
            }
            keys.push((a.seconds_at(k), 1.0));
            if k < n {
                keys.push((a.seconds_at(k + 1), 0.0));
            }
            let times: Vec<[f32; 1]> = keys.iter().map(|&(t, _)| [t]).collect();
            let scales: Vec<[f32; 3]> = keys.iter().map(|&(_, s)| [s; 3]).collect();
            let (lo, hi) = (times[0][0], times[times.len() - 1][0]);
            // Animation data: buffer views without a target, as the spec asks.
            let input = self.accessor(
                Cow::Owned(f32_bytes(&times).into_owned()),
                times.len(),
                ComponentType::F32,
                Type::Scalar,
                None,
                Some(serde_json::json!([lo])),
                Some(serde_json::json!([hi])),
            );
            let output = self.accessor(
                Cow::Owned(f32_bytes(&scales).into_owned()),
                scales.len(),
                ComponentType::F32,
                Type::Vec3,
                None,
                None,
                None,
            );
            samplers.push(Sampler {
                input,
                interpolation: Valid(Interpolation::Step),
                output,
                extensions: None,
                extras: None,
            });
            channels.push(Channel {
                sampler: json::Index::new(i as u32),
                target: Target {
                    node,
                    path: Valid(Property::Scale),
                    extensions: None,
                    extras: None,
                },
                extensions: None,
                extras: None,
            });
        }
        self.root.push(json::Animation {
            name: Some("little planet".into()),
            channels,
            samplers,
            extensions: None,
            extras: None,
        });
    }
}
