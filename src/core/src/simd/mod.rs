//! The SIMD layer every per-vertex computation runs on: the [`Real`] number trait (one
//! point, or N lanes), the `Simd` vectors, and the run-time choice of instruction set.
//!
//! Kernels are generic over [`Real`]; `dispatch` runs a `LaneFn` on a `Simd` vector
//! inside a function compiled for the best instruction set the CPU has (chosen once, at
//! run time): on x86-64 explicit AVX-512 or AVX2 + FMA vectors (`x86`), or SSE4.1 or SSE2
//! vectors (`sse`) without AVX2; on aarch64 explicit NEON vectors (`neon`); on WebAssembly
//! with `simd128` explicit `v128` vectors (`wasm`); each run in pairs. Other targets run the
//! portable [`Lanes<4>`]. Every path computes the scalar
//! kernel's bits (see [`lanes`]), so exports are identical on every machine;
//! `LITTLE_PLANET_ISA=baseline` (or `avx2`) forces a lesser path, which the tests use to
//! check exactly that. The noise, the colours, the shells' fields and the cloud cut all
//! run on it.

/// The 4x4 transpose of four registers in each 128-bit quarter (`_MM_TRANSPOSE4_PS`): with
/// rows `r0..r3` holding one table entry each (components x, y, z, w), component `k` of
/// the four, in row order, for `k` = 0..4, quarter by quarter. `$lo` / `$hi` are the
/// width's `unpacklo_ps` / `unpackhi_ps`, `$shuffle` its `shuffle_ps`; four unpacks and a
/// shuffle a component (a component nobody reads costs nothing after inlining). The table
/// reads of the x86-64 vectors (`sse`, `x86`) use it inside their `unsafe` blocks.
#[cfg(target_arch = "x86_64")]
macro_rules! transpose4 {
    ($rows:expr, $lo:ident, $hi:ident, $shuffle:ident) => {{
        let [r0, r1, r2, r3] = $rows;
        let (t0, t1) = ($lo(r0, r1), $lo(r2, r3)); // x0 x1 y0 y1, x2 x3 y2 y3
        let (t2, t3) = ($hi(r0, r1), $hi(r2, r3)); // z0 z1 w0 w1, z2 z3 w2 w3
        [
            $shuffle::<0x44>(t0, t1),
            $shuffle::<0xEE>(t0, t1),
            $shuffle::<0x44>(t2, t3),
            $shuffle::<0xEE>(t2, t3),
        ]
    }};
}

/// `Add`, `Sub`, `Mul` (one intrinsic each) and `Neg` (`-0.0 - x`) for an explicit vector
/// type `$t` wrapping one register, in the x86-64 vector files (`x86`, `sse`).
#[cfg(target_arch = "x86_64")]
macro_rules! arith {
    ($t:ty, $add:ident, $sub:ident, $mul:ident) => {
        impl Add for $t {
            type Output = Self;
            #[inline(always)]
            fn add(self, o: Self) -> Self {
                // SAFETY: see the module docs of the vector's file.
                Self(unsafe { $add(self.0, o.0) })
            }
        }
        impl Sub for $t {
            type Output = Self;
            #[inline(always)]
            fn sub(self, o: Self) -> Self {
                // SAFETY: see the module docs of the vector's file.
                Self(unsafe { $sub(self.0, o.0) })
            }
        }
        impl Mul for $t {
            type Output = Self;
            #[inline(always)]
            fn mul(self, o: Self) -> Self {
                // SAFETY: see the module docs of the vector's file.
                Self(unsafe { $mul(self.0, o.0) })
            }
        }
        impl Neg for $t {
            type Output = Self;
            #[inline(always)]
            fn neg(self) -> Self {
                Self::splat(-0.0) - self
            }
        }
    };
}

/// `Simd` for an explicit x86-64 vector type `$t` of `$n` lanes: the full-width load and
/// store (`$loadu`, `$storeu`), and any overrides of the trait's defaults in `{ ... }`.
#[cfg(target_arch = "x86_64")]
macro_rules! simd_io {
    ($t:ty, $n:literal, $loadu:ident, $storeu:ident) => {
        simd_io!($t, $n, $loadu, $storeu, {});
    };
    ($t:ty, $n:literal, $loadu:ident, $storeu:ident, { $($extra:tt)* }) => {
        impl Simd for $t {
            const LANES: usize = $n;
            #[inline(always)]
            fn from_slice(src: &[f32]) -> Self {
                let src: &[f32; $n] = src.try_into().unwrap();
                // SAFETY: `src` holds the vector's elements.
                Self(unsafe { $loadu(src.as_ptr()) })
            }
            #[inline(always)]
            fn write_to(self, dst: &mut [f32]) {
                let dst: &mut [f32; $n] = dst.try_into().unwrap();
                // SAFETY: `dst` holds the vector's elements.
                unsafe { $storeu(dst.as_mut_ptr(), self.0) }
            }
            $($extra)*
        }
    };
}

pub mod lanes;
#[cfg(target_arch = "aarch64")]
mod neon;
#[cfg(target_arch = "x86_64")]
mod sse;
pub mod variant;
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod wasm;
#[cfg(target_arch = "x86_64")]
mod x86;

use crate::keyword::keyword_enum;
pub use lanes::{Lanes, Real, floor_f32};
pub(crate) use lanes::{MAX_LANES, Pair, Simd, load_each, splat_each, to_arrays};
use std::sync::OnceLock;
#[cfg(not(target_arch = "wasm32"))]
use variant::Computed;
pub use variant::{Gradients, Variant, Width};
#[cfg(target_arch = "x86_64")]
use x86::{F32x8, F32x16};

/// An instruction set a batch can run on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Isa {
    /// x86-64 AVX-512 (F, VL, DQ, BW): two zmm registers, 32 lanes.
    Avx512,
    /// x86-64 AVX2 with FMA: two ymm registers, 16 lanes.
    Avx2,
    /// x86-64 SSE4.1 (a rounding instruction and a blend, no FMA): two xmm registers,
    /// 8 lanes.
    Sse41,
    /// The compilation target's baseline, two registers (8 lanes): SSE2 on x86-64 (for
    /// CPUs without SSE4.1), NEON on aarch64, simd128 on WebAssembly; the portable 4 lanes
    /// elsewhere.
    Baseline,
}

keyword_enum!(Isa { Avx512 = "avx512", Avx2 = "avx2", Sse41 = "sse4.1", Baseline = "baseline" });

impl Isa {
    /// The name `planet bench`, the export's summary and `LITTLE_PLANET_ISA` use: the
    /// keyword, but `neon` for the baseline on aarch64 and `simd128` on WebAssembly.
    pub fn target_name(self) -> &'static str {
        match self {
            Isa::Baseline if cfg!(target_arch = "aarch64") => "neon",
            Isa::Baseline if cfg!(all(target_arch = "wasm32", target_feature = "simd128")) => {
                "simd128"
            }
            other => other.name(),
        }
    }
}

fn detect() -> Isa {
    #[cfg(target_arch = "x86_64")]
    {
        let avx512 = std::arch::is_x86_feature_detected!("avx512f")
            && std::arch::is_x86_feature_detected!("avx512vl")
            && std::arch::is_x86_feature_detected!("avx512dq")
            && std::arch::is_x86_feature_detected!("avx512bw");
        if avx512 {
            return Isa::Avx512;
        }
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            return Isa::Avx2;
        }
        if std::arch::is_x86_feature_detected!("sse4.1") {
            return Isa::Sse41;
        }
    }
    Isa::Baseline
}

impl Isa {
    /// This instruction set's place in [`Isa::ALL`], which lists them best first: the one
    /// order that ranks them, lists them and indexes per-instruction-set tables.
    pub fn index(self) -> usize {
        Isa::ALL
            .iter()
            .position(|&i| i == self)
            .expect("every Isa is in ALL")
    }
}

/// Higher is better: the reverse of [`Isa::index`].
fn rank(i: Isa) -> usize {
    Isa::ALL.len() - 1 - i.index()
}

/// Every instruction set this CPU can run, best first.
pub fn available() -> Vec<Isa> {
    let best = rank(detect());
    Isa::ALL.into_iter().filter(|&i| rank(i) <= best).collect()
}

thread_local! {
    static OVERRIDE: std::cell::Cell<Option<Isa>> = const { std::cell::Cell::new(None) };
}

/// Runs `f` with this thread's batches on `isa` (for tests and benchmarks: work that
/// rayon spreads to other threads uses [`isa`]). Panics if the CPU lacks `isa`.
pub fn with_isa<T>(isa: Isa, f: impl FnOnce() -> T) -> T {
    assert!(
        available().contains(&isa),
        "this CPU cannot run {}",
        isa.name()
    );
    let before = OVERRIDE.with(|o| o.replace(Some(isa)));
    let out = f();
    OVERRIDE.with(|o| o.set(before));
    out
}

/// The instruction set batches run on: the best the CPU has, or a lesser one named by
/// `LITTLE_PLANET_ISA` (`baseline`, `sse4.1`, `avx2`, `avx512`; one the CPU lacks gives
/// the best).
pub fn isa() -> Isa {
    if let Some(i) = OVERRIDE.with(|o| o.get()) {
        return i;
    }
    static ISA: OnceLock<Isa> = OnceLock::new();
    *ISA.get_or_init(|| {
        let best = detect();
        let wanted = match std::env::var("LITTLE_PLANET_ISA").as_deref() {
            Ok("neon") => Isa::Baseline,
            Ok(name) => name.parse().unwrap_or(best),
            Err(_) => best,
        };
        if rank(wanted) <= rank(best) {
            wanted
        } else {
            best
        }
    })
}

/// A computation written once for any lane count; [`dispatch`] runs it compiled for the
/// chosen instruction set. Implementations mark `call` `#[inline(always)]` so that it is
/// compiled inside the instruction set's function.
pub(crate) trait LaneFn {
    type Output;
    fn call<V: Simd>(self) -> Self::Output;
}

/// AVX-512 runs 32 lanes, a [`Pair`] of zmm registers a value: the kernels' chains of
/// dependent operations are long (a hash level is five in a row), and two independent
/// halves keep the vector units busier than one (measured 5-20% faster on the kernels;
/// the pair spills more registers, which costs less). The noise kernels choose per host
/// ([`dispatch_variant`]).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512vl,avx512dq,avx512bw,avx2,fma,avx,sse4.1")]
unsafe fn run_avx512<V: Simd, F: LaneFn>(f: F) -> F::Output {
    f.call::<V>()
}

#[cfg(target_arch = "x86_64")]
/// AVX2 runs 16 lanes, a [`Pair`] of ymm registers a value (as AVX-512 does).
#[target_feature(enable = "avx2,fma,avx,sse4.1")]
unsafe fn run_avx2<V: Simd, F: LaneFn>(f: F) -> F::Output {
    f.call::<V>()
}

#[cfg(target_arch = "x86_64")]
/// SSE4.1 runs 8 lanes, a [`Pair`] of xmm registers, with `roundps` and `blendvps` where
/// SSE2 needs a sequence of masks (AVX2 CPUs have it too; it is for those without).
#[target_feature(enable = "sse4.1")]
unsafe fn run_sse41<V: Simd, F: LaneFn>(f: F) -> F::Output {
    f.call::<V>()
}

/// The baseline vector: explicit SSE2 on x86-64, NEON on aarch64, simd128 on WebAssembly,
/// else the portable [`Lanes<4>`], run in pairs as the others.
#[cfg(target_arch = "x86_64")]
type BaselineOne = sse::F32x4<false>;
#[cfg(target_arch = "aarch64")]
type BaselineOne = neon::F32x4;
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
type BaselineOne = wasm::F32x4;
#[cfg(not(any(
    target_arch = "x86_64",
    target_arch = "aarch64",
    all(target_arch = "wasm32", target_feature = "simd128")
)))]
type BaselineOne = lanes::Lanes<4>;
/// What [`dispatch`] runs the baseline as: a pair of explicit vectors; the portable
/// `Lanes<4>` alone (a pair doubles its loops, which LLVM's loop passes pay for).
#[cfg(any(
    target_arch = "x86_64",
    target_arch = "aarch64",
    all(target_arch = "wasm32", target_feature = "simd128")
))]
type Baseline = Pair<BaselineOne>;
#[cfg(not(any(
    target_arch = "x86_64",
    target_arch = "aarch64",
    all(target_arch = "wasm32", target_feature = "simd128")
)))]
type Baseline = BaselineOne;

#[inline(never)]
fn run_baseline<V: Simd, F: LaneFn>(f: F) -> F::Output {
    f.call::<V>()
}

/// Runs `f` on the instruction set of [`isa`], as [`Variant::DEFAULT`] (a pair of
/// registers, table gradients).
pub(crate) fn dispatch<F: LaneFn>(f: F) -> F::Output {
    match isa() {
        // SAFETY: `isa` only returns an instruction set the CPU was detected to have.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe { run_avx512::<Pair<F32x16>, F>(f) },
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { run_avx2::<Pair<F32x8>, F>(f) },
        #[cfg(target_arch = "x86_64")]
        Isa::Sse41 => unsafe { run_sse41::<Pair<sse::F32x4<true>>, F>(f) },
        _ => run_baseline::<Baseline, F>(f),
    }
}

/// Runs `f` on instruction set `isa` as `variant` (every variant gives the same bits; see
/// [`variant`]). Panics if the CPU lacks `isa`.
pub(crate) fn dispatch_variant<F: LaneFn>(isa: Isa, variant: Variant, f: F) -> F::Output {
    assert!(
        rank(isa) <= rank(detect()),
        "this CPU cannot run {}",
        isa.name()
    );
    #[cfg(not(target_arch = "wasm32"))]
    macro_rules! as_variant {
        ($run:ident, $v:ty) => {
            match (variant.width, variant.gradients) {
                (Width::Pair, Gradients::Table) => $run::<Pair<$v>, F>(f),
                (Width::Pair, Gradients::Computed) => $run::<Pair<Computed<$v>>, F>(f),
                (Width::Single, Gradients::Table) => $run::<$v, F>(f),
                (Width::Single, Gradients::Computed) => $run::<Computed<$v>, F>(f),
            }
        };
    }
    // WebAssembly has no clock to choose a variant by (`noise::choice`): it compiles the
    // default alone, the same bits in a quarter of the kernels' code.
    #[cfg(target_arch = "wasm32")]
    macro_rules! as_variant {
        ($run:ident, $v:ty) => {{
            let _ = variant;
            $run::<Pair<$v>, F>(f)
        }};
    }
    match isa {
        // SAFETY: the assertion above: the CPU has `isa`.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe { as_variant!(run_avx512, F32x16) },
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { as_variant!(run_avx2, F32x8) },
        #[cfg(target_arch = "x86_64")]
        Isa::Sse41 => unsafe { as_variant!(run_sse41, sse::F32x4<true>) },
        _ => as_variant!(run_baseline, BaselineOne),
    }
}

/// Gathers `V::LANES` 3-component points from `points`, starting at `i` (the last point
/// repeated past the end): structure of arrays from an array of structures.
#[inline(always)]
pub(crate) fn gather3<V: Simd>(points: &[[f32; 3]], i: usize) -> [V; 3] {
    let last = points.len() - 1;
    gather3_by(points, |l| (i + l).min(last) as u32)
}

/// Gathers `columns[k][index(l)]` into lane `l` of vector `k`: the points of a
/// structure of arrays, picked by index.
#[inline(always)]
pub(crate) fn gather_each<V: Simd, const K: usize>(
    columns: [&[f32]; K],
    index: impl Fn(usize) -> u32,
) -> [V; K] {
    let mut out = [V::splat(0.0); K];
    for k in 0..K {
        out[k] = V::from_fn(|l| columns[k][index(l) as usize]);
    }
    out
}

/// Gathers the 3-component points `points[index(l)]` for each lane `l`.
#[inline(always)]
pub(crate) fn gather3_by<V: Simd>(points: &[[f32; 3]], index: impl Fn(usize) -> u32) -> [V; 3] {
    let at = |l: usize| points[index(l) as usize];
    [
        V::from_fn(|l| at(l)[0]),
        V::from_fn(|l| at(l)[1]),
        V::from_fn(|l| at(l)[2]),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Writes `points[..len]` and `flags[..len]` from one vector's lanes.
    struct Write<'a> {
        len: usize,
        points: &'a mut Vec<[f32; 3]>,
        flags: &'a mut Vec<u8>,
    }

    impl LaneFn for Write<'_> {
        type Output = usize;
        fn call<V: Simd>(self) -> usize {
            let len = self.len.min(V::LANES);
            let lane = |k: f32| V::from_fn(|l| l as f32 * 3.0 + k);
            self.points.resize(len, [0.0; 3]);
            V::write_points([lane(0.0), lane(1.0), lane(2.0)], self.points);
            let odd = V::from_fn(|l| (l % 2) as f32);
            self.flags.resize(len, 7);
            odd.write_flags(self.flags);
            V::LANES
        }
    }

    /// Reads `inputs` from a table, a vector at a time, and returns each lane's entry.
    struct Read<'a> {
        inputs: &'a [f32],
        table: &'a [[f32; 4]],
    }

    impl LaneFn for Read<'_> {
        type Output = Vec<[f32; 4]>;
        #[inline(always)]
        fn call<V: Simd>(self) -> Vec<[f32; 4]> {
            let mut out = Vec::new();
            for chunk in self.inputs.chunks(V::LANES) {
                let x = V::from_fn(|l| chunk[l.min(chunk.len() - 1)]);
                let e: [V; 4] = x.lookup(self.table);
                let e = e.map(|c| c.to_array());
                out.extend((0..chunk.len()).map(|l| [e[0][l], e[1][l], e[2][l], e[3][l]]));
            }
            out
        }
    }

    /// Every vector's table read gives each lane the entry the scalar read gives, for
    /// indices in the table and for inputs outside it (clamped; NaN to entry 0).
    #[test]
    fn table_reads_give_the_scalar_entries() {
        let table: Vec<[f32; 4]> = (0..580)
            .map(|k| [0.0, 0.25, 0.5, 0.75].map(|f| k as f32 + f))
            .collect();
        let mut inputs: Vec<f32> = (0..580).map(|k| ((k * 37) % 580) as f32).collect();
        inputs.extend([
            f32::NAN,
            -1.0,
            -0.0,
            -5.5,
            0.7,
            578.9,
            579.0,
            580.0,
            1e9,
            f32::INFINITY,
            f32::NEG_INFINITY,
            -f32::NAN,
        ]);
        let want: Vec<[f32; 4]> = inputs.iter().map(|&x| x.lookup(&table)).collect();
        for isa in available() {
            for v in Variant::ALL {
                let got = dispatch_variant(
                    isa,
                    v,
                    Read {
                        inputs: &inputs,
                        table: &table,
                    },
                );
                for (i, (g, w)) in got.iter().zip(&want).enumerate() {
                    assert_eq!(g, w, "{isa:?} {v}: input {}", inputs[i]);
                }
            }
        }
    }

    /// Applies `Real::floor` (or, `true`, `Real::floor_nonneg`) to the inputs, a vector at
    /// a time.
    struct Floor<'a>(&'a [f32], bool);

    impl LaneFn for Floor<'_> {
        type Output = Vec<f32>;
        #[inline(always)]
        fn call<V: Simd>(self) -> Vec<f32> {
            let mut out = Vec::new();
            for chunk in self.0.chunks(V::LANES) {
                let x = V::from_fn(|l| chunk[l.min(chunk.len() - 1)]);
                let y = if self.1 { x.floor_nonneg() } else { x.floor() };
                out.extend_from_slice(&y.to_array()[..chunk.len()]);
            }
            out
        }
    }

    /// Every vector's `floor` is `f32::floor` bit for bit: signed zeros, the edges of the
    /// integer conversions (2^23, 2^31), infinities and NaN included; and `floor_nonneg`
    /// is, for the inputs without a sign bit (+0.0 to +inf) and NaN.
    #[test]
    fn floors_are_f32_floor_bit_for_bit() {
        let mut inputs = vec![
            0.0f32,
            -0.0,
            0.5,
            -0.5,
            -1.0,
            -0.99999994,
            0.99999994,
            f32::MIN_POSITIVE,
            -f32::MIN_POSITIVE,
            8388607.5,
            -8388607.5,
            8388608.0,
            -8388609.0,
            2147483520.0,
            -2147483520.0,
            2147483648.0,
            -2147483648.0,
            -2147483904.0,
            4294967296.0,
            1e30,
            -1e30,
            f32::MAX,
            f32::MIN,
            f32::INFINITY,
            f32::NEG_INFINITY,
        ];
        let mut seed = 1u32;
        for _ in 0..4000 {
            seed = seed.wrapping_mul(1664525).wrapping_add(1013904223);
            // Any finite float (bit 23 clear: the exponent is never all ones), and
            // values near the integers.
            inputs.push(f32::from_bits(
                (seed & 0xFF7F_FFFF) | ((seed >> 7) & 1) << 31,
            ));
            inputs.push((seed >> 8) as f32 / 512.0 - 16384.0);
        }
        let nonneg: Vec<f32> = inputs
            .iter()
            .filter(|x| x.is_sign_positive())
            .copied()
            .collect();
        for isa in available() {
            for v in Variant::ALL {
                for (inputs, nonneg) in [(&inputs, false), (&nonneg, true)] {
                    let got = dispatch_variant(isa, v, Floor(inputs, nonneg));
                    for (g, x) in got.iter().zip(inputs) {
                        let what = if nonneg { "floor_nonneg" } else { "floor" };
                        assert_eq!(
                            g.to_bits(),
                            x.floor().to_bits(),
                            "{isa:?} {v}: {what}({x:e})"
                        );
                    }
                    let nan = dispatch_variant(isa, v, Floor(&[f32::NAN, -f32::NAN], nonneg));
                    assert!(nan.iter().all(|g| g.is_nan()), "{isa:?} {v}: {nan:?}");
                }
            }
        }
    }

    /// The interleaving stores give the lanes in order on every instruction set, for a
    /// whole vector and for every shorter tail.
    #[test]
    fn points_and_flags_are_written_lane_by_lane() {
        for isa in available() {
            with_isa(isa, || {
                let lanes = dispatch(Write {
                    len: 0,
                    points: &mut Vec::new(),
                    flags: &mut Vec::new(),
                });
                for len in 0..=lanes {
                    let (mut points, mut flags) = (Vec::new(), Vec::new());
                    dispatch(Write {
                        len,
                        points: &mut points,
                        flags: &mut flags,
                    });
                    for l in 0..len {
                        let base = l as f32 * 3.0;
                        assert_eq!(points[l], [base, base + 1.0, base + 2.0], "{isa:?} {len}");
                        assert_eq!(flags[l], (l % 2) as u8, "{isa:?} {len}");
                    }
                }
            });
        }
    }
}
