//! A file written piece by piece: bytes borrowed from the meshes where they can be written
//! as they are, and the attributes of animation frames, built as they are written, in
//! parallel batches, so that an export holds a batch of frames in memory, not the whole
//! animation. The `.glb` / `.bin` ([`crate::export::gltf`]) and the `.usdc`
//! ([`crate::export::usd`]) are such streams.

use crate::animation::Frames;
use crate::export::gltf::IndexWidth;
use crate::mesh::Mesh;
use crate::shell::Shell;
use std::borrow::Cow;

/// A piece of the buffer: bytes, or an attribute of an animation frame, made when it is
/// written ([`Stream`]).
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
    /// USD's `(s, t)`: the texture coordinates as the mesh holds them.
    St,
    /// The linear vertex colours (a gas giant's ground).
    Colors,
    /// In the width [`IndexWidth::for_vertices`] chose.
    Indices(IndexWidth),
    /// USD's `faceVertexCounts`: 3 per triangle, as i32.
    FaceCounts,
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
        Attr::St => {
            let uv = mesh.texcoords.as_ref().map_or(&[][..], |t| &t[..]);
            f32_bytes(uv).into_owned()
        }
        Attr::Colors => f32_bytes(mesh.colors.as_deref().unwrap_or(&[])).into_owned(),
        Attr::Indices(width) => width.bytes(&mesh.indices).into_owned(),
        Attr::FaceCounts => std::iter::repeat_n(3i32.to_le_bytes(), mesh.triangle_count())
            .flatten()
            .collect(),
    }
}

/// Texture coordinates as glTF has them: its v runs down the image, v = 1 - t, so that
/// row 0 of an equirectangular map (the baked ones) is the north pole.
pub fn flip_v(uv: &[[f32; 2]]) -> Vec<[f32; 2]> {
    uv.iter().map(|&[u, t]| [u, 1.0 - t]).collect()
}

/// A file as a head and pieces (a `.glb` or `.bin`, a `.usdc`). Frames' pieces are built
/// as they are written, in parallel batches of a few frames per core, so memory holds a
/// batch of frames, not the animation.
pub struct Stream<'a> {
    pub head: Vec<u8>,
    pub pieces: Vec<Piece<'a>>,
    pub frames: Option<&'a Frames>,
}

impl crate::atomic::Contents for Stream<'_> {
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

impl Stream<'_> {
    /// The whole file in memory.
    pub fn to_vec(&self) -> Vec<u8> {
        let mut out = Vec::new();
        crate::atomic::Contents::write_to(self, &mut out).expect("writing to a Vec cannot fail");
        out
    }
}
