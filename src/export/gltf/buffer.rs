//! The glTF binary buffer: pieces borrowed from the meshes where their bytes can be written
//! as they are, the one rule for index widths, and the stream that writes a `.glb` (or a
//! `.bin`) building animation frames as it goes.

use crate::animation::Frames;
use crate::mesh::Mesh;
use crate::shell::Shell;
use gltf::json::accessor::ComponentType;
use std::borrow::Cow;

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
    /// In the width [`IndexWidth::for_vertices`] chose.
    Indices(IndexWidth),
}

impl<'a> Bin<'a> {
    pub(super) fn push(&mut self, bytes: Cow<'a, [u8]>) -> usize {
        let len = bytes.len();
        self.push_piece(Piece::Bytes(bytes), len)
    }

    pub(super) fn push_piece(&mut self, piece: Piece<'a>, len: usize) -> usize {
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

/// The width of a mesh's indices. The one rule: u16 where every index fits below
/// u16::MAX (the spec reserves the maximum value for primitive restart), else u32.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IndexWidth {
    U16,
    U32,
}

impl IndexWidth {
    /// The width for the indices of a mesh of `vertices` vertices.
    pub fn for_vertices(vertices: usize) -> IndexWidth {
        if vertices < u16::MAX as usize {
            IndexWidth::U16
        } else {
            IndexWidth::U32
        }
    }

    /// Bytes per index.
    pub fn size(self) -> usize {
        match self {
            IndexWidth::U16 => 2,
            IndexWidth::U32 => 4,
        }
    }

    /// The accessor's component type.
    pub fn component(self) -> ComponentType {
        match self {
            IndexWidth::U16 => ComponentType::U16,
            IndexWidth::U32 => ComponentType::U32,
        }
    }

    /// `indices` as little-endian bytes of this width: borrowed where they can be.
    pub fn bytes(self, indices: &[u32]) -> Cow<'_, [u8]> {
        match self {
            IndexWidth::U16 => Cow::Owned(
                indices
                    .iter()
                    .flat_map(|&i| (i as u16).to_le_bytes())
                    .collect(),
            ),
            IndexWidth::U32 if cfg!(target_endian = "little") => {
                Cow::Borrowed(bytemuck::cast_slice(indices))
            }
            IndexWidth::U32 => Cow::Owned(indices.iter().flat_map(|&i| i.to_le_bytes()).collect()),
        }
    }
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

/// The bytes of `attr` of `mesh`.
fn attr_bytes(mesh: &Mesh, attr: Attr) -> Vec<u8> {
    match attr {
        Attr::Positions => f32_bytes(&mesh.positions).into_owned(),
        Attr::Normals => f32_bytes(&mesh.normals).into_owned(),
        Attr::Texcoords => {
            let uv = mesh.texcoords.as_ref().map_or(&[][..], |t| &t[..]);
            f32_bytes(&flip_v(uv)).into_owned()
        }
        Attr::Indices(width) => width.bytes(&mesh.indices).into_owned(),
    }
}

/// Texture coordinates as glTF has them: its v runs down the image, v = 1 - t, so that
/// row 0 of an equirectangular map (the baked ones) is the north pole.
pub fn flip_v(uv: &[[f32; 2]]) -> Vec<[f32; 2]> {
    uv.iter().map(|&[u, t]| [u, 1.0 - t]).collect()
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

impl GlbStream<'_> {
    /// The whole file in memory.
    pub fn to_vec(&self) -> Vec<u8> {
        let mut out = Vec::new();
        crate::atomic::Contents::write_to(self, &mut out).expect("writing to a Vec cannot fail");
        out
    }
}
