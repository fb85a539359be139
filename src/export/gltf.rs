//! glTF 2.0 writer (`.glb`, or `.gltf` with a `.bin`), following the spec and the gltf
//! crate's export example: one buffer, one tightly packed bufferView per attribute, each
//! starting on a 4-byte boundary; POSITION with min/max; u16 indices where they fit.
//!
//! The scene: nodes and meshes `ground`, `water`, `clouds`, `atmosphere`, `sun`, the light
//! `light` (KHR_lights_punctual) and the camera `camera`, all as the original placed them.
//! The full parameter set is the asset's `extras.little_planet`.

use crate::animation::{Frames, MeshInfo};
use crate::bake::GroundTextures;
use crate::color::srgb_to_linear3;
use crate::error::ExportError;
use crate::material::phong;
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

/// Illuminance of the directional light, lux, in Blender's convention. The original's
/// diffuse term is `albedo * dot(n, l)`; a Lambertian surface under a sun of strength `E`
/// W/m² reflects `albedo * E / pi`, so the sun needs strength pi. Blender's glTF importer
/// (3.4 and 4.x, lighting mode "Standard") divides lux by 683 lm/W to get W/m², hence
/// pi * 683 lux. Viewers that take the number as it is (three.js, the Khronos sample
/// viewer: there intensity pi gives the original's diffuse term) show the planet 683 times
/// too bright: set the light to pi, or the exposure down by log2(683) = 9.4 stops.
pub const LIGHT_INTENSITY: f32 = std::f32::consts::PI * BLENDER_LUMENS_PER_WATT;

/// Blender's glTF importer's conversion of lux to W/m² (`PBR_WATTS_TO_LUMENS`).
pub const BLENDER_LUMENS_PER_WATT: f32 = 683.0;

/// The binary buffer as a list of pieces borrowed from the meshes where their bytes can
/// be written as they are (f32 arrays on little-endian machines), so an export copies the
/// mesh data once, into the file.
#[derive(Default)]
pub struct Bin<'a> {
    pub parts: Vec<Piece<'a>>,
    pub len: usize,
}

/// A piece of the buffer: bytes, or an attribute of an animation frame, made when it is
/// written ([`GlbStream`]).
pub enum Piece<'a> {
    Bytes(Cow<'a, [u8]>),
    Frame { shell: Shell, k: usize, attr: Attr },
}

/// Which bytes of a frame's mesh a [`Piece::Frame`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Attr {
    Positions,
    Normals,
    /// glTF's `(u, 1 - t)`.
    Texcoords,
    /// As u16 (`true`) or u32.
    Indices(bool),
}

impl<'a> Bin<'a> {
    fn push(&mut self, bytes: Cow<'a, [u8]>) -> usize {
        let len = bytes.len();
        self.push_piece(Piece::Bytes(bytes), len)
    }

    fn push_piece(&mut self, piece: Piece<'a>, len: usize) -> usize {
        let offset = self.len;
        self.len += len;
        self.parts.push(piece);
        let pad = self.len.next_multiple_of(4) - self.len;
        if pad > 0 {
            self.parts
                .push(Piece::Bytes(Cow::Borrowed(&[0u8; 3][..pad])));
            self.len += pad;
        }
        offset
    }
}

/// The bytes of `attr` of `mesh`.
fn attr_bytes(mesh: &Mesh, attr: Attr) -> Vec<u8> {
    match attr {
        Attr::Positions => f32_bytes(&mesh.positions).into_owned(),
        Attr::Normals => f32_bytes(&mesh.normals).into_owned(),
        Attr::Texcoords => {
            let uv = mesh.texcoords.as_ref().map_or(&[][..], |t| &t[..]);
            let flipped: Vec<[f32; 2]> = uv.iter().map(|&[u, t]| [u, 1.0 - t]).collect();
            f32_bytes(&flipped).into_owned()
        }
        Attr::Indices(true) => mesh
            .indices
            .iter()
            .flat_map(|&i| (i as u16).to_le_bytes())
            .collect(),
        Attr::Indices(false) => mesh.indices.iter().flat_map(|&i| i.to_le_bytes()).collect(),
    }
}

/// A `.glb` (or a `.bin`): its head, then the buffer's pieces. Frames' pieces are built
/// as they are written, in parallel batches of a few frames per core, so memory holds a
/// batch of frames, not the animation.
pub struct GlbStream<'a> {
    pub head: Vec<u8>,
    pub pieces: Vec<Piece<'a>>,
    pub frames: Option<&'a Frames>,
}

impl crate::atomic::Contents for GlbStream<'_> {
    fn write_to(&self, out: &mut dyn std::io::Write) -> std::io::Result<()> {
        out.write_all(&self.head)?;
        let batch = rayon::current_num_threads() * 2;
        // The frames built last: (shell, first frame, meshes).
        let mut cache: Option<(Shell, usize, Vec<Mesh>)> = None;
        for piece in &self.pieces {
            match piece {
                Piece::Bytes(b) => out.write_all(b)?,
                &Piece::Frame { shell, k, attr } => {
                    let frames = self.frames.expect("frame pieces come with their frames");
                    let hit = matches!(&cache, Some((s, first, m))
                        if *s == shell && (*first..*first + m.len()).contains(&k));
                    if !hit {
                        let end = (k + batch).min(frames.animation.frame_count());
                        cache = Some((shell, k, frames.batch(shell, k..end)));
                    }
                    let (_, first, meshes) = cache.as_ref().expect("built above");
                    out.write_all(&attr_bytes(&meshes[k - first], attr))?;
                }
            }
        }
        Ok(())
    }
}

struct Builder<'a> {
    root: json::Root,
    bin: Bin<'a>,
    /// Accessors already written for a shared buffer (by its address): the animation's
    /// water frames share the base sphere's indices and texture coordinates.
    shared: BTreeMap<usize, json::Index<json::Accessor>>,
}

/// What a document holds beyond the planet: baked textures, animation frames.
#[derive(Clone, Copy, Debug, Default)]
pub struct Additions<'t, 'f> {
    /// Copied into the buffer.
    pub textures: Option<&'t GroundTextures>,
    /// Borrowed by the buffer, as the planet's meshes are.
    pub frames: Option<&'f Frames>,
}

fn raw_extras(value: &serde_json::Value) -> json::Extras {
    Some(serde_json::value::to_raw_value(value).expect("JSON values always serialise"))
}

/// f32 components as little-endian bytes: borrowed where the machine is little-endian.
pub fn f32_bytes<const N: usize>(data: &[[f32; N]]) -> Cow<'_, [u8]> {
    if cfg!(target_endian = "little") {
        Cow::Borrowed(bytemuck::cast_slice(data))
    } else {
        Cow::Owned(
            data.iter()
                .flatten()
                .flat_map(|c| c.to_le_bytes())
                .collect(),
        )
    }
}

/// Indices as u16 where every index fits below u16::MAX (the spec reserves the maximum
/// value), else u32.
fn index_bytes(
    indices: &[u32],
    vertex_count: usize,
) -> (Cow<'_, [u8]>, json::accessor::ComponentType) {
    if vertex_count < u16::MAX as usize {
        let out = indices
            .iter()
            .flat_map(|&i| (i as u16).to_le_bytes())
            .collect();
        (Cow::Owned(out), json::accessor::ComponentType::U16)
    } else if cfg!(target_endian = "little") {
        (
            Cow::Borrowed(bytemuck::cast_slice(indices)),
            json::accessor::ComponentType::U32,
        )
    } else {
        let out = indices.iter().flat_map(|&i| i.to_le_bytes()).collect();
        (Cow::Owned(out), json::accessor::ComponentType::U32)
    }
}

impl<'a> Builder<'a> {
    fn view(
        &mut self,
        bytes: Cow<'a, [u8]>,
        target: Option<json::buffer::Target>,
    ) -> json::Index<json::buffer::View> {
        let len = bytes.len();
        let offset = self.bin.push(bytes);
        self.view_at(offset, len, target)
    }

    /// A buffer view of `len` bytes at `offset` (already pushed).
    fn view_at(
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
    fn accessor(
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

    fn floats<const N: usize>(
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
    fn mesh(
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

    /// The accessor of a texture-coordinate buffer, written once however many meshes
    /// share it. glTF's v runs down the image: v = 1 - t, so that row 0 of an
    /// equirectangular map (the baked ones) is the north pole.
    fn shared_texcoords(
        &mut self,
        uv: &crate::mesh::Shared<[f32; 2]>,
    ) -> json::Index<json::Accessor> {
        self.shared_by(std::sync::Arc::as_ptr(uv) as usize, |b| {
            let flipped: Vec<[f32; 2]> = uv.iter().map(|&[u, t]| [u, 1.0 - t]).collect();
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
    fn shared_by(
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
    fn shared_indices(
        &mut self,
        indices: &'a crate::mesh::Shared<u32>,
        vertices: usize,
    ) -> json::Index<json::Accessor> {
        self.shared_by(std::sync::Arc::as_ptr(indices) as usize, |b| {
            let (bytes, component) = index_bytes(indices, vertices);
            b.accessor(
                bytes,
                indices.len(),
                component,
                json::accessor::Type::Scalar,
                Some(json::buffer::Target::ElementArrayBuffer),
                None,
                None,
            )
        })
    }

    /// A mesh of one triangle primitive.
    fn push_mesh(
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
    fn accessor_at(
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

/// The glTF material carrying a shell's Phong look as far as glTF goes: base colour = the
/// diffuse colour (linear), alpha = opacity (BLEND where below 1), metallic 0, roughness
/// from shininess (1 where there was no specular term), the specular colour through
/// KHR_materials_specular where it is not white (the atmosphere's yellow; 0 for the
/// ground, which had none), and the unlit sun as emission. Water was blended additively in
/// the original, which glTF cannot say: BLEND is the closest.
/// `maps`: the ground's (colour, normal) textures.
fn material(
    shell: Shell,
    params: &Params,
    maps: Option<(json::Index<json::Texture>, json::Index<json::Texture>)>,
) -> json::Material {
    let m = phong(shell, params);
    let base = srgb_to_linear3(m.diffuse);
    let blend = m.opacity < 1.0;
    let specular = if m.shininess.is_none() && !m.unlit {
        Some(json::extensions::material::Specular {
            specular_factor: json::extensions::material::SpecularFactor(0.0),
            ..Default::default()
        })
    } else if m.shininess.is_some() && m.specular != [1.0; 3] {
        Some(json::extensions::material::Specular {
            specular_color_factor: json::extensions::material::SpecularColorFactor(
                srgb_to_linear3(m.specular),
            ),
            ..Default::default()
        })
    } else {
        None
    };
    json::Material {
        alpha_cutoff: None,
        alpha_mode: Valid(if blend {
            json::material::AlphaMode::Blend
        } else {
            json::material::AlphaMode::Opaque
        }),
        double_sided: false,
        name: Some(shell.name().into()),
        pbr_metallic_roughness: json::material::PbrMetallicRoughness {
            base_color_factor: json::material::PbrBaseColorFactor([
                base[0], base[1], base[2], m.opacity,
            ]),
            base_color_texture: maps.map(|(c, _)| json::texture::Info {
                index: c,
                tex_coord: 0,
                extensions: None,
                extras: None,
            }),
            metallic_factor: json::material::StrengthFactor(0.0),
            roughness_factor: json::material::StrengthFactor(m.roughness()),
            metallic_roughness_texture: None,
            extensions: None,
            extras: None,
        },
        normal_texture: maps.map(|(_, n)| json::material::NormalTexture {
            index: n,
            scale: 1.0,
            tex_coord: 0,
            extensions: None,
            extras: None,
        }),
        occlusion_texture: None,
        emissive_texture: None,
        emissive_factor: json::material::EmissiveFactor(if m.unlit { base } else { [0.0; 3] }),
        extensions: specular.map(|s| json::extensions::material::Material { specular: Some(s) }),
        extras: None,
    }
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

    nodes.push(b.light_node());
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

impl<'a> Builder<'a> {
    /// Frame `k` of an animated shell: a node `water_0001` (numbered from 1, as Blender's
    /// frames and the OBJ sequence), shown (scale 1) on its frame only; frame 0's is
    /// shown when nothing plays. An empty frame (no cloud) is a node without a mesh.
    fn frame_node(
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
            name: Some(frame_name(shell, k)),
            scale: (k != 0).then_some([0.0; 3]),
            ..Default::default()
        })
    }

    /// Frame `k`'s mesh of `shell`, its bytes made when written: POSITION (with the
    /// bounds [`Frames::new`] measured) and NORMAL per frame; the water's indices and
    /// texture coordinates are the base sphere's, written once for every frame.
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
        let shared = shell == Shell::Water;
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
            let small = n < u16::MAX as usize;
            let (size, component) = if small {
                (2, ComponentType::U16)
            } else {
                (4, ComponentType::U32)
            };
            let len = info.indices * size;
            let offset = self.bin.push_piece(
                Piece::Frame {
                    shell,
                    k,
                    attr: Attr::Indices(small),
                },
                len,
            );
            self.accessor_at(
                offset,
                len,
                info.indices,
                component,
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
    fn flipbook_animation(&mut self, nodes: &[json::Index<json::Node>], frames: &Frames) {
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

/// The name of frame `k` (from 0) of `shell`: `water_0001` for frame 0.
pub fn frame_name(shell: Shell, k: usize) -> String {
    format!("{shell}_{:04}", k + 1)
}

impl Builder<'_> {
    /// The light, as the KHR_lights_punctual extension declares it, and its node; the
    /// extensions the document uses.
    fn light_node(&mut self) -> json::Index<json::Node> {
        // The original's light was a point light without falloff: every surface got the same
        // intensity, from the direction of L. A glTF point light falls off with the square of
        // the distance (from 10000 away the planet would be lit 1e-8 as bright, and unevenly),
        // so a directional light along L -> origin matches the original better.
        use json::extensions::scene::khr_lights_punctual as klp;
        let light = klp::Light {
            color: [1.0, 1.0, 1.0],
            extensions: None,
            extras: None,
            intensity: LIGHT_INTENSITY,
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

    /// The ground's colour and normal maps: PNG images in the buffer, one sampler
    /// (trilinear, repeating around, clamped at the poles).
    fn textures(
        &mut self,
        t: &GroundTextures,
    ) -> (json::Index<json::Texture>, json::Index<json::Texture>) {
        use json::texture::{MagFilter, MinFilter, WrappingMode};
        let sampler = self.root.push(json::texture::Sampler {
            mag_filter: Some(Valid(MagFilter::Linear)),
            min_filter: Some(Valid(MinFilter::LinearMipmapLinear)),
            wrap_s: Valid(WrappingMode::Repeat),
            wrap_t: Valid(WrappingMode::ClampToEdge),
            name: None,
            extensions: None,
            extras: None,
        });
        let mut texture = |name: &str, png: Vec<u8>| {
            let view = self.view(Cow::Owned(png), None);
            let image = self.root.push(json::Image {
                buffer_view: Some(view),
                mime_type: Some(json::image::MimeType("image/png".into())),
                name: Some(name.into()),
                uri: None,
                extensions: None,
                extras: None,
            });
            self.root.push(json::Texture {
                name: Some(name.into()),
                sampler: Some(sampler),
                source: image,
                extensions: None,
                extras: None,
            })
        };
        (
            texture(super::TEXTURE_NAMES[0], t.color_png.clone()),
            texture(super::TEXTURE_NAMES[1], t.normal_png.clone()),
        )
    }

    /// The original's camera and its node.
    fn camera_node(&mut self) -> json::Index<json::Node> {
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

/// The planet as one binary glTF (`.glb`) file, as pieces to write in order (see
/// [`Bin`]). Fails when it would pass GLB's 4 GiB limit (its lengths are u32).
pub fn encode_glb<'a>(
    planet: &'a Planet,
    params: &Params,
    add: Additions<'_, 'a>,
) -> Result<GlbStream<'a>, ExportError> {
    let (root, bin) = document(planet, params, None, add);
    let mut json = json::serialize::to_vec(&root).expect("glTF JSON always serialises");
    // GLB: a 12-byte header, then chunks of (length, type, data), each 4-byte aligned;
    // JSON is padded with spaces, BIN with zeros (already, see `Bin`).
    while !json.len().is_multiple_of(4) {
        json.push(b' ');
    }
    let total = 12 + 8 + json.len() + 8 + bin.len;
    if total as u64 > u32::MAX as u64 {
        return Err(ExportError::Format(format!(
            "a .glb holds at most 4 GiB, and this planet needs {}; use --format gltf or obj, \
             or fewer segments",
            crate::memory::human_bytes(total as u64)
        )));
    }
    let mut head = Vec::with_capacity(20 + json.len() + 8);
    head.extend_from_slice(b"glTF");
    head.extend_from_slice(&2u32.to_le_bytes());
    head.extend_from_slice(&(total as u32).to_le_bytes());
    head.extend_from_slice(&(json.len() as u32).to_le_bytes());
    head.extend_from_slice(b"JSON");
    head.extend_from_slice(&json);
    head.extend_from_slice(&(bin.len as u32).to_le_bytes());
    head.extend_from_slice(b"BIN\0");
    Ok(GlbStream {
        head,
        pieces: bin.parts,
        frames: add.frames,
    })
}

impl GlbStream<'_> {
    /// The whole file in memory.
    pub fn to_vec(&self) -> Vec<u8> {
        let mut out = Vec::new();
        crate::atomic::Contents::write_to(self, &mut out).expect("writing to a Vec cannot fail");
        out
    }
}

/// [`encode_glb`] as one byte vector.
pub fn encode_glb_vec(planet: &Planet, params: &Params) -> Result<Vec<u8>, ExportError> {
    Ok(encode_glb(planet, params, Additions::default())?.to_vec())
}

/// The planet as a `.gltf` JSON text and its `.bin` buffer named `bin_name`.
pub fn encode_gltf<'a>(
    planet: &'a Planet,
    params: &Params,
    bin_name: &str,
    add: Additions<'_, 'a>,
) -> (Vec<u8>, GlbStream<'a>) {
    let (root, bin) = document(planet, params, Some(bin_name), add);
    let json = json::serialize::to_vec_pretty(&root).expect("glTF JSON always serialises");
    let bin = GlbStream {
        head: Vec::new(),
        pieces: bin.parts,
        frames: add.frames,
    };
    (json, bin)
}
