//! The noise kernels' variants: one computation, several instruction mixes, the same bits.
//!
//! A [`Variant`] picks, for the kernels that `super::dispatch_variant` runs:
//! - its [`Width`]: a `Pair` of registers a value (two independent chains of
//!   dependent operations, interleaved: more work in flight, more spills) or one register;
//! - its [`Gradients`]: the last hash level and the corner's gradient read from a table of
//!   the 580 inputs the hash can see (`noise::common::hash_table`; each lane's entry is one
//!   load, and a transpose turns the lanes' entries into components), or computed as the
//!   original does (`permute`, then the gradient: about 20 more vector operations a
//!   corner, and no memory access). Which wins depends on the core's loads and shuffles
//!   against its arithmetic, so neither wins everywhere.
//!
//! Every operation of every variant is the IEEE operation the scalar kernel performs, and
//! the table holds the scalar kernel's own results, so every variant gives the scalar
//! kernel's bits (the batch tests run each one on every instruction set).
//! `noise::choice` picks one per instruction set and kernel on this host.

use super::lanes::{Real, Simd};
use crate::keyword::keyword_enum;
use std::ops::{Add, Mul, Neg, Sub};

/// How many registers a kernel's value spans.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Width {
    /// Two registers run as one value.
    Pair,
    /// One register.
    Single,
}

keyword_enum!(Width { Pair = "pair", Single = "single" });

/// Where the noise kernels take a corner's last hash level and gradient from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Gradients {
    /// Read from the permutation and gradient tables.
    Table,
    /// Computed in the lanes.
    Computed,
}

keyword_enum!(Gradients { Table = "table", Computed = "computed" });

/// One way of running the noise kernels; every one gives the same bits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Variant {
    pub width: Width,
    pub gradients: Gradients,
}

impl Variant {
    /// What the kernels ran before variants existed, and what the other lane computations
    /// (the cloud cut, the colours) always run.
    pub(crate) const DEFAULT: Variant = Variant {
        width: Width::Pair,
        gradients: Gradients::Table,
    };

    /// Every variant.
    pub const ALL: [Variant; 4] = [
        Variant::DEFAULT,
        Variant {
            width: Width::Pair,
            gradients: Gradients::Computed,
        },
        Variant {
            width: Width::Single,
            gradients: Gradients::Table,
        },
        Variant {
            width: Width::Single,
            gradients: Gradients::Computed,
        },
    ];

    /// `pair-table`, `single-computed`, ...: the name `planet bench` prints and
    /// `LITTLE_PLANET_KERNEL` takes.
    pub fn name(self) -> String {
        format!("{}-{}", self.width, self.gradients)
    }
}

impl std::fmt::Display for Variant {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.name())
    }
}

impl std::str::FromStr for Variant {
    type Err = String;
    fn from_str(s: &str) -> Result<Variant, String> {
        let (w, g) = s.split_once('-').unwrap_or((s, ""));
        match (w.parse(), g.parse()) {
            (Ok(width), Ok(gradients)) => Ok(Variant { width, gradients }),
            _ => Err(format!(
                "one of {}",
                Variant::ALL.map(Variant::name).join(", ")
            )),
        }
    }
}

/// `V` with the noise kernels' gradients computed instead of read ([`Gradients::Computed`]):
/// every operation is `V`'s.
// wasm32 runs the default variant only.
#[cfg_attr(target_arch = "wasm32", allow(dead_code))]
#[derive(Clone, Copy, Debug)]
pub(crate) struct Computed<V>(pub V);

impl<V: Real> Add for Computed<V> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Computed(self.0 + o.0)
    }
}
impl<V: Real> Sub for Computed<V> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Computed(self.0 - o.0)
    }
}
impl<V: Real> Mul for Computed<V> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Computed(self.0 * o.0)
    }
}
impl<V: Real> Neg for Computed<V> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Computed(-self.0)
    }
}

macro_rules! forward {
    (unary $($f:ident),*) => {$(
        #[inline(always)]
        fn $f(self) -> Self {
            Computed(self.0.$f())
        }
    )*};
    (binary $($f:ident),*) => {$(
        #[inline(always)]
        fn $f(self, o: Self) -> Self {
            Computed(self.0.$f(o.0))
        }
    )*};
}

impl<V: Real> Real for Computed<V> {
    const TABLE_GRADIENTS: bool = false;
    #[inline(always)]
    fn splat(v: f32) -> Self {
        Computed(V::splat(v))
    }
    forward!(unary floor, floor_nonneg, abs, sqrt);
    forward!(binary max, min, div, ge, gt);
    #[inline(always)]
    fn select(self, a: Self, b: Self) -> Self {
        Computed(self.0.select(a.0, b.0))
    }
    #[inline(always)]
    fn any_nonzero(self) -> bool {
        self.0.any_nonzero()
    }
    #[inline(always)]
    fn mul_add_exact(self, a: Self, b: Self) -> Self {
        Computed(self.0.mul_add_exact(a.0, b.0))
    }
    #[inline(always)]
    fn lookup<const K: usize>(self, table: &[[f32; 4]]) -> [Self; K] {
        self.0.lookup(table).map(Computed)
    }
}

impl<V: Simd> Simd for Computed<V> {
    const LANES: usize = V::LANES;
    #[inline(always)]
    fn from_slice(src: &[f32]) -> Self {
        Computed(V::from_slice(src))
    }
    #[inline(always)]
    fn write_to(self, dst: &mut [f32]) {
        self.0.write_to(dst)
    }
    #[inline(always)]
    fn write_points(v: [Self; 3], dst: &mut [[f32; 3]]) {
        V::write_points(v.map(|c| c.0), dst)
    }
    #[inline(always)]
    fn write_flags(self, dst: &mut [u8]) {
        self.0.write_flags(dst)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse_back() {
        for v in Variant::ALL {
            assert_eq!(v.name().parse::<Variant>(), Ok(v));
        }
        let e = "pair".parse::<Variant>().unwrap_err();
        assert!(e.contains("single-computed"), "{e}");
    }
}
