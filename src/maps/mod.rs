//! Texture maps of the planet (`planet maps`, the bindings' `maps`, the add-on's "Bake
//! maps"): height, albedo, normals, roughness, water, clouds, emission and biomes, as an
//! equirectangular map or a cube map, each texel the 3D field at its centre's direction
//! through the kernels the meshes use (`shells::displace_ground`, `shells::sample_points`),
//! so that no seam or face edge shows and a texel at a vertex's direction holds that
//! vertex's values. MODEL.md, "Texture maps", states each layer.
//!
//! The maps are made in bands of rows ([`BAND_TEXELS`] texels), every layer of a band at
//! once, and written band by band ([`write()`]), so memory holds a band and the encoders'
//! state whatever the size. 16-bit heights are scaled to the map's own range, which a
//! first pass of the elevation alone finds; 16-bit depths to a bound of theirs.

mod encode;
mod sample;
pub mod zip;

pub use encode::{Encoder, Sample, Texels};
pub use sample::{cube_direction, equirect_direction};
pub(crate) use sample::{equirect_columns, equirect_points, ground_at, srgb8};

use crate::animation::Animation;
use crate::keyword::keyword_enum;
use crate::params::Params;
use crate::shells::Biome;
use crate::{ParamError, Shell};
use serde::Serialize;
use std::io;
use std::path::{Path, PathBuf};

/// How the maps unfold the sphere.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Layout {
    /// One 2:1 image, as the UV sphere's texture coordinates.
    Equirect,
    /// Six square faces.
    Cube,
}

keyword_enum!(Layout { Equirect = "equirect", Cube = "cube" });

/// What a map holds (MODEL.md, "Texture maps").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Layer {
    Height,
    Albedo,
    /// Object space.
    Normal,
    /// The UV sphere's tangent space.
    NormalTangent,
    Roughness,
    /// The water mask.
    Water,
    Depth,
    Clouds,
    Emission,
    Biome,
}

keyword_enum!(Layer {
    Height = "height",
    Albedo = "albedo",
    Normal = "normal",
    NormalTangent = "normal_tangent",
    Roughness = "roughness",
    Water = "water",
    Depth = "depth",
    Clouds = "clouds",
    Emission = "emission",
    Biome = "biome",
});

/// The cube map's faces in the order of OpenGL, KTX2 and glTF (`+X, -X, +Y, -Y, +Z, -Z`),
/// each oriented as OpenGL's cube map samples it, row 0 at `t = 0`: what three.js's
/// `CubeTextureLoader` reads as `px, nx, py, ny, pz, nz` (`tests/suite/web.rs`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Face {
    Px,
    Nx,
    Py,
    Ny,
    Pz,
    Nz,
}

keyword_enum!(Face { Px = "px", Nx = "nx", Py = "py", Ny = "ny", Pz = "pz", Nz = "nz" });

/// The smallest map (an equirectangular width, or a cube face).
pub const MIN_SIZE: u32 = 16;
/// The largest: an equirectangular width (the map is N x N/2), or a cube face's side.
pub const MAX_WIDTH: u32 = 65536;
pub const MAX_FACE: u32 = 32768;

/// Texels made per band: bounds the scratch memory (about 120 bytes a texel).
pub const BAND_TEXELS: usize = 1 << 18;

impl Layer {
    /// Samples a texel: 1 (grey) or 3 (RGB).
    pub fn channels(self) -> u32 {
        match self {
            Layer::Albedo | Layer::Normal | Layer::NormalTangent | Layer::Emission => 3,
            _ => 1,
        }
    }

    /// How the file holds a sample (`float`: heights and depths as 32-bit floats).
    pub fn sample(self, float: bool) -> Sample {
        match self {
            Layer::Height | Layer::Depth if float => Sample::F32,
            Layer::Height | Layer::Depth => Sample::U16,
            _ => Sample::U8,
        }
    }

    /// What the layer holds, for the sidecar and the help.
    pub fn meaning(self) -> &'static str {
        match self {
            Layer::Height => {
                "the ground's elevation above the radius 300 (a vertex's |position| - 300)"
            }
            Layer::Albedo => "the ground's colour, sRGB, as the original's fragment shader",
            Layer::Normal => "the ground's exact normal in object space (+Y north), (n + 1) / 2",
            Layer::NormalTangent => {
                "the ground's exact normal in the UV sphere's tangent space (T east, B north, \
                 N out; glTF's and Blender's convention), (n + 1) / 2"
            }
            Layer::Roughness => {
                "glTF metallic-roughness roughness: the water's where it covers the ground, \
                 else the ground's"
            }
            Layer::Water => "255 where the water shell lies above the ground, else 0",
            Layer::Depth => "the water's depth over the ground (0 on land)",
            Layer::Clouds => {
                "the cloud shell's coverage: 0.5 and above where its cut keeps it \
                 (f >= cloud_limit), anti-aliased over a texel"
            }
            Layer::Emission => "the night lights' emission, sRGB, of strength night_lights",
            Layer::Biome => "the biome's id (see biomes)",
        }
    }

    /// What `params` needs for this map, where it has none.
    fn missing(self, params: &Params, layout: Layout) -> Option<&'static str> {
        let shells = params.shells();
        match self {
            Layer::NormalTangent if layout == Layout::Cube => Some(
                "the equirectangular layout: a tangent-space normal map is the UV sphere's \
                 (use --layout equirect)",
            ),
            Layer::Water | Layer::Depth if !shells.has(Shell::Water) => {
                Some("a planet with water: its water is off (water = off, or surface = gas)")
            }
            Layer::Clouds if !shells.has(Shell::Clouds) => {
                Some("a planet with clouds: its clouds are off (clouds = off)")
            }
            Layer::Emission if !params.has_night_lights() => Some(
                "a planet with night lights: they are off (set night_lights above 0, on a \
                 rocky world)",
            ),
            _ => None,
        }
    }
}

/// What `planet maps` makes: the layout, its size, the layers, the height's encoding and
/// the clouds' frames.
#[derive(Clone, Debug, PartialEq)]
pub struct MapSpec {
    pub layout: Layout,
    /// The equirectangular map's width (its height is half), or a cube face's side.
    pub size: u32,
    /// The layers, in [`Layer::ALL`]'s order.
    pub layers: Vec<Layer>,
    /// Heights and depths as 32-bit float TIFFs, instead of 16-bit PNGs.
    pub float: bool,
    /// With an animation, the clouds once per frame.
    pub animation: Option<Animation>,
}

impl MapSpec {
    /// The spec of `layers` (`None`: every layer `params` has), checked: the size, and
    /// each layer named against what `params` has.
    pub fn new(
        params: &Params,
        layout: Layout,
        size: u32,
        layers: Option<&[Layer]>,
        float: bool,
    ) -> Result<MapSpec, ParamError> {
        let (key, max) = match layout {
            Layout::Equirect => ("size", MAX_WIDTH),
            Layout::Cube => ("size", MAX_FACE),
        };
        let even = layout == Layout::Cube || size.is_multiple_of(2);
        if !(MIN_SIZE..=max).contains(&size) || !even {
            let what = match layout {
                Layout::Equirect => "an even width from {MIN} to {MAX} (the map is N x N/2)",
                Layout::Cube => "a face size from {MIN} to {MAX}",
            };
            let what = what
                .replace("{MIN}", &MIN_SIZE.to_string())
                .replace("{MAX}", &max.to_string());
            return Err(ParamError::invalid(key, size, what));
        }
        let chosen: Vec<Layer> = match layers {
            None => Layer::ALL
                .into_iter()
                .filter(|l| l.missing(params, layout).is_none())
                .collect(),
            Some(names) => {
                for l in names {
                    if let Some(why) = l.missing(params, layout) {
                        return Err(ParamError::invalid("layers", l, why));
                    }
                }
                Layer::ALL
                    .into_iter()
                    .filter(|l| names.contains(l))
                    .collect()
            }
        };
        if chosen.is_empty() {
            return Err(ParamError::invalid(
                "layers",
                "",
                format!("at least one of {}", Layer::NAMES.join(", ")),
            ));
        }
        let spec = MapSpec {
            layout,
            size,
            layers: chosen,
            float,
            animation: None,
        };
        if float
            && spec.image_size().0 as u64 * spec.image_size().1 as u64 * 4 > encode::MAX_TIFF_BYTES
        {
            return Err(ParamError::invalid(
                key,
                size,
                "at most 4 GiB a float TIFF: a smaller size, or 16-bit PNGs (no --float32)",
            ));
        }
        Ok(spec)
    }

    /// One image's width and height.
    pub fn image_size(&self) -> (u32, u32) {
        match self.layout {
            Layout::Equirect => (self.size, self.size / 2),
            Layout::Cube => (self.size, self.size),
        }
    }

    /// The faces: the cube's six, or the one equirectangular image (`None`).
    pub fn faces(&self) -> Vec<Option<Face>> {
        match self.layout {
            Layout::Equirect => vec![None],
            Layout::Cube => Face::ALL.into_iter().map(Some).collect(),
        }
    }

    /// Every image, in the order they are made and listed.
    pub fn images(&self) -> Vec<Image> {
        let frames: Vec<Option<usize>> = match self.animation {
            Some(a) => (0..a.frame_count()).map(Some).collect(),
            None => vec![None],
        };
        let mut out = Vec::new();
        for face in self.faces() {
            for &layer in &self.layers {
                let frames = if layer == Layer::Clouds {
                    &frames[..]
                } else {
                    &[None][..]
                };
                for &frame in frames {
                    out.push(Image {
                        layer,
                        face,
                        frame,
                        sample: layer.sample(self.float),
                    });
                }
            }
        }
        out
    }

    /// The bytes of every image, uncompressed (an upper bound of the files').
    pub fn raw_bytes(&self) -> u64 {
        let (w, h) = self.image_size();
        self.images()
            .iter()
            .map(|i| w as u64 * h as u64 * i.layer.channels() as u64 * i.sample.bits() as u64 / 8)
            .sum()
    }
}

/// One image of the maps: a layer, on a face of the cube, at a frame of the clouds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Image {
    pub layer: Layer,
    pub face: Option<Face>,
    /// The frame, from 0 (the file's number is one more), for the clouds of an animation.
    pub frame: Option<usize>,
    pub sample: Sample,
}

impl Image {
    /// The file's name: `height.png`, `albedo_px.png`, `clouds_0001.png`, `height.tif`.
    pub fn file_name(&self) -> String {
        let mut name = self.layer.name().to_string();
        if let Some(f) = self.face {
            name.push('_');
            name.push_str(f.name());
        }
        if let Some(k) = self.frame {
            name.push_str(&format!("_{:04}", k + 1));
        }
        format!("{name}.{}", self.sample.extension())
    }
}

/// How a 16-bit or float sample decodes to planet units: `offset + scale * v`, with `v`
/// the sample over 65535 for 16 bits, the float itself for 32 (scale 1, offset 0).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Scale {
    pub scale: f32,
    pub offset: f32,
}

/// The map's decoding of heights and depths, and the range its first pass found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ranges {
    pub height: Scale,
    pub depth: Scale,
}

/// One map's file, as the sidecar lists it.
#[derive(Clone, Debug, Serialize)]
pub struct FileEntry {
    pub file: String,
    pub layer: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub face: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frame: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time: Option<f32>,
    pub width: u32,
    pub height: u32,
    pub channels: u32,
    pub bits: u32,
    pub color_space: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub scale: Option<f32>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub offset: Option<f32>,
    /// How a sample `v` becomes planet units, for heights and depths.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub decode: Option<&'static str>,
    pub meaning: &'static str,
}

#[derive(Clone, Debug, Serialize)]
struct BiomeEntry {
    id: u8,
    name: &'static str,
}

/// `maps.json`: what each file holds, and the parameters (`planet.toml`'s text).
#[derive(Clone, Debug, Serialize)]
pub struct Sidecar {
    pub generator: String,
    pub layout: &'static str,
    pub convention: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub faces: Option<Vec<&'static str>>,
    pub files: Vec<FileEntry>,
    biomes: Vec<BiomeEntry>,
    pub params: String,
}

impl Sidecar {
    pub fn json(&self) -> String {
        serde_json::to_string_pretty(self).expect("the sidecar serialises") + "\n"
    }
}

const EQUIRECT: &str = "equirectangular, 2:1: texel (x, y)'s centre is u = (x + 0.5) / W, \
    t = 1 - (y + 0.5) / H, direction (-cos(2 pi u) sin(pi (1 - t)), cos(pi (1 - t)), \
    sin(2 pi u) sin(pi (1 - t))): row 0 north (+Y), u as the exported UV sphere's";
const CUBE: &str = "cube, OpenGL / KTX2 / glTF faces +X, -X, +Y, -Y, +Z, -Z (px ... nz), \
    each as OpenGL samples it with row 0 at t = 0: texel (x, y) of a face of side S is \
    s = (x + 0.5) / S, t = (y + 0.5) / S, and face px's direction (1, 1 - 2t, 1 - 2s), nx's \
    (-1, 1 - 2t, 2s - 1), py's (2s - 1, 1, 2t - 1), ny's (2s - 1, -1, 1 - 2t), pz's \
    (2s - 1, 1 - 2t, 1), nz's (1 - 2s, 1 - 2t, -1), normalised";

/// The sidecar of `spec` for `params` with `ranges`.
pub fn sidecar(params: &Params, spec: &MapSpec, ranges: &Ranges) -> Sidecar {
    let (width, height) = spec.image_size();
    let files = spec
        .images()
        .iter()
        .map(|img| {
            let scale = match img.layer {
                Layer::Height => Some(ranges.height),
                Layer::Depth => Some(ranges.depth),
                _ => None,
            };
            FileEntry {
                file: img.file_name(),
                layer: img.layer.name(),
                face: img.face.map(Face::name),
                frame: img.frame.map(|k| k + 1),
                time: img
                    .frame
                    .zip(spec.animation)
                    .map(|(k, a)| a.frame_params(params, k).time),
                width,
                height,
                channels: img.layer.channels(),
                bits: img.sample.bits(),
                color_space: match img.layer {
                    Layer::Albedo | Layer::Emission => "srgb",
                    _ => "linear",
                },
                scale: scale.map(|s| s.scale),
                offset: scale.map(|s| s.offset),
                decode: scale.map(|_| match img.sample {
                    Sample::U16 => "offset + scale * v / 65535",
                    _ => "offset + scale * v",
                }),
                meaning: img.layer.meaning(),
            }
        })
        .collect();
    Sidecar {
        generator: format!("little-planet {}", env!("CARGO_PKG_VERSION")),
        layout: spec.layout.name(),
        convention: match spec.layout {
            Layout::Equirect => EQUIRECT,
            Layout::Cube => CUBE,
        },
        faces: (spec.layout == Layout::Cube).then(|| Face::NAMES.to_vec()),
        files,
        biomes: Biome::ALL
            .iter()
            .map(|&b| BiomeEntry {
                id: b as u8,
                name: b.name(),
            })
            .collect(),
        params: params.to_toml_string(),
    }
}

/// Makes every image of `spec` band by band: `out(image, texels)` gets each image's rows
/// in order (the images of [`MapSpec::images`], by index). Returns the ranges the
/// sidecar names.
pub fn bake<E: Send>(
    params: &Params,
    spec: &MapSpec,
    mut out: impl FnMut(&[(usize, Texels)]) -> Result<(), E> + Send,
) -> Result<Ranges, E> {
    let ctx = sample::Context::new(params, spec);
    let ranges = ctx.ranges();
    let images = spec.images();
    let work: Vec<(Option<Face>, std::ops::Range<u32>)> = spec
        .faces()
        .into_iter()
        .flat_map(|f| ctx.bands().into_iter().map(move |r| (f, r)))
        .collect();
    let make = |k: usize| -> Vec<(usize, Texels)> {
        let (face, rows) = work[k].clone();
        let mut band = ctx.band(face, rows, &ranges);
        (0..images.len())
            .filter(|&i| images[i].face == face)
            .map(|i| (i, band.take(&images[i])))
            .collect()
    };
    // Band k is written while band k + 1 is made.
    let mut ready = make(0);
    for k in 1..=work.len() {
        let (written, next) = rayon::join(|| out(&ready), || (k < work.len()).then(|| make(k)));
        written?;
        match next {
            Some(n) => ready = n,
            None => break,
        }
    }
    Ok(ranges)
}

/// Every image of `spec` whole, in memory (the bindings' `maps`), and the sidecar.
pub fn bake_all(params: &Params, spec: &MapSpec) -> (Vec<(Image, Texels)>, Sidecar) {
    let images = spec.images();
    let mut all: Vec<Option<Texels>> = vec![None; images.len()];
    let ranges = bake::<std::convert::Infallible>(params, spec, |band| {
        for (i, t) in band {
            match &mut all[*i] {
                Some(a) => a.extend(t.clone()),
                slot => *slot = Some(t.clone()),
            }
        }
        Ok(())
    })
    .unwrap_or_else(|e| match e {});
    let side = sidecar(params, spec, &ranges);
    let maps = images
        .into_iter()
        .zip(all)
        .map(|(i, t)| (i, t.expect("every image has rows")))
        .collect();
    (maps, side)
}

/// Every file of the maps of `spec`, in the order of [`MapSpec::images`], then `maps.json`
/// and `planet.toml`, written into `outs` (one writer each) band by band.
fn stream<W: io::Write + Send>(
    params: &Params,
    spec: &MapSpec,
    outs: &mut [W],
) -> Result<(), (usize, io::Error)> {
    let images = spec.images();
    let (w, h) = spec.image_size();
    let (maps, rest) = outs.split_at_mut(images.len());
    let mut encoders = Vec::with_capacity(maps.len());
    for (k, (wr, img)) in maps.iter_mut().zip(&images).enumerate() {
        let enc = Encoder::new(wr, w, h, img.layer.channels(), img.sample);
        encoders.push(enc.map_err(|e| (k, e))?);
    }
    let ranges = bake(params, spec, |band| {
        use rayon::prelude::*;
        let mut slots: Vec<Option<&mut Encoder<_>>> = encoders.iter_mut().map(Some).collect();
        let jobs: Vec<(usize, &mut Encoder<_>, &Texels)> = band
            .iter()
            .map(|(i, t)| (*i, slots[*i].take().expect("one band an image"), t))
            .collect();
        jobs.into_par_iter()
            .try_for_each(|(i, enc, t)| enc.write(t).map_err(|e| (i, e)))
    })?;
    for (k, enc) in encoders.into_iter().enumerate() {
        enc.finish().map_err(|e| (k, e))?;
    }
    let n = images.len();
    let side = sidecar(params, spec, &ranges).json();
    rest[0].write_all(side.as_bytes()).map_err(|e| (n, e))?;
    rest[1]
        .write_all(params.to_toml_string().as_bytes())
        .map_err(|e| (n + 1, e))
}

/// The names of the files of `spec`: its images', then `maps.json` and `planet.toml`.
pub fn file_names(spec: &MapSpec) -> Vec<String> {
    let mut names: Vec<String> = spec.images().iter().map(Image::file_name).collect();
    names.extend(["maps.json".into(), "planet.toml".into()]);
    names
}

/// Writes the maps of `spec` into `dir`, with `maps.json` and `planet.toml`, all or none
/// (`atomic::write_streamed`); the paths written.
pub fn write(
    params: &Params,
    spec: &MapSpec,
    dir: &Path,
) -> Result<Vec<PathBuf>, crate::error::ExportError> {
    let paths: Vec<PathBuf> = file_names(spec).iter().map(|n| dir.join(n)).collect();
    crate::atomic::write_streamed(&paths, |writers| stream(params, spec, writers))?;
    Ok(paths)
}

/// The files [`write()`] writes, by name, as bytes (the page's download).
pub fn encode_files(params: &Params, spec: &MapSpec) -> io::Result<Vec<(String, Vec<u8>)>> {
    let names = file_names(spec);
    let mut outs: Vec<Vec<u8>> = vec![Vec::new(); names.len()];
    stream(params, spec, &mut outs).map_err(|(_, e)| e)?;
    Ok(names.into_iter().zip(outs).collect())
}

/// Bytes a bake holds at peak besides its output: a band's shells and layers (about 160
/// bytes a texel), and each image's file buffer and compressor (about 2 MiB).
pub fn estimate_bytes(spec: &MapSpec) -> u64 {
    let (w, _) = spec.image_size();
    let band = (BAND_TEXELS as u64).max(w as u64) * 160;
    band + spec.images().len() as u64 * (2 << 20)
}

/// Fails when a bake of `spec` would not fit in the memory available now (as
/// `memory::check` for meshes): in bands (`planet maps`), only the clouds' frames of an
/// animation grow it; `whole` (the bindings' `maps`), every image is held too.
pub fn check_memory(spec: &MapSpec, whole: bool) -> Result<(), ParamError> {
    let Some(available) = crate::memory::available_bytes() else {
        return Ok(());
    };
    let need = estimate_bytes(spec) + if whole { spec.raw_bytes() } else { 0 };
    if need <= available {
        return Ok(());
    }
    let sizes = format!(
        "{} needed, {} available",
        crate::memory::human_bytes(need),
        crate::memory::human_bytes(available)
    );
    Err(if whole {
        ParamError::invalid(
            "size",
            spec.size,
            format!(
                "maps that fit in the memory available ({sizes}): a smaller size, fewer \
                 layers, or `planet maps`, which writes them in bands"
            ),
        )
    } else {
        ParamError::invalid(
            "images",
            spec.images().len(),
            format!(
                "as many images as fit in the memory available ({sizes}): fewer frames (a \
                 shorter --animate or a lower --fps), or the clouds apart (--layers)"
            ),
        )
    })
}
