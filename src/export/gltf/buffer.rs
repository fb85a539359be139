//! The glTF binary buffer: pieces borrowed from the meshes where their bytes can be written
//! as they are, and the one rule for index widths. The `.glb` (or `.bin`) is written by
//! [`crate::export::stream::Stream`], which builds animation frames as it goes.

pub(crate) use crate::export::stream::{Attr, Piece, f32_bytes, flip_v};
use gltf::json::accessor::ComponentType;
use std::borrow::Cow;

/// The binary buffer as a list of pieces borrowed from the meshes where their bytes can
/// be written as they are (f32 arrays on little-endian machines), so an export copies the
/// mesh data once, into the file.
#[derive(Default)]
pub(crate) struct Bin<'a> {
    pub parts: Vec<Piece<'a>>,
    pub len: usize,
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
