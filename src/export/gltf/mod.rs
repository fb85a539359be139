//! glTF 2.0 writer (`.glb`, or `.gltf` with a `.bin`), following the spec and the gltf
//! crate's export example: one buffer, one tightly packed bufferView per attribute, each
//! starting on a 4-byte boundary; POSITION with min/max; u16 indices where they fit
//! ([`IndexWidth`]).
//!
//! The scene: nodes and meshes `ground`, `water`, `clouds`, `atmosphere`, `sun`, the light
//! `light` (KHR_lights_punctual) and the camera `camera`, all as the original placed them.
//! The full parameter set is the asset's `extras.little_planet`.
//!
//! By concern: `buffer` (the bytes, the index rule), `builder` (views, accessors,
//! meshes), `material` (materials and textures, through the builder), `document` (the
//! scene, from both), `flipbook` (the animation).

mod buffer;
mod builder;
mod document;
mod flipbook;
mod material;

pub use buffer::IndexWidth;

use document::document;

use crate::animation::Frames;
use crate::bake::GroundTextures;
use crate::error::ExportError;
use crate::export::stream::Stream;
use crate::params::Params;
use crate::planet::Planet;
use gltf::json;

/// The glTF light's intensity, lux, for a family of clients (`--light`). The original's
/// diffuse term is `albedo * dot(n, l)`; a Lambertian surface under a sun of strength `E`
/// W/m² reflects `albedo * E / pi`, so the sun needs strength pi. The clients disagree on
/// what the file's number means (KhronosGroup/glTF-Blender-IO#2134), so one value cannot
/// serve both families:
/// - Blender's glTF importer (3.4 and 4.x, lighting mode "Standard") divides lux by 683
///   lm/W to get W/m²: it needs pi * 683 ([`Light::Blender`], the default);
/// - three.js (`GLTFLoader`), the Khronos glTF Sample Viewer, Babylon.js and the viewers
///   built on them take the number as it is, as physical lux, in a renderer whose white
///   Lambertian surface under intensity pi renders at `dot(n, l)`: they need pi
///   ([`Light::Viewer`]; with `blender` they show the planet 683 times too bright).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Light {
    /// pi x 683 lux: Blender's importer (a sun of strength pi).
    #[default]
    Blender,
    /// pi lux: three.js and the web's glTF viewers.
    Viewer,
}

crate::keyword::keyword_enum!(Light { Blender = "blender", Viewer = "viewer" });

impl Light {
    /// The intensity the file states, lux.
    pub fn intensity(self) -> f32 {
        match self {
            Light::Blender => LIGHT_INTENSITY,
            Light::Viewer => std::f32::consts::PI,
        }
    }
}

/// Blender's convention: pi * 683 lux, which its importer reads as a sun of strength pi.
pub const LIGHT_INTENSITY: f32 = std::f32::consts::PI * BLENDER_LUMENS_PER_WATT;

/// Blender's glTF importer's conversion of lux to W/m² (`PBR_WATTS_TO_LUMENS`).
pub const BLENDER_LUMENS_PER_WATT: f32 = 683.0;

/// What a document holds beyond the planet: baked textures, animation frames.
#[derive(Clone, Copy, Debug, Default)]
pub struct Additions<'t, 'f> {
    /// Copied into the buffer.
    pub textures: Option<&'t GroundTextures>,
    /// Borrowed by the buffer, as the planet's meshes are.
    pub frames: Option<&'f Frames>,
    /// The light's intensity for its clients.
    pub light: Light,
}

/// The binary glTF's file.
pub const GLB_FILE: &str = "planet.glb";
/// The glTF JSON's file, and its buffer's.
pub const GLTF_FILE: &str = "planet.gltf";
pub const BIN_FILE: &str = "planet.bin";

/// `--format glb`'s file.
pub(crate) fn glb_files<'a>(
    job: &super::Job<'_, 'a>,
) -> Result<Vec<super::EncodedFile<'a>>, ExportError> {
    let glb = encode_glb(job.planet, job.params, job.add)?;
    Ok(vec![super::EncodedFile::new(GLB_FILE, glb)])
}

/// `--format gltf`'s files: the JSON, and the buffer it names.
pub(crate) fn gltf_files<'a>(job: &super::Job<'_, 'a>) -> Vec<super::EncodedFile<'a>> {
    let (json, bin) = encode_gltf(job.planet, job.params, BIN_FILE, job.add);
    vec![
        super::EncodedFile::owned(GLTF_FILE, json),
        super::EncodedFile::new(BIN_FILE, bin),
    ]
}

/// The planet as one binary glTF (`.glb`) file: a stream that writes it piece by piece,
/// building animation frames as it goes. Fails when it would pass GLB's 4 GiB limit (its lengths are u32).
pub fn encode_glb<'a>(
    planet: &'a Planet,
    params: &Params,
    add: Additions<'_, 'a>,
) -> Result<Stream<'a>, ExportError> {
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
    Ok(Stream {
        head,
        pieces: bin.parts,
        frames: add.frames,
    })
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
) -> (Vec<u8>, Stream<'a>) {
    let (root, bin) = document(planet, params, Some(bin_name), add);
    let json = json::serialize::to_vec_pretty(&root).expect("glTF JSON always serialises");
    let bin = Stream {
        head: Vec::new(),
        pieces: bin.parts,
        frames: add.frames,
    };
    (json, bin)
}
