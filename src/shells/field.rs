//! Radial displacement of a base sphere, and the exact normal of the displaced surface.
//!
//! A shell is `q = p + n d(p)` for base points `p = r n` on a sphere of radius `r`. With
//! `X(n) = (r + d(r n)) n`, the normal is `N ~ n - r (g - (g.n) n) / (r + d)` where `g` is
//! the 3D gradient of `d` at `p`: the tangential gradient of the radius, divided by it.

use crate::mesh::{Mesh, normalize};
use crate::sphere::BaseSphere;
use rayon::prelude::*;

/// A field's value at one base point.
#[derive(Clone, Copy, Debug)]
pub struct Sample {
    /// Displacement `d(p)` along the base normal.
    pub d: f32,
    /// The 3D gradient of `d` at `p`.
    pub grad: [f32; 3],
    /// The shell's noise value (ground: the elevation; water: the wave noise; clouds: the
    /// cloud noise `f` that the cloud limit cuts).
    pub value: f32,
}

/// A displacement field over a base sphere: what a shell computes per vertex.
pub trait RadialField: Sync {
    /// The base sphere's radius `r`.
    fn radius(&self) -> f32;
    /// The field at base point `p`.
    fn sample(&self, p: [f32; 3]) -> Sample;
    /// Whether the shell has vertex colours ([`RadialField::color`]).
    fn has_color(&self) -> bool {
        false
    }
    /// Linear vertex colour at displaced point `q`, given displacement `d` and pole
    /// coordinate `t` (only called where [`RadialField::has_color`]).
    fn color(&self, _q: [f32; 3], _d: f32, _t: f32) -> [f32; 3] {
        [1.0; 3]
    }
}

/// The exact unit normal of the displaced surface at direction `n`.
#[inline]
pub fn exact_normal(n: [f32; 3], r: f32, d: f32, g: [f32; 3]) -> [f32; 3] {
    let gn = g[0] * n[0] + g[1] * n[1] + g[2] * n[2];
    let k = r / (r + d);
    normalize([
        n[0] - k * (g[0] - gn * n[0]),
        n[1] - k * (g[1] - gn * n[1]),
        n[2] - k * (g[2] - gn * n[2]),
    ])
}

/// Vertices per parallel chunk: a chunk's outputs (about 64 bytes a vertex) stay in L2.
const CHUNK: usize = 2048;

/// Displaces `base` by `field`: positions, exact normals, colours if the field has them,
/// and each vertex's noise value (`Sample::value`). Deterministic for any thread count: every vertex is a
/// pure function of its base point.
pub fn displace(name: &str, base: &BaseSphere, field: &impl RadialField) -> (Mesh, Vec<f32>) {
    let n = base.vertex_count();
    let r = field.radius();
    let has_color = field.has_color();
    let mut positions = vec![[0.0f32; 3]; n];
    let mut normals = vec![[0.0f32; 3]; n];
    let mut colors = vec![[0.0f32; 3]; if has_color { n } else { 0 }];
    let mut disp = vec![0.0f32; n];
    let color_chunks: Vec<&mut [[f32; 3]]> = if has_color {
        colors.chunks_mut(CHUNK).collect()
    } else {
        (0..n.div_ceil(CHUNK)).map(|_| &mut [][..]).collect()
    };
    positions
        .par_chunks_mut(CHUNK)
        .zip(normals.par_chunks_mut(CHUNK))
        .zip(disp.par_chunks_mut(CHUNK))
        .zip(color_chunks.into_par_iter())
        .enumerate()
        .for_each(|(c, (((pos, nor), dis), col))| {
            let start = c * CHUNK;
            for i in 0..pos.len() {
                let dir = base.dirs[start + i];
                let p = [dir[0] * r, dir[1] * r, dir[2] * r];
                let s = field.sample(p);
                let d = s.d;
                let q = [p[0] + dir[0] * d, p[1] + dir[1] * d, p[2] + dir[2] * d];
                pos[i] = q;
                nor[i] = exact_normal(dir, r, d, s.grad);
                dis[i] = s.value;
                if has_color {
                    col[i] = field.color(q, d, base.t[start + i]);
                }
            }
        });
    let mesh = Mesh {
        name: name.to_string(),
        positions,
        normals,
        colors: has_color.then_some(colors),
        texcoords: base.uv.clone(),
        indices: base.indices.clone(),
        weld: Some(base.weld.clone()),
    };
    (mesh, disp)
}
