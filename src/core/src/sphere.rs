//! The base spheres the shells are displaced from: the original's UV sphere and a geodesic
//! (icosahedral) sphere. Both come with a weld map: for each vertex, the first vertex at the
//! same position, so that normals can be smoothed across the UV seam and the pole rows.

use crate::mesh::Shared;
use crate::params::SphereKind;
use std::collections::HashMap;
use std::f64::consts::PI;
use std::sync::{Arc, OnceLock};

/// A unit sphere mesh: directions `n`, the pole coordinate `t`, texcoords and triangles.
#[derive(Clone, Debug)]
pub struct BaseSphere {
    /// Unit vertex directions; a vertex of the radius-`r` shell starts at `r * dir`.
    pub dirs: Vec<[f32; 3]>,
    /// The pole coordinate: the original's texture coordinate `t` (its `vUv.y`), 1 at the
    /// north pole (+Y), 0 at the south. The ground's pole caps are a function of it.
    pub pole_t: Vec<f32>,
    /// TEXCOORD_0 (`u`, `t`); `None` for the ico sphere, which has no seam to put one on.
    pub uv: Option<Shared<[f32; 2]>>,
    /// Counter-clockwise triangles (outward facing).
    pub indices: Shared<u32>,
    /// `weld[i]`: the lowest-numbered vertex at exactly the same position as vertex `i`.
    pub weld: Shared<u32>,
    /// The UV sphere's grid, whose triangles (`indices`) can be computed instead of read.
    pub(crate) grid: Option<UvGrid>,
    /// `dirs` as three arrays of components, made on first use (`BaseSphere::dir_columns`).
    pub columns: OnceLock<[Vec<f32>; 3]>,
}

impl BaseSphere {
    /// Bare points on the unit sphere, without triangles: the texels a bake displaces at
    /// their directions `dirs`, with their pole coordinates `pole_t`.
    pub fn points(dirs: Vec<[f32; 3]>, pole_t: Vec<f32>) -> BaseSphere {
        BaseSphere {
            dirs,
            pole_t,
            uv: None,
            indices: Default::default(),
            weld: Default::default(),
            grid: None,
            columns: Default::default(),
        }
    }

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

    /// The directions' x, y and z components, each an array: the lane kernels load them
    /// a vector at a time instead of gathering them (at 1024 segments, gathering the
    /// clouds' directions cost a third of their noise).
    pub(crate) fn dir_columns(&self) -> &[Vec<f32>; 3] {
        self.columns
            .get_or_init(|| std::array::from_fn(|k| self.dirs.iter().map(|d| d[k]).collect()))
    }
}

/// The grid of [`uv_sphere`]`(width, height)`: `height` rows of `width` cells, each two
/// triangles but in the pole rows, where it is one. Its triangles, in the order of the
/// sphere's index buffer, can be computed rather than read (the cloud cut walks them
/// every frame, and at 1024 segments reading the 25 MB index buffer was most of its time).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct UvGrid {
    /// Cells per row (at least 3).
    pub width: u32,
    /// Rows (at least 2).
    pub height: u32,
}

impl UvGrid {
    pub(crate) fn new(width: u32, height: u32) -> UvGrid {
        UvGrid {
            width: width.max(3),
            height: height.max(2),
        }
    }

    /// The vertex number of grid point (`row`, `column`), `row` in `0..=height`: the two
    /// pole vertices no triangle uses are left out.
    #[inline(always)]
    pub(crate) fn vertex(&self, row: u32, column: u32) -> u32 {
        let (w, h) = (self.width, self.height);
        if row == 0 {
            column
        } else if row == h {
            w + (h - 1) * (w + 1) + column - 1
        } else {
            w + (row - 1) * (w + 1) + column
        }
    }

    /// Calls `f` with the triangles of the cells of `rows`, in index-buffer order (see
    /// [`uv_cell_triangles`]).
    #[inline(always)]
    pub(crate) fn for_each_triangle(
        &self,
        rows: std::ops::Range<u32>,
        mut f: impl FnMut([u32; 3]),
    ) {
        for row in rows {
            self.for_each_triangle_in(row, 0..self.width, &mut f);
        }
    }

    /// Calls `f` with the triangles of cells `columns` of `row`, in index-buffer order.
    #[inline(always)]
    pub(crate) fn for_each_triangle_in(
        &self,
        row: u32,
        columns: std::ops::Range<u32>,
        mut f: impl FnMut([u32; 3]),
    ) {
        // Row `row`'s grid points are top + column, the next row's bottom + column (in the
        // south pole row too, whose numbers start one column early).
        let (top, bottom) = (self.vertex(row, 0), self.vertex(row + 1, 0));
        let (upper, lower) = (row != 0, row != self.height - 1);
        for ix in columns {
            if upper {
                f([top + ix + 1, top + ix, bottom + ix + 1]);
            }
            if lower {
                f([top + ix, bottom + ix, bottom + ix + 1]);
            }
        }
    }
}

/// The triangles of grid cell (`row`, `column`) of [`uv_sphere`]`(width, height)`, as
/// triangle numbers (index / 3): `[upper, lower]`, where `upper` has the cell's corners
/// (row, column + 1), (row, column), (row + 1, column + 1) and `lower` (row, column),
/// (row + 1, column), (row + 1, column + 1). The first row has no upper triangle (its top
/// corners are the pole), the last no lower one.
pub fn uv_cell_triangles(width: u32, height: u32, row: u32, column: u32) -> [Option<u32>; 2] {
    let (w, h) = (width.max(3), height.max(2));
    debug_assert!(row < h && column < w);
    if row == 0 {
        [None, Some(column)]
    } else if row == h - 1 {
        [Some(w + (h - 2) * 2 * w + column), None]
    } else {
        let first = w + (row - 1) * 2 * w + 2 * column;
        [Some(first), Some(first + 1)]
    }
}

/// Three.js `SphereGeometry(1, width, height)`: a duplicated seam column, a row of
/// coincident vertices at each pole, and no triangles between coincident pole vertices;
/// `(width + 1)(height + 1) - 2` vertices (the one vertex of each pole row that no
/// triangle uses is left out: column `width` of the north row, column 0 of the south).
/// Seam and pole vertices are made bit-identical to the vertex they coincide with
/// (Three.js leaves 1e-16-sized differences there).
pub fn uv_sphere(width: u32, height: u32) -> BaseSphere {
    let grid = UvGrid::new(width, height);
    let (w, h) = (grid.width as usize, grid.height as usize);
    let id = |iy: usize, ix: usize| grid.vertex(iy as u32, ix as u32);
    let n = (w + 1) * (h + 1) - 2;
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
        let v = iy as f64 / h as f64;
        let (sin_t, cos_t) = (v * PI).sin_cos();
        let (columns, u_offset, pole) = if iy == 0 {
            (0..w, 0.5 / w as f64, Some([0.0, 1.0, 0.0]))
        } else if iy == h {
            (1..w + 1, -0.5 / w as f64, Some([0.0, -1.0, 0.0]))
        } else {
            (0..w + 1, 0.0, None)
        };
        let first = id(iy, columns.start);
        let row_t = (1.0 - v) as f32;
        for ix in columns {
            let dir = pole.unwrap_or_else(|| {
                let (sin_p, cos_p) = phi[ix];
                [
                    (-cos_p * sin_t) as f32,
                    cos_t as f32,
                    (sin_p * sin_t) as f32,
                ]
            });
            dirs.push(dir);
            t.push(row_t);
            uv.push([(ix as f64 / w as f64 + u_offset) as f32, row_t]);
            // The pole rows weld to their first vertex, the seam column to column 0.
            weld.push(if pole.is_some() || ix == w {
                first
            } else {
                id(iy, ix)
            });
        }
    }
    let mut indices = Vec::with_capacity(w * (h - 1) * 6);
    grid.for_each_triangle(0..h as u32, |t| indices.extend_from_slice(&t));
    BaseSphere {
        dirs,
        pole_t: t,
        uv: Some(uv.into()),
        indices: indices.into(),
        weld: weld.into(),
        grid: Some(grid),
        columns: OnceLock::new(),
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

/// The icosahedron: its 12 corners (not unit length) and 20 outward faces.
fn icosahedron() -> ([[f64; 3]; 12], [[usize; 3]; 20]) {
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
    (corners, faces)
}

/// A geodesic sphere: every face of an icosahedron cut into `f^2` triangles, the points
/// pushed onto the unit sphere. Shared edge and corner points are one vertex each (a point
/// is keyed by its integer barycentric weights on the icosahedron's corners), so the mesh
/// has no seam and needs no weld.
pub fn ico_sphere(frequency: u32) -> BaseSphere {
    let f = frequency.max(1) as usize;
    let (corners, faces) = icosahedron();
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
        pole_t: t,
        uv: None,
        indices: indices.into(),
        weld: Arc::new(weld),
        grid: None,
        columns: OnceLock::new(),
    }
}
