//! Walking a cut's triangles a chunk at a time: read from the index buffer, or computed
//! from the UV grid, whose runs of cells wholly outside or inside the kept part are
//! classified a word of flags at a time.

use crate::sphere::UvGrid;

/// Triangles per chunk of the passes over triangles (about: a chunk of the UV grid is
/// whole rows).
pub(super) const TRIANGLE_CHUNK: usize = 8192;

/// The triangles of a cut, walked a chunk at a time: read from the index buffer, or
/// computed from the UV grid.
#[derive(Clone, Copy)]
pub(super) struct Triangles<'a> {
    pub(super) indices: &'a [u32],
    pub(super) grid: Option<UvGrid>,
}

impl Triangles<'_> {
    /// Rows of the grid per chunk.
    pub(super) fn grid_rows(&self) -> u32 {
        let width = self.grid.map_or(1, |g| g.width) as usize;
        (TRIANGLE_CHUNK / (2 * width)).max(1) as u32
    }

    pub(super) fn chunk_count(&self) -> usize {
        match self.grid {
            Some(g) => g.height.div_ceil(self.grid_rows()) as usize,
            None => self.indices.len().div_ceil(3 * TRIANGLE_CHUNK),
        }
    }

    /// Calls `f` with chunk `c`'s triangles that have a corner inside (and maybe others),
    /// in order. On the grid, runs of `SKIP` cells are classified by reading their
    /// corners' flags a word at a time: a run with no corner inside is passed over (most of
    /// the sphere is clear sky), and a run with every corner inside is visited whole, for
    /// the callers' shortcuts.
    #[inline(always)]
    pub(super) fn for_each_touching(&self, c: usize, inside: &[u8], mut f: impl FnMut(Visit)) {
        match self.grid {
            Some(g) => {
                let rows = self.grid_rows();
                let start = c as u32 * rows;
                for row in start..(start + rows).min(g.height) {
                    let (top, bottom) = (g.vertex(row, 0), g.vertex(row + 1, 0));
                    let mut column = 0;
                    while column < g.width {
                        let run = SKIP.min(g.width - column);
                        let (t, b) = ((top + column) as usize, (bottom + column) as usize);
                        if run == SKIP {
                            let (wt, wb) = (word(inside, t), word(inside, b));
                            let ends = inside[t + SKIP as usize] + inside[b + SKIP as usize];
                            if wt | wb == 0 && ends == 0 {
                                column += run;
                                continue;
                            }
                            if wt & wb == ONES && ends == 2 {
                                f(Visit::Full(FullRun {
                                    top: top + column,
                                    bottom: bottom + column,
                                    upper: row != 0,
                                    lower: row != g.height - 1,
                                }));
                                column += run;
                                continue;
                            }
                        }
                        g.for_each_triangle_in(row, column..column + run, |t| {
                            f(Visit::Triangle(t))
                        });
                        column += run;
                    }
                }
            }
            None => {
                let start = c * 3 * TRIANGLE_CHUNK;
                let end = (start + 3 * TRIANGLE_CHUNK).min(self.indices.len());
                for t in self.indices[start..end].chunks_exact(3) {
                    f(Visit::Triangle([t[0], t[1], t[2]]));
                }
            }
        }
    }
}

/// What [`Triangles::for_each_touching`] visits.
pub(super) enum Visit {
    Triangle([u32; 3]),
    Full(FullRun),
}

/// A run of `SKIP` grid cells with every corner inside: the top corners are vertices
/// `top..=top + SKIP`, the bottom ones `bottom..=bottom + SKIP`, and each cell has its
/// upper and lower triangle where the row has them (see `UvGrid::for_each_triangle_in`).
#[derive(Clone, Copy)]
pub(super) struct FullRun {
    pub(super) top: u32,
    pub(super) bottom: u32,
    pub(super) upper: bool,
    pub(super) lower: bool,
}

impl FullRun {
    pub(super) fn triangle_count(&self) -> usize {
        SKIP as usize * (self.upper as usize + self.lower as usize)
    }

    /// The corners its triangles use: `(top, bottom)` ranges (a row without upper
    /// triangles leaves out the last top corner, one without lower ones the first
    /// bottom corner).
    pub(super) fn used(&self) -> (std::ops::Range<u32>, std::ops::Range<u32>) {
        let k = SKIP + 1;
        let top = self.top..self.top + k - !self.upper as u32;
        let bottom = self.bottom + !self.lower as u32..self.bottom + k;
        (top, bottom)
    }
}

/// Eight inside flags.
pub(super) const ONES: u64 = 0x0101_0101_0101_0101;

/// Cells of a grid row whose corner flags are read at once: a row's run of 9 top and 9
/// bottom corners is two 8-byte words and two bytes.
pub(super) const SKIP: u32 = 8;

/// The 8 bytes of `v` from `i`, as one word.
#[inline(always)]
pub(super) fn word(v: &[u8], i: usize) -> u64 {
    u64::from_ne_bytes(v[i..i + 8].try_into().expect("8 bytes"))
}
