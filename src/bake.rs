//! Baked textures of the ground (`--texture N`): its colour per texel, as the original's
//! fragment shader computed it per pixel, and a tangent-space normal map of the exact
//! surface, so that a coarse mesh shades like the exact one.
//!
//! The map is N x N/2 texels over the UV sphere's texture coordinates (equirectangular:
//! row 0 is the north pole, `u` runs as the sphere's columns). Each texel is the point of
//! the sphere at its centre's `(u, t)`, displaced as the mesh's vertices are
//! (`shells::displace`, the same SIMD path): its colour is `GroundField::color_srgb` there
//! and its normal the exact one. The normal map stores that exact normal in the tangent basis a
//! renderer rebuilds from the mesh: the interpolated vertex normal `N`, the interpolated
//! MikkTSpace tangent `T` (M. Mikkelsen, "Simulation of wrinkled surfaces revisited", 2008;
//! the `mikktspace` crate, a port of the reference code Blender and glTF viewers use) and
//! `B = w cross(N, T)`, decoded as `normalize(x T + y B + z N)` (glTF's convention, and
//! Blender's Normal Map node). The exporters write the tangents too (glTF TANGENT), so a
//! viewer need not recompute them.
//!
//! The texels are sampled as `planet maps` samples them (`maps::ground_at`, the same
//! directions and 8-bit encodings): `planet maps` makes these maps and more without a mesh.
//!
//! Only the ground is baked: the water and clouds change every frame (a baked normal map
//! would hold one frame), and the clouds' cut mesh has no texture coordinates.

use crate::color::srgb_to_linear3;
use crate::maps::srgb8;
use crate::mesh::Mesh;
use crate::params::Params;
use crate::shells::GroundField;
use crate::shells::lights::NightLights;
use crate::sphere::{BaseSphere, uv_cell_triangles};
use glam::{Mat3, Vec3};
use rayon::prelude::*;
use std::f64::consts::PI;

/// The smallest and largest `--texture N` (the map is N x N/2; N even).
pub const MIN_TEXTURE: u32 = 16;
pub const MAX_TEXTURE: u32 = 16384;

/// Texels displaced per band: bounds the scratch memory (about 60 bytes a texel).
const BAND_TEXELS: usize = 1 << 18;

/// The ground's baked maps, `width` x `height` texels, row 0 north.
#[derive(Clone, Debug, PartialEq)]
pub struct GroundTextures {
    pub width: u32,
    pub height: u32,
    /// RGB8, sRGB display values (glTF baseColorTexture, OBJ map_Kd).
    pub color: Vec<u8>,
    /// RGB8 tangent-space normals, `(v + 1) / 2` per component (glTF normalTexture).
    pub normal: Vec<u8>,
    /// The mesh's MikkTSpace tangents, xyz and the handedness w (glTF TANGENT).
    pub tangents: Vec<[f32; 4]>,
    /// `color` and `normal` as PNG files, encoded once for every format.
    pub color_png: Vec<u8>,
    pub normal_png: Vec<u8>,
    /// The night lights' emission (`shells::lights`), where they are on: RGB8 sRGB display
    /// values of their colour times their weight, as a PNG (glTF emissiveTexture, whose
    /// strength is `night_lights`).
    pub emissive_png: Option<Vec<u8>>,
}

/// The unit direction of the UV sphere at texture coordinate `(u, t)` (`sphere::uv_sphere`'s
/// formula, between its vertices).
pub fn uv_direction(u: f64, t: f64) -> [f32; 3] {
    let (sin_p, cos_p) = (u * 2.0 * PI).sin_cos();
    let (sin_t, cos_t) = ((1.0 - t) * PI).sin_cos();
    [
        (-cos_p * sin_t) as f32,
        cos_t as f32,
        (sin_p * sin_t) as f32,
    ]
}

/// The texture coordinate `(u, t)` of texel `(x, y)`'s centre in a `width` x `height` map.
pub fn texel_uv(x: u32, y: u32, width: u32, height: u32) -> (f64, f64) {
    (
        (x as f64 + 0.5) / width as f64,
        1.0 - (y as f64 + 0.5) / height as f64,
    )
}

struct TangentInput<'a> {
    mesh: &'a Mesh,
    uv: &'a [[f32; 2]],
    out: Vec<[f32; 4]>,
}

impl mikktspace::Geometry for TangentInput<'_> {
    fn num_faces(&self) -> usize {
        self.mesh.indices.len() / 3
    }
    fn num_vertices_of_face(&self, _face: usize) -> usize {
        3
    }
    fn position(&self, face: usize, vert: usize) -> [f32; 3] {
        self.mesh.positions[self.mesh.indices[face * 3 + vert] as usize]
    }
    fn normal(&self, face: usize, vert: usize) -> [f32; 3] {
        self.mesh.normals[self.mesh.indices[face * 3 + vert] as usize]
    }
    fn tex_coord(&self, face: usize, vert: usize) -> [f32; 2] {
        self.uv[self.mesh.indices[face * 3 + vert] as usize]
    }
    fn set_tangent_encoded(&mut self, tangent: [f32; 4], face: usize, vert: usize) {
        self.out[self.mesh.indices[face * 3 + vert] as usize] = tangent;
    }
}

/// The MikkTSpace tangents of `mesh` over its texture coordinates `(u, t)` (Blender's
/// UVs: `t` up), one per vertex: xyz unit, w = +-1 (`B = w cross(N, T)` points to +t).
/// Vertices no triangle uses get (1, 0, 0, 1).
pub fn tangents(mesh: &Mesh) -> Vec<[f32; 4]> {
    let uv = mesh
        .texcoords
        .as_ref()
        .expect("tangents need texture coordinates");
    let mut input = TangentInput {
        mesh,
        uv,
        out: vec![[1.0, 0.0, 0.0, 1.0]; mesh.vertex_count()],
    };
    mikktspace::generate_tangents(&mut input);
    input.out
}

/// The barycentric weights of `p` in the triangle `a b c` (2D), unclamped.
fn barycentric(p: [f64; 2], a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> [f64; 3] {
    let (v0, v1, v2) = (
        [b[0] - a[0], b[1] - a[1]],
        [c[0] - a[0], c[1] - a[1]],
        [p[0] - a[0], p[1] - a[1]],
    );
    let den = v0[0] * v1[1] - v1[0] * v0[1];
    let s = (v2[0] * v1[1] - v1[0] * v2[1]) / den;
    let t = (v0[0] * v2[1] - v2[0] * v0[1]) / den;
    [1.0 - s - t, s, t]
}

/// The tangent basis `(T, B, N)` a renderer interpolates at texture coordinate `(u, t)`
/// of the UV-sphere ground `mesh` (`segments` x `segments`) with `tangents`.
pub fn tangent_basis_at(mesh: &Mesh, tangents: &[[f32; 4]], segments: u32, u: f64, t: f64) -> Mat3 {
    let uv = mesh.texcoords.as_ref().expect("a UV sphere mesh");
    let n = segments;
    let gx = (u * n as f64).clamp(0.0, n as f64 - 1e-9);
    let gy = ((1.0 - t) * n as f64).clamp(0.0, n as f64 - 1e-9);
    let (column, row) = (gx as u32, gy as u32);
    let p = [u, t];
    let corner = |i: u32| {
        let c = uv[i as usize];
        [c[0] as f64, c[1] as f64]
    };
    // The cell's triangle that holds the point, or comes nearest (texels outside every
    // triangle, at the pole rows' corners, take the nearest point's basis).
    let (_, v, w) = uv_cell_triangles(n, n, row, column)
        .into_iter()
        .flatten()
        .map(|tri| {
            let v = [0, 1, 2].map(|k| mesh.indices[(tri * 3 + k) as usize]);
            let w = barycentric(p, corner(v[0]), corner(v[1]), corner(v[2]));
            (w[0].min(w[1]).min(w[2]), v, w)
        })
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .expect("every cell has a triangle");
    let w = w.map(|x| x.max(0.0));
    let sum: f64 = w.iter().sum();
    let w = w.map(|x| x / sum);
    let mut nrm = Vec3::ZERO;
    let mut tan = Vec3::ZERO;
    for k in 0..3 {
        let i = v[k] as usize;
        nrm += Vec3::from(mesh.normals[i]) * w[k] as f32;
        let tg = tangents[i];
        tan += Vec3::new(tg[0], tg[1], tg[2]) * w[k] as f32;
    }
    let sign = tangents[v[0] as usize][3];
    let bit = nrm.cross(tan) * sign;
    Mat3::from_cols(tan, bit, nrm)
}

/// The tangent-space vector that `basis` decodes to the unit normal `n`:
/// `normalize(basis^-1 n)`.
pub fn encode_normal(basis: Mat3, n: Vec3) -> Vec3 {
    (basis.inverse() * n).normalize_or(Vec3::Z)
}

/// What a renderer shades with: `normalize(x T + y B + z N)` of the 8-bit texel.
pub fn decode_normal(basis: Mat3, texel: [u8; 3]) -> Vec3 {
    let v = Vec3::from(texel.map(|c| c as f32 / 255.0 * 2.0 - 1.0));
    (basis * v).normalize_or(basis.z_axis)
}

fn to_u8(v: f32) -> u8 {
    (v.clamp(0.0, 1.0) * 255.0).round() as u8
}

/// Bakes the ground's maps, `width` x `width / 2`, for the UV-sphere `ground` mesh of
/// `params` (smooth normals). `width` must be checked first ([`check_texture`]).
pub fn bake_ground(params: &Params, ground: &Mesh, width: u32) -> GroundTextures {
    let height = width / 2;
    let field = GroundField::new(params);
    let tangents = tangents(ground);
    // The bands' normals are the untilted planet's, the mesh's basis the tilted one's.
    let tilt = crate::shells::Tilt::of(params);
    let texels = width as usize * height as usize;
    let mut color = vec![0u8; texels * 3];
    let mut normal = vec![0u8; texels * 3];
    let lights = NightLights::of(params);
    let mut emissive = vec![0u8; if lights.is_some() { texels * 3 } else { 0 }];
    let rows_per_band = (BAND_TEXELS / width as usize).max(1);
    let columns = crate::maps::equirect_columns(width);
    for y0 in (0..height).step_by(rows_per_band) {
        let y1 = (y0 + rows_per_band as u32).min(height);
        let (band, mesh) = texel_band(params, &field, &columns, y0..y1);
        let start = y0 as usize * width as usize * 3;
        let end = y1 as usize * width as usize * 3;
        let colors = mesh.colors.as_ref().expect("the ground has colours");
        if let Some(l) = &lights {
            emission(l, &field, &band, &mesh, &mut emissive[start..end]);
        }
        color[start..end]
            .par_chunks_mut(3)
            .zip(normal[start..end].par_chunks_mut(3))
            .enumerate()
            .for_each(|(i, (c, nm))| {
                let lin = colors[i];
                c.copy_from_slice(&lin.map(srgb8));
                let w = width as usize;
                let (u, t) = texel_uv((i % w) as u32, y0 + (i / w) as u32, width, height);
                let basis = tangent_basis_at(ground, &tangents, params.segments, u, t);
                let n = mesh.normals[i];
                let ts = encode_normal(basis, Vec3::from(tilt.map_or(n, |t| t.apply(n))));
                nm.copy_from_slice(&ts.to_array().map(|v| to_u8(v * 0.5 + 0.5)));
            });
    }
    let ((color_png, normal_png), emissive_png) = rayon::join(
        || {
            rayon::join(
                || encode_png_rgb(width, height, &color),
                || encode_png_rgb(width, height, &normal),
            )
        },
        || {
            lights
                .is_some()
                .then(|| encode_png_rgb(width, height, &emissive))
        },
    );
    GroundTextures {
        width,
        height,
        color,
        normal,
        tangents,
        color_png,
        normal_png,
        emissive_png,
    }
}

/// The texels of rows `rows` of a `width` x `width / 2` map (`columns`:
/// `maps::equirect_columns(width)`), and the ground displaced at their points (untilted),
/// as the mesh's vertices are: `planet maps`' own sampling.
fn texel_band(
    params: &Params,
    field: &GroundField,
    columns: &[(f64, f64)],
    rows: std::ops::Range<u32>,
) -> (BaseSphere, Mesh) {
    let band = crate::maps::equirect_points(columns, rows, columns.len() as u32 / 2);
    let gas = crate::shells::gas::GasGiant::of(params);
    let mesh = crate::maps::ground_at(field, gas.as_ref(), &band);
    (band, mesh)
}

/// The night lights' emission at the texels of `band` (`ground`, their ground points,
/// untilted): RGB8 display values of their linear colour times the weight.
fn emission(
    lights: &NightLights,
    field: &GroundField,
    band: &BaseSphere,
    ground: &Mesh,
    out: &mut [u8],
) {
    let glow = srgb_to_linear3(lights.color);
    out.par_chunks_mut(3).enumerate().for_each(|(i, texel)| {
        let w = lights.weight_at(field, ground.positions[i], band.pole_t[i]);
        texel.copy_from_slice(&glow.map(|g| srgb8(g * w)));
    });
}

/// The night lights' emission map alone, `width` x `width / 2` RGB8 texels, row 0 north (the
/// texels of [`GroundTextures::emissive_png`]; black where they are off). `width` must be
/// checked first ([`check_texture`]).
pub fn bake_night(params: &Params, width: u32) -> Vec<u8> {
    let height = width / 2;
    let mut out = vec![0u8; width as usize * height as usize * 3];
    let Some(lights) = NightLights::of(params) else {
        return out;
    };
    let field = GroundField::new(params);
    let rows_per_band = (BAND_TEXELS / width as usize).max(1);
    let columns = crate::maps::equirect_columns(width);
    for y0 in (0..height).step_by(rows_per_band) {
        let y1 = (y0 + rows_per_band as u32).min(height);
        let (band, mesh) = texel_band(params, &field, &columns, y0..y1);
        let range = y0 as usize * width as usize * 3..y1 as usize * width as usize * 3;
        emission(&lights, &field, &band, &mesh, &mut out[range]);
    }
    out
}

/// An RGB8 image as PNG bytes (fixed settings, so the bytes are deterministic).
pub fn encode_png_rgb(width: u32, height: u32, rgb: &[u8]) -> Vec<u8> {
    encode_png(width, height, png::ColorType::Rgb, rgb)
}

/// An 8-bit image of `color` as PNG bytes (fixed settings, so the bytes are deterministic).
pub fn encode_png(width: u32, height: u32, color: png::ColorType, rgb: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, width, height);
        enc.set_color(color);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_compression(png::Compression::Fast);
        let mut w = enc.write_header().expect("writing to a Vec cannot fail");
        w.write_image_data(rgb)
            .expect("the buffer is width x height x the colour's samples");
    }
    out
}

/// Checks `--texture N` where it enters: N even, from [`MIN_TEXTURE`] to [`MAX_TEXTURE`],
/// and a mesh the maps can lie on (the UV sphere, with smooth normals).
pub fn check_texture(n: u32, params: &Params) -> Result<(), crate::ParamError> {
    check_width("--texture", n, params)
}

/// [`check_texture`], naming the argument `key` (the bindings' `width` and `texture`).
pub fn check_width(key: &str, n: u32, params: &Params) -> Result<(), crate::ParamError> {
    let invalid = |allowed: String| crate::ParamError::invalid(key, n, allowed);
    if !(MIN_TEXTURE..=MAX_TEXTURE).contains(&n) || !n.is_multiple_of(2) {
        return Err(invalid(format!(
            "an even width from {MIN_TEXTURE} to {MAX_TEXTURE} (the maps are N x N/2, e.g. 2048 \
             or 4096; {MAX_TEXTURE} takes about {} of memory)",
            crate::memory::human_bytes(MAX_TEXTURE as u64 * (MAX_TEXTURE as u64 / 2) * 8)
        )));
    }
    if params.sphere != crate::params::SphereKind::Uv {
        return Err(invalid(
            "a UV sphere: the ico sphere has no texture coordinates to put maps on \
             (use --sphere uv)"
                .into(),
        ));
    }
    if params.normals == crate::params::NormalMethod::Flat {
        return Err(invalid(
            "smooth mesh normals (--normals analytic or average): a normal map is relative \
             to the interpolated vertex normal"
                .into(),
        ));
    }
    Ok(())
}
