//! USD export (`--format usd`, `planet.usdc`): the planet as a USD layer for the studio
//! tools that read animated meshes as a cache (Blender's USD importer and its Mesh
//! Sequence Cache, Houdini, Omniverse). `scene` builds the layer ([`layer`]), `crate_file`
//! writes it in USD's binary format as a stream whose animation frames are built as they
//! are written.
//!
//! Written by a writer of our own rather than the `openusd` crate: its 0.6.0 (the last
//! release that builds with this toolchain; 0.7 wants rustc 1.96) writes a prim's
//! `primChildren` as a token array rather than the format's token vector, and Pixar's
//! library (usd-core 26.11) refuses every file it writes ("Invalid children found in
//! primChildren field"); it also holds every time sample of an animation in memory.

mod crate_file;
pub mod layer;
pub mod scene;

use crate::animation::Frames;
use crate::bake::GroundTextures;
use crate::export::stream::Stream;
use crate::params::Params;
use crate::planet::Planet;

/// The binary USD's file.
pub const FILE: &str = "planet.usdc";

/// `--format usd`'s file (the baked maps it names go beside it).
pub(crate) fn files<'a>(job: &super::Job<'_, 'a>) -> Vec<super::EncodedFile<'a>> {
    let usdc = encode_usdc(job.planet, job.params, job.add.frames, job.add.textures);
    vec![super::EncodedFile::new(FILE, usdc)]
}

/// The planet as one `.usdc`: a stream that writes it piece by piece, building animation
/// frames as it goes.
pub fn encode_usdc<'a>(
    planet: &'a Planet,
    params: &Params,
    frames: Option<&'a Frames>,
    textures: Option<&GroundTextures>,
) -> Stream<'a> {
    let (head, pieces) = crate_file::encode(scene::layer(planet, params, frames, textures));
    Stream {
        head,
        pieces,
        frames,
    }
}
