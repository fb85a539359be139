//! The number type the noise kernels are written over: `f32` for one sample, a `Simd`
//! vector for many at once. [`Lanes<N>`] is the portable vector, a plain array whose every
//! operation is a loop over its lanes, for targets without an explicit one; `simd::x86`
//! has the explicit AVX-512 and AVX2 vectors, `simd::sse` the SSE4.1 and SSE2 (baseline) ones,
//! `simd::neon` the aarch64 one, and `Pair` runs two vectors as one. Every operation is
//! an IEEE basic operation (or a bit
//! operation: abs, compare, select, a table read), and nothing is fused except in
//! [`Real::mul_add_exact`], whose operands make the fused and the unfused result the same
//! exact number, so a lane computes exactly the bits the scalar kernel computes.

use std::ops::{Add, Mul, Neg, Sub};

/// What the kernels need of a number. Comparisons return GLSL-style masks: 1.0 or 0.0.
pub trait Real:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self>
{
    fn splat(v: f32) -> Self;
    /// `f32::floor`, bit for bit (see `floor_f32`).
    fn floor(self) -> Self;
    /// `f32::floor` for `self >= +0.0`, `+inf` and NaN, the only inputs `permute`'s floor
    /// sees (`noise::common::permute`); for negative inputs and `-0.0` a type whose exact
    /// `floor` is costly (SSE2) may return something else.
    #[inline(always)]
    fn floor_nonneg(self) -> Self {
        self.floor()
    }
    fn abs(self) -> Self;
    /// GLSL `max`/`min` (the kernels never see NaN).
    fn max(self, o: Self) -> Self;
    fn min(self, o: Self) -> Self;
    /// `self / o`, rounded once.
    fn div(self, o: Self) -> Self;
    /// Correctly rounded square root.
    fn sqrt(self) -> Self;
    /// 1.0 where `self >= o`, else 0.0.
    fn ge(self, o: Self) -> Self;
    /// 1.0 where `self > o`, else 0.0.
    fn gt(self, o: Self) -> Self;
    /// `a` where `self` (a mask from `ge`/`gt`) is 1.0, else `b`.
    fn select(self, a: Self, b: Self) -> Self;
    /// Whether some lane is not `0.0` (NaN counts as not zero; `-0.0` as zero): lets a
    /// kernel skip work whose every lane would be multiplied by zero. `true` where a type
    /// cannot tell, which only costs the skip.
    #[inline(always)]
    fn any_nonzero(self) -> bool {
        true
    }
    /// `self * a + b` for operands whose product and sum are exact (integers below 2^24,
    /// as in the hashes): one fused instruction where there is one, and then the same
    /// bits as the two rounded operations, since neither rounds.
    #[inline(always)]
    fn mul_add_exact(self, a: Self, b: Self) -> Self {
        self * a + b
    }
    /// Lane by lane, the first `K` components of entry `self` of `table`, for `self` an
    /// integer; anything else is clamped into the table first (NaN to entry 0), so every
    /// input reads inside it and every implementation reads the same entry.
    fn lookup<const K: usize>(self, table: &[[f32; 4]]) -> [Self; K];
    /// Whether the noise kernels read a corner's last hash level and gradient from their
    /// table ([`Real::lookup`]) or compute them (`variant::Computed`): the same bits.
    const TABLE_GRADIENTS: bool = true;
}

/// The entry of `table` at byte offset `offset` (16 an entry), as the vectors' table reads
/// compute it: offsets in the vector, read back as unsigned, so that no lane needs a sign
/// extension or a shift.
///
/// # Safety
/// `offset` is 16 times an index below `table.len()`.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(super) unsafe fn entry_at(table: &[[f32; 4]], offset: u32) -> *const f32 {
    // SAFETY: the caller's: the offset is inside the table.
    unsafe {
        table
            .as_ptr()
            .cast::<u8>()
            .add(offset as usize)
            .cast::<f32>()
    }
}

/// The table index `x` stands for: `x` clamped to `0..=last` (NaN to 0), truncated.
#[inline(always)]
pub(crate) fn table_index(x: f32, last: usize) -> usize {
    Real::min(Real::max(x, 0.0), last as f32) as usize
}

/// `floor(x)`, bit-identical to `f32::floor` for every input (signed zeros, NaN, infinities
/// included), in plain f32 arithmetic: round to nearest by adding and subtracting 2^23
/// (exact for |x| < 2^23; larger floats are integers already), then step down where that
/// rounded up. `f32::floor` is a libm call on x86-64 without SSE4.1, which made it the
/// kernels' main cost (about 30 calls per 3D sample); this is a few inline instructions
/// that vectorise.
#[inline(always)]
pub fn floor_f32(x: f32) -> f32 {
    const TWO_23: f32 = 8_388_608.0;
    let a = x.abs();
    let r = if a < TWO_23 {
        ((a + TWO_23) - TWO_23).copysign(x)
    } else {
        x
    };
    if r > x { r - 1.0 } else { r }
}

impl Real for f32 {
    #[inline(always)]
    fn splat(v: f32) -> Self {
        v
    }
    #[inline(always)]
    fn floor(self) -> Self {
        floor_f32(self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f32::abs(self)
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        if self > o { self } else { o }
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        if self < o { self } else { o }
    }
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        self / o
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f32::sqrt(self)
    }
    #[inline(always)]
    fn ge(self, o: Self) -> Self {
        if self >= o { 1.0 } else { 0.0 }
    }
    #[inline(always)]
    fn gt(self, o: Self) -> Self {
        if self > o { 1.0 } else { 0.0 }
    }
    #[inline(always)]
    fn select(self, a: Self, b: Self) -> Self {
        if self != 0.0 { a } else { b }
    }
    #[inline(always)]
    fn any_nonzero(self) -> bool {
        self != 0.0
    }
    #[inline(always)]
    fn lookup<const K: usize>(self, table: &[[f32; 4]]) -> [Self; K] {
        let e = table[table_index(self, table.len() - 1)];
        let mut out = [0.0; K];
        out.copy_from_slice(&e[..K]);
        out
    }
}

/// `N` samples, one per lane.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(align(64))]
pub struct Lanes<const N: usize>(pub [f32; N]);

macro_rules! unary {
    ($self:ident, |$a:ident| $e:expr) => {{
        let mut out = [0.0f32; N];
        for i in 0..N {
            let $a = $self.0[i];
            out[i] = $e;
        }
        Lanes(out)
    }};
}

macro_rules! lanewise {
    ($self:ident, $o:ident, |$a:ident, $b:ident| $e:expr) => {{
        let mut out = [0.0f32; N];
        for i in 0..N {
            let ($a, $b) = ($self.0[i], $o.0[i]);
            out[i] = $e;
        }
        Lanes(out)
    }};
}

impl<const N: usize> Add for Lanes<N> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        lanewise!(self, o, |a, b| a + b)
    }
}
impl<const N: usize> Sub for Lanes<N> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        lanewise!(self, o, |a, b| a - b)
    }
}
impl<const N: usize> Mul for Lanes<N> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        lanewise!(self, o, |a, b| a * b)
    }
}
impl<const N: usize> Neg for Lanes<N> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        unary!(self, |a| -a)
    }
}

impl<const N: usize> Real for Lanes<N> {
    #[inline(always)]
    fn splat(v: f32) -> Self {
        Lanes([v; N])
    }
    /// [`floor_f32`]: a few exact operations that need no rounding instruction.
    #[inline(always)]
    fn floor(self) -> Self {
        unary!(self, |a| floor_f32(a))
    }
    #[inline(always)]
    fn abs(self) -> Self {
        unary!(self, |a| a.abs())
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        lanewise!(self, o, |a, b| if a > b { a } else { b })
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        lanewise!(self, o, |a, b| if a < b { a } else { b })
    }
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        lanewise!(self, o, |a, b| a / b)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        unary!(self, |a| a.sqrt())
    }
    #[inline(always)]
    fn ge(self, o: Self) -> Self {
        lanewise!(self, o, |a, b| if a >= b { 1.0 } else { 0.0 })
    }
    #[inline(always)]
    fn gt(self, o: Self) -> Self {
        lanewise!(self, o, |a, b| if a > b { 1.0 } else { 0.0 })
    }
    #[inline(always)]
    fn select(self, a: Self, b: Self) -> Self {
        let mut out = [0.0f32; N];
        for i in 0..N {
            out[i] = if self.0[i] != 0.0 { a.0[i] } else { b.0[i] };
        }
        Lanes(out)
    }
    #[inline(always)]
    fn any_nonzero(self) -> bool {
        self.0.iter().any(|&a| a != 0.0)
    }
    #[inline(always)]
    fn lookup<const K: usize>(self, table: &[[f32; 4]]) -> [Self; K] {
        let mut out = [Lanes([0.0; N]); K];
        for l in 0..N {
            let e = table[table_index(self.0[l], table.len() - 1)];
            for k in 0..K {
                out[k].0[l] = e[k];
            }
        }
        out
    }
}

/// The most lanes any [`Simd`] type has.
pub(crate) const MAX_LANES: usize = 32;

/// `[V::load(columns[0], i), ...]`, written as a loop: an array `map`'s closure does not
/// inherit the instruction set of the function it ends up in, so the SIMD calls inside it
/// would stay calls (`perf` put 3.4% of a 1024-segment frame in `_mm512_loadu_ps`
/// alone). Kernels use these helpers, not
/// `map`, on vectors.
#[inline(always)]
pub(crate) fn load_each<V: Simd, const K: usize>(columns: [&[f32]; K], i: usize) -> [V; K] {
    let mut out = [V::splat(0.0); K];
    for k in 0..K {
        out[k] = V::load(columns[k], i);
    }
    out
}

/// `[R::splat(v[0]), ...]` (see [`load_each`]).
#[inline(always)]
pub(crate) fn splat_each<R: Real, const K: usize>(v: [f32; K]) -> [R; K] {
    let mut out = [R::splat(0.0); K];
    for k in 0..K {
        out[k] = R::splat(v[k]);
    }
    out
}

/// `[v[0].to_array(), ...]` (see [`load_each`]).
#[inline(always)]
pub(crate) fn to_arrays<V: Simd, const K: usize>(v: [V; K]) -> [[f32; MAX_LANES]; K] {
    let mut out = [[0.0; MAX_LANES]; K];
    for k in 0..K {
        out[k] = v[k].to_array();
    }
    out
}

/// A vector of lanes that the batch paths run the kernels on: [`Lanes`] (portable), an
/// explicit vector (`simd::x86`, `simd::neon`, `simd::wasm`) or a [`Pair`]. Every implementation
/// computes, lane by lane, exactly the bits of the `f32` implementation of [`Real`].
/// Implementations give the full-width load and store; the padded forms for a slice's
/// tail are built on them here.
pub(crate) trait Simd: Real {
    /// How many samples one value holds (at most [`MAX_LANES`]).
    const LANES: usize;
    /// The vector of `src`, which holds exactly [`Simd::LANES`] elements.
    fn from_slice(src: &[f32]) -> Self;
    /// Writes the lanes to `dst`, which holds exactly [`Simd::LANES`] elements.
    fn write_to(self, dst: &mut [f32]);
    /// The vector whose lane `l` is `f(l)`.
    #[inline(always)]
    fn from_fn(mut f: impl FnMut(usize) -> f32) -> Self {
        let mut a = [0.0f32; MAX_LANES];
        for (l, v) in a[..Self::LANES].iter_mut().enumerate() {
            *v = f(l);
        }
        Self::from_slice(&a[..Self::LANES])
    }
    /// The lanes, in the first [`Simd::LANES`] elements.
    #[inline(always)]
    fn to_array(self) -> [f32; MAX_LANES] {
        let mut a = [0.0f32; MAX_LANES];
        self.write_to(&mut a[..Self::LANES]);
        a
    }
    /// Lanes `start..start + LANES` of `src`; past its end, the last element again (the
    /// batch paths pad a short tail so every lane computes something valid).
    #[inline(always)]
    fn load(src: &[f32], start: usize) -> Self {
        match src.get(start..start + Self::LANES) {
            Some(full) => Self::from_slice(full),
            None => {
                let last = src.len() - 1;
                Self::from_fn(|l| src[(start + l).min(last)])
            }
        }
    }
    /// Writes the lanes that fall inside `dst` from `start` on.
    #[inline(always)]
    fn store(self, dst: &mut [f32], start: usize) {
        let n = Self::LANES.min(dst.len() - start);
        if n == Self::LANES {
            self.write_to(&mut dst[start..start + n]);
        } else {
            dst[start..start + n].copy_from_slice(&self.to_array()[..n]);
        }
    }
    /// Writes the points `(v[0], v[1], v[2])` of lanes `0..dst.len()` (at most
    /// [`Simd::LANES`]) to `dst`: structure of arrays to array of structures.
    #[inline(always)]
    fn write_points(v: [Self; 3], dst: &mut [[f32; 3]]) {
        let [x, y, z] = [v[0].to_array(), v[1].to_array(), v[2].to_array()];
        for (l, d) in dst.iter_mut().enumerate() {
            *d = [x[l], y[l], z[l]];
        }
    }
    /// Writes a mask's lanes `0..dst.len()` (at most [`Simd::LANES`]), 1.0 or 0.0, as the
    /// bytes 1 or 0.
    #[inline(always)]
    fn write_flags(self, dst: &mut [u8]) {
        let a = self.to_array();
        for (l, d) in dst.iter_mut().enumerate() {
            *d = a[l] as u8;
        }
    }
}

impl<const N: usize> Simd for Lanes<N> {
    const LANES: usize = N;
    #[inline(always)]
    fn from_slice(src: &[f32]) -> Self {
        let mut out = [0.0f32; N];
        out.copy_from_slice(src);
        Lanes(out)
    }
    #[inline(always)]
    fn write_to(self, dst: &mut [f32]) {
        dst.copy_from_slice(&self.0);
    }
}

/// `[e(0), e(1), ..]` for a literal length: the expression written out once per element.
/// (`array::map` and closures are not reliably inlined into the instruction-set functions
/// of `batch`, which would leave the lanes scalar.)
macro_rules! arr {
    (2, |$k:ident| $e:expr) => {
        [
            {
                let $k = 0;
                $e
            },
            {
                let $k = 1;
                $e
            },
        ]
    };
    (3, |$k:ident| $e:expr) => {
        [
            {
                let $k = 0;
                $e
            },
            {
                let $k = 1;
                $e
            },
            {
                let $k = 2;
                $e
            },
        ]
    };
    (4, |$k:ident| $e:expr) => {
        [
            {
                let $k = 0;
                $e
            },
            {
                let $k = 1;
                $e
            },
            {
                let $k = 2;
                $e
            },
            {
                let $k = 3;
                $e
            },
        ]
    };
    (5, |$k:ident| $e:expr) => {
        [
            {
                let $k = 0;
                $e
            },
            {
                let $k = 1;
                $e
            },
            {
                let $k = 2;
                $e
            },
            {
                let $k = 3;
                $e
            },
            {
                let $k = 4;
                $e
            },
        ]
    };
}
pub(crate) use arr;

/// Two vectors run as one: every operation on both halves, one after the other, so that
/// the two halves' dependency chains interleave.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Pair<V>(pub V, pub V);

impl<V: Real> Add for Pair<V> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Pair(self.0 + o.0, self.1 + o.1)
    }
}
impl<V: Real> Sub for Pair<V> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Pair(self.0 - o.0, self.1 - o.1)
    }
}
impl<V: Real> Mul for Pair<V> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Pair(self.0 * o.0, self.1 * o.1)
    }
}
impl<V: Real> Neg for Pair<V> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Pair(-self.0, -self.1)
    }
}

macro_rules! pair_unary {
    ($($f:ident),*) => {$(
        #[inline(always)]
        fn $f(self) -> Self {
            Pair(self.0.$f(), self.1.$f())
        }
    )*};
}
macro_rules! pair_binary {
    ($($f:ident),*) => {$(
        #[inline(always)]
        fn $f(self, o: Self) -> Self {
            Pair(self.0.$f(o.0), self.1.$f(o.1))
        }
    )*};
}

impl<V: Real> Real for Pair<V> {
    const TABLE_GRADIENTS: bool = V::TABLE_GRADIENTS;
    #[inline(always)]
    fn splat(v: f32) -> Self {
        Pair(V::splat(v), V::splat(v))
    }
    pair_unary!(floor, floor_nonneg, abs, sqrt);
    pair_binary!(max, min, div, ge, gt);
    #[inline(always)]
    fn select(self, a: Self, b: Self) -> Self {
        Pair(self.0.select(a.0, b.0), self.1.select(a.1, b.1))
    }
    #[inline(always)]
    fn any_nonzero(self) -> bool {
        self.0.any_nonzero() || self.1.any_nonzero()
    }
    #[inline(always)]
    fn mul_add_exact(self, a: Self, b: Self) -> Self {
        Pair(
            self.0.mul_add_exact(a.0, b.0),
            self.1.mul_add_exact(a.1, b.1),
        )
    }
    #[inline(always)]
    fn lookup<const K: usize>(self, table: &[[f32; 4]]) -> [Self; K] {
        let a: [V; K] = self.0.lookup(table);
        let b: [V; K] = self.1.lookup(table);
        let mut out = [Self::splat(0.0); K];
        for k in 0..K {
            out[k] = Pair(a[k], b[k]);
        }
        out
    }
}

impl<V: Simd> Simd for Pair<V> {
    const LANES: usize = 2 * V::LANES;
    #[inline(always)]
    fn from_slice(src: &[f32]) -> Self {
        const { assert!(2 * V::LANES <= MAX_LANES) };
        let (a, b) = src.split_at(V::LANES);
        Pair(V::from_slice(a), V::from_slice(b))
    }
    #[inline(always)]
    fn write_to(self, dst: &mut [f32]) {
        let (a, b) = dst.split_at_mut(V::LANES);
        self.0.write_to(a);
        self.1.write_to(b);
    }
    #[inline(always)]
    fn write_points(v: [Self; 3], dst: &mut [[f32; 3]]) {
        let (a, b) = dst.split_at_mut(V::LANES.min(dst.len()));
        V::write_points([v[0].0, v[1].0, v[2].0], a);
        if !b.is_empty() {
            V::write_points([v[0].1, v[1].1, v[2].1], b);
        }
    }
    #[inline(always)]
    fn write_flags(self, dst: &mut [u8]) {
        let (a, b) = dst.split_at_mut(V::LANES.min(dst.len()));
        self.0.write_flags(a);
        if !b.is_empty() {
            self.1.write_flags(b);
        }
    }
}
