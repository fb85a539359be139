//! Pass 1's first half: which side of the limit the field's level lies on, at every
//! vertex.
//!
//! Evaluating the level everywhere is most of a cut's cost, and most vertices are far from
//! the iso-line. On a UV grid whose field has a Taylor bound ([`IsoSurface::level_taylor`]),
//! every `ANCHOR_ROWS`-th row (the anchors) is evaluated with the level's gradient, and a
//! vertex of any other row is decided by the first-order expansion about the vertex of the
//! same column on its nearest anchor row: where the expansion clears the limit by more
//! than the bound on its remainder, the level is on the expansion's side. Only the
//! vertices that test leaves open, near the iso-line, are evaluated. The bound holds by
//! the noise's construction (see `noise::SNOISE4_TAYLOR`), so the flags are those of
//! evaluating the level at every vertex, and the cut is unchanged
//! (`anchored_flags_are_the_evaluated_flags` checks it).
//!
//! `ANCHOR_ROWS` was tuned on the default clouds (PERFORMANCE.md, "The viewer's frame
//! under 20 ms").

use super::IsoSurface;
use crate::simd::{LaneFn, MAX_LANES, Simd, dispatch, gather_each, load_each};
use crate::sphere::UvGrid;
use rayon::prelude::*;

/// Rows per anchor row.
const ANCHOR_ROWS: u32 = 8;

/// Vertices per parallel run of the exact levels.
const LEVEL_RUN: usize = 2048;

/// A bound on the remainder of a level's first-order Taylor expansion: for unit
/// directions `u` and `c`, `|level(u) - level(c) - grad(c) . (u - c)|` is at most
/// `quadratic d^2 + linear d + constant` with `d = |u - c|`. The linear and constant
/// terms allow for fields that are not smooth everywhere (the 4D simplex noise has small
/// jumps at its simplices' faces) and for rounding.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct TaylorBound {
    pub quadratic: f32,
    pub linear: f32,
    pub constant: f32,
}

/// The anchor rows' levels and gradients, kept between cuts.
#[derive(Default)]
pub(super) struct LevelScratch {
    value: Vec<f32>,
    grad: [Vec<f32>; 3],
}

/// Sets `inside[v]` to 1 where the field's level at vertex `v` is at least `limit`, else
/// 0. `columns` are the vertices' direction components; `grid` the UV grid they lie on,
/// if they do. Returns how many levels were evaluated.
pub(super) fn inside_flags<F: IsoSurface>(
    field: &F,
    columns: &[Vec<f32>; 3],
    grid: Option<UvGrid>,
    limit: f32,
    scratch: &mut LevelScratch,
    inside: &mut Vec<u8>,
) -> usize {
    let n = columns[0].len();
    inside.resize(n, 0);
    match (grid, field.level_taylor()) {
        (Some(grid), Some(bound))
            if grid.height >= 2 * ANCHOR_ROWS
                && grid.vertex(grid.height, grid.width) as usize + 1 == n =>
        {
            let grid = GridRows { columns, grid };
            anchored(field, grid, limit, bound, scratch, inside)
        }
        _ => exact(field, columns.each_ref().map(|c| &c[..]), limit, inside),
    }
}

/// The vertices' direction components, by row of their UV grid.
#[derive(Clone, Copy)]
struct GridRows<'a> {
    columns: &'a [Vec<f32>; 3],
    grid: UvGrid,
}

impl<'a> GridRows<'a> {
    /// The first `len` vertices of row `r` (the south pole's are its columns 1..=w).
    fn row(&self, r: u32, len: usize) -> [&'a [f32]; 3] {
        let start = self.grid.vertex(r, (r == self.grid.height) as u32) as usize;
        self.columns.each_ref().map(|c| &c[start..start + len])
    }
}

/// The flags on a UV grid: the anchor rows evaluated with their gradients, every other row
/// decided from its nearest anchor where the Taylor bound allows, and evaluated where not.
fn anchored<F: IsoSurface>(
    field: &F,
    grid: GridRows<'_>,
    limit: f32,
    bound: TaylorBound,
    scratch: &mut LevelScratch,
    inside: &mut [u8],
) -> usize {
    let (w, h) = (grid.grid.width as usize, grid.grid.height);
    // Rows 0 and h (the poles) have w vertices, rows 1..h the w + 1 of a full circle.
    let mut lengths = vec![w + 1; h as usize + 1];
    lengths[0] = w;
    lengths[h as usize] = w;
    let mut rows = super::split_lengths(inside, &lengths);
    let anchors: Vec<u32> = (1..h)
        .filter(|&r| (r - 1) % ANCHOR_ROWS == 0 || r == h - 1)
        .collect();
    evaluate_anchors(field, grid, &anchors, limit, scratch, &mut rows);
    certify_rows(field, grid, &anchors, limit, bound, scratch, rows)
}

/// The anchor rows' flags, levels and gradients (into `scratch`), one row per task.
fn evaluate_anchors<F: IsoSurface>(
    field: &F,
    grid: GridRows<'_>,
    anchors: &[u32],
    limit: f32,
    scratch: &mut LevelScratch,
    rows: &mut [&mut [u8]],
) {
    let stride = grid.grid.width as usize + 1;
    let LevelScratch { value, grad } = scratch;
    value.resize(anchors.len() * stride, 0.0);
    for g in grad.iter_mut() {
        g.resize(anchors.len() * stride, 0.0);
    }
    let [gx, gy, gz] = grad;
    let mut anchor_rows: Vec<&mut [u8]> = Vec::with_capacity(anchors.len());
    let mut k = 0;
    for (r, row) in rows.iter_mut().enumerate() {
        if anchors.get(k) == Some(&(r as u32)) {
            anchor_rows.push(row);
            k += 1;
        }
    }
    anchor_rows
        .into_par_iter()
        .zip(value.par_chunks_mut(stride))
        .zip(gx.par_chunks_mut(stride))
        .zip(gy.par_chunks_mut(stride))
        .zip(gz.par_chunks_mut(stride))
        .zip(anchors.par_iter())
        .for_each(|(((((inside, value), gx), gy), gz), &r)| {
            dispatch(AnchorRun {
                field,
                columns: grid.row(r, stride),
                limit,
                inside,
                value,
                grad: [gx, gy, gz],
            })
        });
}

/// Every other row's flags: the poles evaluated, the rest certified from the nearest
/// anchor row and their open vertices evaluated. How many levels were evaluated, the
/// anchors' included.
fn certify_rows<F: IsoSurface>(
    field: &F,
    grid: GridRows<'_>,
    anchors: &[u32],
    limit: f32,
    bound: TaylorBound,
    scratch: &LevelScratch,
    rows: Vec<&mut [u8]>,
) -> usize {
    let h = grid.grid.height;
    let stride = grid.grid.width as usize + 1;
    let (value, grad) = (&scratch.value[..], scratch.grad.each_ref().map(|g| &g[..]));
    let nearest = |r: u32| {
        let below = anchors.partition_point(|&a| a <= r) - 1;
        match anchors.get(below + 1) {
            Some(&up) if up - r < r - anchors[below] => below + 1,
            _ => below,
        }
    };
    rows.into_par_iter()
        .enumerate()
        .map_init(Vec::new, |open, (r, inside)| {
            let r = r as u32;
            if r == 0 || r == h {
                return exact(field, grid.row(r, inside.len()), limit, inside);
            }
            if anchors.binary_search(&r).is_ok() {
                return stride;
            }
            let a = nearest(r);
            let slot = a * stride..(a + 1) * stride;
            open.clear();
            dispatch(CertifyRun {
                columns: grid.row(r, stride),
                anchor: grid.row(anchors[a], stride),
                value: &value[slot.clone()],
                grad: grad.map(|g| &g[slot.clone()]),
                limit,
                bound,
                inside,
                open,
            });
            dispatch(OpenRun {
                field,
                columns: grid.row(r, stride),
                ids: open,
                limit,
                inside,
            });
            open.len()
        })
        .sum()
}

/// The flags of `inside`, whose vertices' directions are `columns`, by evaluating every
/// level.
fn exact<F: IsoSurface>(field: &F, columns: [&[f32]; 3], limit: f32, inside: &mut [u8]) -> usize {
    inside
        .par_chunks_mut(LEVEL_RUN)
        .enumerate()
        .for_each(|(c, inside)| {
            let start = c * LEVEL_RUN;
            dispatch(LevelRun {
                field,
                columns: columns.map(|col| &col[start..start + inside.len()]),
                limit,
                inside,
            })
        });
    inside.len()
}

/// Writes the flags of lanes `i..` from `reached` (1.0 or 0.0 a lane).
#[inline(always)]
fn put_flags<V: Simd>(inside: &mut [u8], i: usize, reached: V) {
    let end = (i + V::LANES).min(inside.len());
    reached.write_flags(&mut inside[i..end]);
}

/// The field's level at a run of vertices, and whether it reaches the limit, in lanes.
struct LevelRun<'a, F> {
    field: &'a F,
    columns: [&'a [f32]; 3],
    limit: f32,
    inside: &'a mut [u8],
}

impl<F: IsoSurface> LaneFn for LevelRun<'_, F> {
    type Output = ();
    #[inline(always)]
    fn call<V: Simd>(self) {
        let mut i = 0;
        while i < self.inside.len() {
            let level = self.field.level(load_each::<V, 3>(self.columns, i));
            put_flags(self.inside, i, level.ge(V::splat(self.limit)));
            i += V::LANES;
        }
    }
}

/// An anchor row: the level and its gradient at each vertex, and the flags.
struct AnchorRun<'a, F> {
    field: &'a F,
    columns: [&'a [f32]; 3],
    limit: f32,
    inside: &'a mut [u8],
    value: &'a mut [f32],
    grad: [&'a mut [f32]; 3],
}

impl<F: IsoSurface> LaneFn for AnchorRun<'_, F> {
    type Output = ();
    #[inline(always)]
    fn call<V: Simd>(self) {
        let [gx, gy, gz] = self.grad;
        let mut i = 0;
        while i < self.inside.len() {
            let (level, g) = self.field.level_grad(load_each::<V, 3>(self.columns, i));
            level.store(self.value, i);
            g[0].store(gx, i);
            g[1].store(gy, i);
            g[2].store(gz, i);
            put_flags(self.inside, i, level.ge(V::splat(self.limit)));
            i += V::LANES;
        }
    }
}

/// A row decided from its anchor row where the Taylor bound allows; the columns it leaves
/// open go to `open`.
struct CertifyRun<'a> {
    columns: [&'a [f32]; 3],
    anchor: [&'a [f32]; 3],
    value: &'a [f32],
    grad: [&'a [f32]; 3],
    limit: f32,
    bound: TaylorBound,
    inside: &'a mut [u8],
    open: &'a mut Vec<u32>,
}

impl LaneFn for CertifyRun<'_> {
    type Output = ();
    #[inline(always)]
    fn call<V: Simd>(self) {
        let n = self.inside.len();
        let b = self.bound;
        let (q, l, k) = (
            V::splat(b.quadratic),
            V::splat(b.linear),
            V::splat(b.constant),
        );
        let mut i = 0;
        while i < n {
            let u: [V; 3] = load_each(self.columns, i);
            let c: [V; 3] = load_each(self.anchor, i);
            let g: [V; 3] = load_each(self.grad, i);
            let d = [u[0] - c[0], u[1] - c[1], u[2] - c[2]];
            let d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
            let slack = q * d2 + l * d2.sqrt() + k;
            let ahead = V::load(self.value, i) - V::splat(self.limit)
                + (g[0] * d[0] + g[1] * d[1] + g[2] * d[2]);
            let above = ahead.gt(slack);
            put_flags(self.inside, i, above);
            // Open: neither side cleared (most runs have none).
            let mut open = [0u8; MAX_LANES];
            let k = V::LANES.min(n - i);
            (V::splat(1.0) - above - (-ahead).gt(slack)).write_flags(&mut open[..k]);
            if open
                .chunks_exact(8)
                .any(|w| u64::from_ne_bytes(w.try_into().unwrap()) != 0)
            {
                let ids = (0..k).filter(|&j| open[j] != 0);
                self.open.extend(ids.map(|j| (i + j) as u32));
            }
            i += V::LANES;
        }
    }
}

/// The open vertices of a row, evaluated: their columns gathered into lanes.
struct OpenRun<'a, F> {
    field: &'a F,
    columns: [&'a [f32]; 3],
    ids: &'a [u32],
    limit: f32,
    inside: &'a mut [u8],
}

impl<F: IsoSurface> LaneFn for OpenRun<'_, F> {
    type Output = ();
    #[inline(always)]
    fn call<V: Simd>(self) {
        let n = self.ids.len();
        let mut i = 0;
        while i < n {
            let id = |l: usize| self.ids[(i + l).min(n - 1)];
            let dir: [V; 3] = gather_each(self.columns, id);
            let reached = self.field.level(dir).ge(V::splat(self.limit)).to_array();
            for (j, &r) in reached.iter().enumerate().take(V::LANES.min(n - i)) {
                self.inside[id(j) as usize] = r as u8;
            }
            i += V::LANES;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Params;
    use crate::params::SphereKind;
    use crate::shells::CloudField;
    use crate::sphere::BaseSphere;

    /// The flags decided from the anchor rows are those of evaluating every level, on
    /// the default clouds and on fields made to stress the bound (the roughest
    /// variation, a loop's fade, a seed, limits near the noise's extremes).
    #[test]
    fn anchored_flags_are_the_evaluated_flags() {
        let base = BaseSphere::new(SphereKind::Uv, 512);
        let mut evaluated_default = 0;
        for (case, (variation, period, seed, limit, time)) in [
            (0.007, 0.0, 0, 0.25, 0.0),
            (0.007, 0.0, 0, 0.25, 17.25),
            (0.02, 0.0, 0, 0.25, 3.0),
            (0.001, 0.0, 0, -0.1, 3.0),
            (0.007, 16.0, 0, 0.25, 9.0),
            (0.007, 0.0, 7, 0.25, 5.0),
            (0.007, 0.0, 0, 0.85, 1.0),
            (0.007, 0.0, 0, -0.85, 1.0),
        ]
        .into_iter()
        .enumerate()
        {
            let mut p = Params::default();
            (p.cloud_variation, p.loop_period, p.seed, p.time) = (variation, period, seed, time);
            let field = CloudField::new(&p);
            let columns = base.dir_columns();
            let (mut anchored, mut evaluated) = (Vec::new(), Vec::new());
            let mut scratch = LevelScratch::default();
            let count = inside_flags(
                &field,
                columns,
                base.grid,
                limit,
                &mut scratch,
                &mut anchored,
            );
            exact(&field, columns.each_ref().map(|c| &c[..]), limit, {
                evaluated.resize(anchored.len(), 0);
                &mut evaluated
            });
            let differ = anchored
                .iter()
                .zip(&evaluated)
                .filter(|(a, b)| a != b)
                .count();
            assert_eq!(differ, 0, "case {case}: {differ} flags differ");
            assert!(
                evaluated.contains(&1) || limit > 0.8,
                "case {case}: no clouds"
            );
            if case == 0 {
                evaluated_default = count;
            }
        }
        // The point of it: the default clouds evaluate under a third of their levels.
        let n = base.vertex_count();
        assert!(
            evaluated_default * 3 < n,
            "evaluated {evaluated_default} of {n} levels"
        );
    }
}
