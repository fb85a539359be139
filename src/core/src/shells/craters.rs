//! Craters on the ground, with the shape of Lague's Solar-System (`Craters.cginc`), as
//! `MODEL.md` ("Craters") states: a catalogue drawn from the seed, and the height and exact
//! gradient they add at a base direction.
//!
//! A crater has no effect beyond its reach, `r max(1 + rim_width, sqrt(1 + k))`: there its
//! shape is exactly 0. So a vertex sums only the craters whose reach it is in, found through
//! a grid of cells over the cube's faces, and the result is the same bits as summing the
//! whole catalogue in order (the skipped terms are `+0.0`).

use super::SplitMix;
use crate::params::Params;
use crate::simd::{Real, Simd};
use rayon::prelude::*;

/// One crater of the catalogue, on the unit sphere.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crater {
    /// Its centre, a unit vector.
    pub centre: [f32; 3],
    /// Its radius, in unit-sphere lengths.
    pub radius: f32,
    /// The floor of its shape (`smax(cavity, floor, k)`), -1.2 (small) to -0.2 (large).
    pub floor: f32,
    /// The smoothness `k` of its floor and rim, 0.4 (small) to 1.5 (large).
    pub smoothness: f32,
}

/// The floors and smoothnesses, from the smallest crater to the largest (Lague's defaults).
pub const FLOOR: [f64; 2] = [-1.2, -0.2];
pub const SMOOTHNESS: [f64; 2] = [0.4, 1.5];

/// The craters of `params`, in order: `params.craters` of them, from the seed.
///
/// Each crater draws, from SplitMix64 seeded with `seed << 32 ^ 0x6372_6174` ("crat"), a
/// centre by rejection (`x, y, z = 2u - 1` until `1e-6 < |v|^2 <= 1`, then `v / |v|`), and
/// a size `t = u`; with `b = crater_size_bias`, `s = t c / (t c - t + 1)`, `c = (1 - b)^3`
/// (small craters are the many), the radius is `min + s (max - min)` of the radius range,
/// the floor and smoothness [`FLOOR`] and [`SMOOTHNESS`] at `s`. All in f64 (basic
/// operations and `sqrt`, the same bits everywhere), rounded to f32 at the end.
pub fn catalogue(params: &Params) -> Vec<Crater> {
    let mut rng = SplitMix((params.seed as u64) << 32 ^ 0x6372_6174);
    let c = (1.0 - params.crater_size_bias as f64).powi(3);
    let (lo, hi) = (
        params.crater_radius_min as f64,
        params.crater_radius_max as f64,
    );
    let lerp = |[a, b]: [f64; 2], s: f64| a + s * (b - a);
    (0..params.craters)
        .map(|_| {
            let v = loop {
                let v = [0, 1, 2].map(|_| 2.0 * rng.unit() - 1.0);
                let s = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
                if s > 1e-6 && s <= 1.0 {
                    let len = s.sqrt();
                    break v.map(|x| (x / len) as f32);
                }
            };
            let t = rng.unit();
            let s = t * c / (t * c - t + 1.0);
            Crater {
                centre: v,
                radius: lerp([lo, hi], s) as f32,
                floor: lerp(FLOOR, s) as f32,
                smoothness: lerp(SMOOTHNESS, s) as f32,
            }
        })
        .collect()
}

/// Cells along a cube face's edge.
const GRID: usize = 16;
/// How far (unit-sphere chord) a batch of lanes may spread from its first lane and still
/// use that lane's cell: the cells' lists are widened by this much.
const SPREAD: f32 = 0.25;

/// A crater as the kernel reads it.
#[derive(Clone, Copy, Debug)]
struct Term {
    centre: [f32; 3],
    radius: f32,
    floor: f32,
    k: f32,
    /// `1 / (2 k)`.
    inv_2k: f32,
    /// Its reach squared, a little widened (where its shape is 0).
    reach2: f32,
    /// `R depth r`: what its shape is multiplied by.
    height: f32,
}

/// The catalogue ready to evaluate: its terms and the cells' lists.
#[derive(Clone, Debug)]
pub struct Craters {
    terms: Vec<Term>,
    rim_steepness: f32,
    /// `1 + rim_width`.
    rim_end: f32,
    /// `depth`: the gradient's factor (the planet radius cancels).
    depth: f32,
    /// Per cell (face-major), the terms whose reach, widened by [`SPREAD`], meets it, in
    /// catalogue order.
    cells: Vec<Vec<u32>>,
}

/// The face and cell of a direction.
fn cell_of(d: [f32; 3]) -> usize {
    let a = d.map(f32::abs);
    let (axis, u, v) = if a[0] >= a[1] && a[0] >= a[2] {
        (0, d[1] / a[0], d[2] / a[0])
    } else if a[1] >= a[2] {
        (1, d[0] / a[1], d[2] / a[1])
    } else {
        (2, d[0] / a[2], d[1] / a[2])
    };
    let face = axis * 2 + usize::from(d[axis] < 0.0);
    let at = |x: f32| (((x + 1.0) * 0.5 * GRID as f32) as usize).min(GRID - 1);
    (face * GRID + at(u)) * GRID + at(v)
}

/// A cell's centre direction and the chord radius of a ball around it that holds the cell.
fn cell_ball(cell: usize) -> ([f32; 3], f32) {
    let (face, rest) = (cell / (GRID * GRID), cell % (GRID * GRID));
    let (iu, iv) = (rest / GRID, rest % GRID);
    let (axis, sign) = (face / 2, if face % 2 == 1 { -1.0 } else { 1.0 });
    let dir = |u: f32, v: f32| {
        let mut d = [0.0f32; 3];
        d[axis] = sign;
        let (a, b) = match axis {
            0 => (1, 2),
            1 => (0, 2),
            _ => (0, 1),
        };
        d[a] = u;
        d[b] = v;
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        d.map(|x| x / len)
    };
    let step = 2.0 / GRID as f32;
    let (u0, v0) = (-1.0 + iu as f32 * step, -1.0 + iv as f32 * step);
    let centre = dir(u0 + 0.5 * step, v0 + 0.5 * step);
    let mut radius = 0.0f32;
    for (fu, fv) in [
        (0.0, 0.0),
        (1.0, 0.0),
        (0.0, 1.0),
        (1.0, 1.0),
        (0.5, 0.0),
        (0.0, 0.5),
        (1.0, 0.5),
        (0.5, 1.0),
    ] {
        let p = dir(u0 + fu * step, v0 + fv * step);
        let d = [p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]];
        radius = radius.max((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt());
    }
    // The cell's sides bulge a little between the points taken.
    (centre, radius * 1.05 + 1e-4)
}

/// Cells along a block's edge: a block of `BLOCK x BLOCK` cells filters the catalogue
/// first, so that each cell tests only the block's terms.
const BLOCK: usize = 4;

/// Every cell's ball (centre, chord radius).
static CELLS: std::sync::LazyLock<Vec<([f32; 3], f32)>> =
    std::sync::LazyLock::new(|| (0..6 * GRID * GRID).map(cell_ball).collect());

/// The cells of block `block` (face-major, then row, then column of blocks).
fn block_cells(block: usize) -> impl Iterator<Item = usize> {
    let per = GRID / BLOCK;
    let (face, rest) = (block / (per * per), block % (per * per));
    let (bu, bv) = (rest / per, rest % per);
    (0..BLOCK * BLOCK).map(move |j| {
        let (iu, iv) = (bu * BLOCK + j / BLOCK, bv * BLOCK + j % BLOCK);
        (face * GRID + iu) * GRID + iv
    })
}

/// Every block's ball: a middle cell's centre, and a radius that holds all its cells.
static BLOCKS: std::sync::LazyLock<Vec<([f32; 3], f32)>> = std::sync::LazyLock::new(|| {
    let per = GRID / BLOCK;
    (0..6 * per * per)
        .map(|block| {
            let m = CELLS[block_cells(block)
                .nth(BLOCK * BLOCK / 2 + BLOCK / 2)
                .unwrap()]
            .0;
            let radius = block_cells(block)
                .map(|c| {
                    let (p, r) = CELLS[c];
                    let d = [p[0] - m[0], p[1] - m[1], p[2] - m[2]];
                    (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt() + r
                })
                .fold(0.0f32, f32::max);
            (m, radius * 1.001)
        })
        .collect()
});

impl Craters {
    /// The craters of `params`, or `None` where it has none.
    pub fn new(params: &Params, planet_radius: f32) -> Option<Craters> {
        // A gas giant has no ground to cut them into.
        if params.craters == 0 || params.surface == crate::params::Surface::Gas {
            return None;
        }
        let rim_end = 1.0 + params.crater_rim_width;
        let terms: Vec<Term> = catalogue(params)
            .iter()
            .map(|c| {
                let k = c.smoothness;
                let reach = c.radius * rim_end.max((1.0 + k).sqrt()) * 1.001 + 1e-6;
                Term {
                    centre: c.centre,
                    radius: c.radius,
                    floor: c.floor,
                    k,
                    inv_2k: 1.0 / (2.0 * k),
                    reach2: reach * reach,
                    height: planet_radius * params.crater_depth * c.radius,
                }
            })
            .collect();
        let reach: Vec<f32> = terms.iter().map(|t| t.reach2.sqrt() + SPREAD).collect();
        let near = |m: [f32; 3], radius: f32, i: u32| {
            let c = terms[i as usize].centre;
            let d = [c[0] - m[0], c[1] - m[1], c[2] - m[2]];
            let limit = reach[i as usize] + radius;
            d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <= limit * limit
        };
        // Each block of cells first takes the terms near it, then each of its cells.
        let per_block: Vec<Vec<(usize, Vec<u32>)>> = BLOCKS
            .par_iter()
            .enumerate()
            .map(|(block, &(m, radius))| {
                let candidates: Vec<u32> = (0..terms.len() as u32)
                    .filter(|&i| near(m, radius, i))
                    .collect();
                block_cells(block)
                    .map(|cell| {
                        let (m, radius) = CELLS[cell];
                        let list = candidates
                            .iter()
                            .copied()
                            .filter(|&i| near(m, radius, i))
                            .collect();
                        (cell, list)
                    })
                    .collect()
            })
            .collect();
        let mut cells = vec![Vec::new(); 6 * GRID * GRID];
        for (cell, list) in per_block.into_iter().flatten() {
            cells[cell] = list;
        }
        Some(Craters {
            terms,
            rim_steepness: params.crater_rim_steepness,
            rim_end,
            depth: params.crater_depth,
            cells,
        })
    }

    /// Term `t`'s height and gradient (with respect to the base point `R q`) added to
    /// `(h, g)` at unit-sphere points `q`, over any [`Real`].
    #[inline(always)]
    fn add<R: Real>(&self, t: &Term, q: [R; 3], h: &mut R, g: &mut [R; 3]) {
        let k = R::splat;
        let d = [
            q[0] - k(t.centre[0]),
            q[1] - k(t.centre[1]),
            q[2] - k(t.centre[2]),
        ];
        let dist = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let x = dist.div(k(t.radius));
        let cavity = x * x - k(1.0);
        let rim_x = (x - k(self.rim_end)).min(k(0.0));
        let rim = k(self.rim_steepness) * rim_x * rim_x;
        let (zero, one) = (k(0.0), k(1.0));
        // smax(cavity, floor, k) = smin(cavity, floor, -k).
        let h1 = ((cavity - k(t.floor) + k(t.k)) * k(t.inv_2k))
            .max(zero)
            .min(one);
        let m = cavity * h1 + k(t.floor) * (one - h1) + k(t.k) * h1 * (one - h1);
        // smin(m, rim, k).
        let h2 = ((rim - m + k(t.k)) * k(t.inv_2k)).max(zero).min(one);
        let shape = m * h2 + rim * (one - h2) - k(t.k) * h2 * (one - h2);
        // d shape / dx: smin's and smax's partial derivatives are their h and 1 - h.
        let ds = h2 * h1 * (k(2.0) * x) + (one - h2) * (k(2.0 * self.rim_steepness) * rim_x);
        *h = *h + k(t.height) * shape;
        let w = (k(self.depth) * ds).div(dist.max(k(1e-30)));
        for a in 0..3 {
            g[a] = g[a] + w * d[a];
        }
    }

    /// The craters' height and its gradient with respect to the base point, at unit
    /// direction `q`: every crater of the catalogue whose reach `q` is in, in order.
    pub fn height_grad(&self, q: [f32; 3]) -> (f32, [f32; 3]) {
        let (mut h, mut g) = (0.0, [0.0; 3]);
        for &i in &self.cells[cell_of(q)] {
            let t = &self.terms[i as usize];
            let d = [q[0] - t.centre[0], q[1] - t.centre[1], q[2] - t.centre[2]];
            if d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <= t.reach2 {
                self.add(t, q, &mut h, &mut g);
            }
        }
        (h, g)
    }

    /// [`Craters::height_grad`] on the lanes of `q`, added to `h` and `g`: the terms of
    /// the first lane's cell (widened by [`SPREAD`]) where every lane is that close to it,
    /// else every term; each evaluated only where some lane is in its reach.
    #[inline(always)]
    pub(crate) fn add_lanes<V: Simd>(&self, q: [V; 3], h: &mut V, g: &mut [V; 3]) {
        let mut first = [[0.0f32; 64]; 3];
        for a in 0..3 {
            q[a].store(&mut first[a], 0);
        }
        let q0 = [first[0][0], first[1][0], first[2][0]];
        let d = [
            q[0] - V::splat(q0[0]),
            q[1] - V::splat(q0[1]),
            q[2] - V::splat(q0[2]),
        ];
        let spread = V::splat(SPREAD * SPREAD).ge(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        let mut all = [0.0f32; 64];
        spread.store(&mut all, 0);
        let near = all[..V::LANES].iter().all(|&m| m == 1.0);
        // Plain loops over an inlined body: a closure would be compiled apart from the
        // caller's instruction set, and the lanes' operations with it.
        if near {
            for &i in &self.cells[cell_of(q0)] {
                self.term_lanes(&self.terms[i as usize], q, h, g);
            }
        } else {
            for t in &self.terms {
                self.term_lanes(t, q, h, g);
            }
        }
    }

    /// Term `t` on the lanes of `q`, where some lane is in its reach.
    #[inline(always)]
    fn term_lanes<V: Simd>(&self, t: &Term, q: [V; 3], h: &mut V, g: &mut [V; 3]) {
        let d = [
            q[0] - V::splat(t.centre[0]),
            q[1] - V::splat(t.centre[1]),
            q[2] - V::splat(t.centre[2]),
        ];
        let inside = V::splat(t.reach2).ge(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if inside.any_nonzero() {
            self.add(t, q, h, g);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params(n: u32) -> Params {
        Params {
            craters: n,
            ..Params::default()
        }
    }

    #[test]
    fn the_catalogue_is_the_seeds_and_its_sizes_lean_small() {
        let a = catalogue(&params(400));
        assert_eq!(a, catalogue(&params(400)));
        assert_eq!(a.len(), 400);
        let p = params(400);
        for c in &a {
            let len = c.centre.iter().map(|x| x * x).sum::<f32>().sqrt();
            assert!((len - 1.0).abs() < 1e-6);
            assert!(c.radius >= p.crater_radius_min && c.radius <= p.crater_radius_max);
            assert!((-1.2..=-0.2).contains(&c.floor), "{c:?}");
        }
        let mid = (p.crater_radius_min + p.crater_radius_max) / 2.0;
        let small = a.iter().filter(|c| c.radius < mid).count();
        assert!(small > 300, "{small} of 400 below the middle radius");
        let other = catalogue(&Params {
            seed: 7,
            ..params(400)
        });
        assert_ne!(a[0], other[0], "another seed, another catalogue");
    }

    /// Through the cells, and on lanes, the sum is the whole catalogue's, bit for bit.
    #[test]
    fn the_cells_and_the_lanes_sum_the_whole_catalogue() {
        let c = Craters::new(&params(400), 300.0).unwrap();
        let mut checked = 0;
        for i in 0..20000 {
            let f = i as f32;
            let v = [(0.37 * f).sin(), (0.11 * f).cos(), (0.07 * f + 1.0).sin()];
            let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            let q = v.map(|x| x / len);
            let (mut h, mut g) = (0.0f32, [0.0f32; 3]);
            for t in &c.terms {
                c.add(t, q, &mut h, &mut g);
            }
            let (h2, g2) = c.height_grad(q);
            assert_eq!(h.to_bits(), h2.to_bits(), "{q:?}");
            assert_eq!(g.map(f32::to_bits), g2.map(f32::to_bits), "{q:?}");
            checked += usize::from(h != 0.0);
        }
        assert!(checked > 1000, "{checked} points inside a crater");
    }
}
