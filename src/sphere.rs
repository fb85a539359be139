//! The base spheres the shells are displaced from: the original's UV sphere and a geodesic
//! (icosahedral) sphere. Both come with a weld map: for each vertex, the first vertex at the
//! same position, so that normals can be smoothed across the UV seam and the pole rows.

use crate::params::SphereKind;
use std::collections::HashMap;
use std::f64::consts::PI;

/// A unit sphere mesh: directions `n`, the pole coordinate `t`, texcoords and triangles.
#[derive(Clone, Debug)]
pub struct BaseSphere {
    /// Unit vertex directions; a vertex of the radius-`r` shell starts at `r * dir`.
    pub dirs: Vec<[f32; 3]>,
    /// The original's texture coordinate `t`: 1 at the north pole (+Y), 0 at the south.
    pub t: Vec<f32>,
    /// TEXCOORD_0 (`u`, `t`); `None` for the ico sphere, which has no seam to put one on.
    pub uv: Option<Vec<[f32; 2]>>,
    /// Counter-clockwise triangles (outward facing).
    pub indices: Vec<u32>,
    /// `weld[i]`: the lowest-numbered vertex at exactly the same position as vertex `i`.
    pub weld: Vec<u32>,
}

impl BaseSphere {
    /// The base sphere of `kind` for `segments` (see `Params::segments`).
    pub fn new(kind: SphereKind, segments: u32) -> BaseSphere {
        match kind {
            SphereKind::Uv => uv_sphere(segments, segments),
            SphereKind::Ico => ico_sphere(ico_frequency(segments)),
        }
    }

    pub fn vertex_count(&self) -> usize {
        self.dirs.len()
    }
}

/// Three.js `SphereGeometry(1, width, height)`: a duplicated seam column, a row of
/// coincident vertices at each pole, and no triangles between coincident pole vertices;
/// `(width + 1)(height + 1) - 2` vertices (the one vertex of each pole row that no
/// triangle uses is left out). Seam and pole vertices are made bit-identical to
/// the vertex they coincide with (Three.js leaves 1e-16-sized differences there).
pub fn uv_sphere(width: u32, height: u32) -> BaseSphere {
    let (w, h) = (width as usize, height as usize);
    let n = (w + 1) * (h + 1);
    let mut dirs = Vec::with_capacity(n);
    let mut t = Vec::with_capacity(n);
    let mut uv = Vec::with_capacity(n);
    let mut weld = Vec::with_capacity(n);
    // The angles are separable: one sin/cos per column and per row.
    let phi: Vec<(f64, f64)> = (0..=w)
        .map(|ix| {
            let a = if ix == w {
                0.0
            } else {
                ix as f64 / w as f64 * 2.0 * PI
            };
            (a.sin(), a.cos())
        })
        .collect();
    for iy in 0..=h {
        let (sin_t, cos_t) = (iy as f64 / h as f64 * PI).sin_cos();
        let v = iy as f64 / h as f64;
        let u_offset = if iy == 0 {
            0.5 / w as f64
        } else if iy == h {
            -0.5 / w as f64
        } else {
            0.0
        };
        let row = iy * (w + 1);
        for ix in 0..=w {
            let u = ix as f64 / w as f64;
            let dir = if iy == 0 {
                [0.0, 1.0, 0.0]
            } else if iy == h {
                [0.0, -1.0, 0.0]
            } else {
                let (sin_p, cos_p) = phi[ix];
                [
                    (-cos_p * sin_t) as f32,
                    cos_t as f32,
                    (sin_p * sin_t) as f32,
                ]
            };
            dirs.push(dir);
            t.push((1.0 - v) as f32);
            uv.push([(u + u_offset) as f32, (1.0 - v) as f32]);
            // The pole rows weld to their first vertex, the seam column to column 0.
            let pole_or_seam = iy == 0 || iy == h || ix == w;
            let first = if pole_or_seam { row } else { row + ix };
            weld.push(first as u32);
        }
    }
    let mut indices = Vec::with_capacity(w * (h.max(2) - 1) * 6);
    for iy in 0..h {
        for ix in 0..w {
            let a = (iy * (w + 1) + ix + 1) as u32;
            let b = (iy * (w + 1) + ix) as u32;
            let c = ((iy + 1) * (w + 1) + ix) as u32;
            let d = ((iy + 1) * (w + 1) + ix + 1) as u32;
            if iy != 0 {
                indices.extend_from_slice(&[a, b, d]);
            }
            if iy != h - 1 {
                indices.extend_from_slice(&[b, c, d]);
            }
        }
    }
    drop_unused(BaseSphere {
        dirs,
        t,
        uv: Some(uv),
        indices,
        weld,
    })
}

/// Removes the vertices no triangle uses (Three.js's sphere has one in each pole row),
/// keeping the order of the rest; each weld class is represented by its first kept vertex.
fn drop_unused(s: BaseSphere) -> BaseSphere {
    let mut used = vec![false; s.dirs.len()];
    for &i in &s.indices {
        used[i as usize] = true;
    }
    let mut remap = vec![u32::MAX; s.dirs.len()];
    // rep[class]: the new number of the first kept vertex of weld class `class`.
    let mut rep = vec![u32::MAX; s.dirs.len()];
    let (mut dirs, mut t, mut weld) = (Vec::new(), Vec::new(), Vec::new());
    let mut uv = s.uv.as_ref().map(|_| Vec::new());
    for old in (0..s.dirs.len()).filter(|&i| used[i]) {
        let new = dirs.len() as u32;
        remap[old] = new;
        dirs.push(s.dirs[old]);
        t.push(s.t[old]);
        if let (Some(out), Some(src)) = (uv.as_mut(), s.uv.as_ref()) {
            out.push(src[old]);
        }
        let class = &mut rep[s.weld[old] as usize];
        if *class == u32::MAX {
            *class = new;
        }
        weld.push(*class);
    }
    let indices = s.indices.iter().map(|&i| remap[i as usize]).collect();
    BaseSphere {
        dirs,
        t,
        uv,
        indices,
        weld,
    }
}

/// The ico sphere frequency whose vertex count `10 f^2 + 2` is closest to the UV sphere's
/// `(segments + 1)^2`.
pub fn ico_frequency(segments: u32) -> u32 {
    (((segments as f64 + 1.0).powi(2) - 2.0) / 10.0)
        .sqrt()
        .round()
        .max(1.0) as u32
}

/// A geodesic sphere: every face of an icosahedron cut into `f^2` triangles, the points
/// pushed onto the unit sphere. Shared edge and corner points are one vertex each (a point
/// is keyed by its integer barycentric weights on the icosahedron's corners), so the mesh
/// has no seam and needs no weld.
pub fn ico_sphere(frequency: u32) -> BaseSphere {
    let f = frequency.max(1) as usize;
    let g = (1.0 + 5f64.sqrt()) / 2.0;
    let corners: [[f64; 3]; 12] = [
        [-1.0, g, 0.0],
        [1.0, g, 0.0],
        [-1.0, -g, 0.0],
        [1.0, -g, 0.0],
        [0.0, -1.0, g],
        [0.0, 1.0, g],
        [0.0, -1.0, -g],
        [0.0, 1.0, -g],
        [g, 0.0, -1.0],
        [g, 0.0, 1.0],
        [-g, 0.0, -1.0],
        [-g, 0.0, 1.0],
    ];
    let faces: [[usize; 3]; 20] = [
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    let mut index: HashMap<[(u16, u32); 3], u32> = HashMap::new();
    let mut dirs = Vec::with_capacity(10 * f * f + 2);
    let mut indices = Vec::with_capacity(60 * f * f);
    let mut vertex = |weights: [(usize, usize); 3], dirs: &mut Vec<[f32; 3]>| -> u32 {
        let mut key = weights.map(|(c, w)| {
            if w == 0 {
                (u16::MAX, 0)
            } else {
                (c as u16, w as u32)
            }
        });
        key.sort_unstable();
        *index.entry(key).or_insert_with(|| {
            let mut p = [0.0f64; 3];
            for &(c, w) in &key {
                if c != u16::MAX {
                    for k in 0..3 {
                        p[k] += corners[c as usize][k] * w as f64;
                    }
                }
            }
            let len = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
            dirs.push(p.map(|c| (c / len) as f32));
            (dirs.len() - 1) as u32
        })
    };
    for face in faces {
        let [a, b, c] = face;
        // Point (i, j) of the face grid: weights (f - i - j, i, j) on corners (a, b, c).
        let mut id = |i: usize, j: usize, dirs: &mut Vec<[f32; 3]>| {
            vertex([(a, f - i - j), (b, i), (c, j)], dirs)
        };
        for j in 0..f {
            for i in 0..f - j {
                let p0 = id(i, j, &mut dirs);
                let p1 = id(i + 1, j, &mut dirs);
                let p2 = id(i, j + 1, &mut dirs);
                indices.extend_from_slice(&[p0, p1, p2]);
                if i + j + 1 < f {
                    let p3 = id(i + 1, j + 1, &mut dirs);
                    indices.extend_from_slice(&[p1, p3, p2]);
                }
            }
        }
    }
    let t = dirs
        .iter()
        .map(|d| (1.0 - (d[1] as f64).clamp(-1.0, 1.0).acos() / PI) as f32)
        .collect();
    let weld = (0..dirs.len() as u32).collect();
    BaseSphere {
        dirs,
        t,
        uv: None,
        indices,
        weld,
    }
}
