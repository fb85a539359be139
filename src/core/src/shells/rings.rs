//! The rings (`MODEL.md`, "Rings"): an annulus in the equatorial plane (y = 0 before the
//! axial tilt) from `ring_inner` to `ring_outer` planet radii, facing +Y, whose colour and
//! opacity are a 1D texture over the radius, `u = (r - inner) / (outer - inner)`: a base
//! colour and opacity, ringlets from a seeded 1D noise, gaps placed by the seed, and soft
//! edges. Every client (the renderer's shadows, glTF, OBJ, USD, Blender) reads the same
//! texels.

use super::{PLANET_RADIUS, SplitMix, seed_offset};
use crate::color::smoothstep;
use crate::mesh::Mesh;
use crate::noise::snoise3;
use crate::params::Params;
use crate::shell::Shell;

/// Texels of the rings' 1D texture, across the radius.
pub const RING_TEXELS: usize = 1024;
/// Angular segments of the annulus (the rings' outline is a 512-gon, within 2e-5 of a
/// circle).
pub const RING_ANGULAR: u32 = 512;
/// Radial segments of the annulus (the texture does the radial detail).
pub const RING_RADIAL: u32 = 8;

/// The ringlets' noise: its octaves' frequencies (in `u` units) and weights.
const RINGLET_OCTAVES: [(f32, f32); 4] = [(7.0, 0.45), (23.0, 0.25), (61.0, 0.18), (157.0, 0.12)];
/// How far the ringlets darken the colour at most (times `ring_ringlets`).
const RINGLET_SHADE: f32 = 0.35;
/// The soft edges' width, in `u`.
const EDGE: f32 = 0.03;
/// A gap's centre lies within this range of `u`, its half-width within the next.
const GAP_CENTRES: [f32; 2] = [0.12, 0.88];
const GAP_HALF_WIDTHS: [f32; 2] = [0.004, 0.02];

/// The rings' inner and outer radius, in the meshes' units.
pub fn ring_radii(params: &Params) -> [f32; 2] {
    [
        params.ring_inner * PLANET_RADIUS,
        params.ring_outer * PLANET_RADIUS,
    ]
}

/// One gap: centre and half-width, in `u`.
fn gaps(params: &Params) -> Vec<[f32; 2]> {
    let mut rng = SplitMix(0x7269_6e67 ^ (params.seed as u64) << 32);
    let lerp = |[a, b]: [f32; 2], t: f64| a + (b - a) * t as f32;
    (0..params.ring_gaps)
        .map(|_| {
            [
                lerp(GAP_CENTRES, rng.unit()),
                lerp(GAP_HALF_WIDTHS, rng.unit()),
            ]
        })
        .collect()
}

/// The seeded 1D noise at `u`, in about -1..1 (`offset`: which of two independent ones).
fn ringlet_noise(u: f32, offset: [f32; 3]) -> f32 {
    RINGLET_OCTAVES
        .iter()
        .map(|&(f, w)| w * snoise3([f * u + offset[0], offset[1], offset[2]]))
        .sum()
}

/// The rings' texture: [`RING_TEXELS`] RGBA8 texels from the inner edge out, colour as
/// sRGB display values, alpha the opacity (straight, not premultiplied), each the profile
/// at its centre, `u = (i + 1/2) / RING_TEXELS`.
pub fn ring_texels(params: &Params) -> Vec<[u8; 4]> {
    let gaps = gaps(params);
    let o = seed_offset::<3>(params.seed, 3);
    let shade_offset = [o[0] + 37.0, o[1] + 11.0, o[2] + 5.0];
    let color = params.ring_color.srgb();
    let k = params.ring_ringlets;
    let byte = |v: f32| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    (0..RING_TEXELS)
        .map(|i| {
            let u = (i as f32 + 0.5) / RING_TEXELS as f32;
            let density = 1.0 - k * (0.5 - 0.5 * ringlet_noise(u, o)).clamp(0.0, 1.0);
            let shade = 1.0 - RINGLET_SHADE * k * (0.5 - 0.5 * ringlet_noise(u, shade_offset));
            let gap = gaps
                .iter()
                .fold(1.0, |a, &[c, w]| a * smoothstep(0.5 * w, w, (u - c).abs()));
            let edge = smoothstep(0.0, EDGE, u) * smoothstep(0.0, EDGE, 1.0 - u);
            let alpha = params.ring_opacity * density * gap * edge;
            let [r, g, b] = color.map(|c| byte(c * shade));
            [r, g, b, byte(alpha)]
        })
        .collect()
}

/// The annulus (normals +Y; texture coordinates `(u, 1/2)`, `u` radial), before the tilt.
pub(crate) fn rings(params: &Params) -> Mesh {
    let [inner, outer] = ring_radii(params);
    let (n, m) = (RING_ANGULAR as usize, RING_RADIAL as usize);
    let angles: Vec<(f64, f64)> = (0..n)
        .map(|i| (i as f64 / n as f64 * std::f64::consts::TAU).sin_cos())
        .collect();
    let mut positions = Vec::with_capacity(n * (m + 1));
    let mut uv = Vec::with_capacity(n * (m + 1));
    for j in 0..=m {
        let t = j as f64 / m as f64;
        let r = inner as f64 + (outer - inner) as f64 * t;
        for &(s, c) in &angles {
            positions.push([(r * c) as f32, 0.0, (-r * s) as f32]);
            uv.push([t as f32, 0.5]);
        }
    }
    let mut indices = Vec::with_capacity(n * m * 6);
    for j in 0..m {
        for i in 0..n {
            let (a, b) = ((j * n + i) as u32, (j * n + (i + 1) % n) as u32);
            let (c, d) = (a + n as u32, b + n as u32);
            indices.extend_from_slice(&[a, d, b, a, c, d]);
        }
    }
    Mesh {
        name: Shell::Rings.name().into(),
        normals: vec![[0.0, 1.0, 0.0]; positions.len()],
        positions,
        colors: None,
        texcoords: Some(uv.into()),
        indices: indices.into(),
        weld: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Switch;

    fn ringed() -> Params {
        Params {
            rings: Switch::On,
            ..Params::default()
        }
    }

    #[test]
    fn the_annulus_lies_within_its_radii_and_faces_up() {
        let p = ringed();
        let mesh = rings(&p);
        let [inner, outer] = ring_radii(&p);
        for q in &mesh.positions {
            let r = (q[0] * q[0] + q[2] * q[2]).sqrt();
            assert!(
                q[1] == 0.0 && r >= inner * 0.9999 && r <= outer * 1.0001,
                "{q:?}"
            );
        }
        // Counter-clockwise seen from +Y: each triangle's normal is +Y.
        for t in mesh.indices.chunks(3) {
            let [a, b, c] = [0, 1, 2].map(|k| mesh.positions[t[k] as usize]);
            let (u, v) = ([b[0] - a[0], b[2] - a[2]], [c[0] - a[0], c[2] - a[2]]);
            // y of (b - a) x (c - a) = u.z v.x - u.x v.z
            assert!(u[1] * v[0] - u[0] * v[1] > 0.0);
        }
    }

    #[test]
    fn the_texture_has_gaps_ringlets_and_soft_edges() {
        let p = ringed();
        let t = ring_texels(&p);
        assert_eq!(t.len(), RING_TEXELS);
        assert!(t[0][3] < 3 && t[RING_TEXELS - 1][3] < 3, "soft edges");
        for [c, w] in gaps(&p) {
            let i = (c * RING_TEXELS as f32) as usize;
            assert!(t[i][3] < 3, "a gap at u = {c} (half-width {w})");
        }
        let alphas: Vec<u8> = t[100..900].iter().map(|x| x[3]).collect();
        let (lo, hi) = (alphas.iter().min().unwrap(), alphas.iter().max().unwrap());
        assert!(*hi as f32 <= 255.0 * p.ring_opacity + 0.5 && hi - lo > 60);
        let even = ring_texels(&Params {
            ring_ringlets: 0.0,
            ring_gaps: 0,
            ..ringed()
        });
        assert!(
            even[100..900].iter().all(|x| x[3] == 204),
            "no ringlets: 0.8 throughout"
        );
        assert_ne!(
            ring_texels(&Params {
                seed: 7,
                ..ringed()
            }),
            t,
            "the seed moves them"
        );
    }
}
