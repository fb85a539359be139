//! Slice versions of the noise kernels, and the run-time choice of instruction set.
//!
//! The kernels are generic over [`Real`]; a batch runs them on a [`Simd`] vector inside a
//! function compiled for the best instruction set the CPU has (chosen once, at run time):
//! on x86-64 explicit AVX-512 or AVX2 + FMA vectors (`x86`), on aarch64 explicit NEON
//! vectors (`neon`), each run in pairs, else the portable [`Lanes<4>`](super::lanes::Lanes) (SSE2 on x86-64
//! without AVX2, by the compiler). Every path computes the scalar kernel's bits
//! (see `lanes`), so exports are identical on every machine; `LITTLE_PLANET_ISA=baseline`
//! (or `avx2`) forces a lesser path, which the tests use to check exactly that.

use super::lanes::{Pair, Real, Simd};
#[cfg(target_arch = "x86_64")]
use super::x86::{F32x8, F32x16};
use super::{classic3::cnoise3_r, classic4::cnoise4_r, simplex3, simplex4};
use std::sync::OnceLock;

/// An instruction set a batch can run on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Isa {
    /// x86-64 AVX-512 (F, VL, DQ, BW): two zmm registers, 32 lanes.
    Avx512,
    /// x86-64 AVX2 with FMA: two ymm registers, 16 lanes.
    Avx2,
    /// The compilation target's baseline: NEON on aarch64 (two registers, 8 lanes), the
    /// portable 4 lanes elsewhere (SSE2 on x86-64).
    Baseline,
}

impl Isa {
    pub fn name(self) -> &'static str {
        match self {
            Isa::Avx512 => "avx512",
            Isa::Avx2 => "avx2",
            Isa::Baseline if cfg!(target_arch = "aarch64") => "neon",
            Isa::Baseline => "baseline",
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
    }
    Isa::Baseline
}

fn rank(i: Isa) -> u8 {
    match i {
        Isa::Baseline => 0,
        Isa::Avx2 => 1,
        Isa::Avx512 => 2,
    }
}

/// Every instruction set this CPU can run, best first.
pub fn available() -> Vec<Isa> {
    let best = rank(detect());
    [Isa::Avx512, Isa::Avx2, Isa::Baseline]
        .into_iter()
        .filter(|&i| rank(i) <= best)
        .collect()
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
/// `LITTLE_PLANET_ISA` (`baseline`, `avx2`, `avx512`; never one the CPU lacks).
pub fn isa() -> Isa {
    if let Some(i) = OVERRIDE.with(|o| o.get()) {
        return i;
    }
    static ISA: OnceLock<Isa> = OnceLock::new();
    *ISA.get_or_init(|| {
        let best = detect();
        let wanted = match std::env::var("LITTLE_PLANET_ISA").as_deref() {
            Ok("baseline") => Isa::Baseline,
            Ok("avx2") => Isa::Avx2,
            _ => best,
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
pub trait LaneFn {
    type Output;
    fn call<V: Simd>(self) -> Self::Output;
}

/// AVX-512 runs 32 lanes, a [`Pair`] of zmm registers a value: the kernels' chains of
/// dependent operations are long (a hash level is five in a row), and two independent
/// halves keep the vector units busier than one (measured 5-20% faster on the kernels;
/// the pair spills more registers, which costs less).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512vl,avx512dq,avx512bw,avx2,fma,avx,sse4.1")]
unsafe fn run_avx512<F: LaneFn>(f: F) -> F::Output {
    f.call::<Pair<F32x16>>()
}

#[cfg(target_arch = "x86_64")]
/// AVX2 runs 16 lanes, a [`Pair`] of ymm registers a value (as AVX-512 does).
#[target_feature(enable = "avx2,fma,avx,sse4.1")]
unsafe fn run_avx2<F: LaneFn>(f: F) -> F::Output {
    f.call::<Pair<F32x8>>()
}

/// The baseline vector: explicit NEON on aarch64 (in pairs, as on x86-64), else the
/// portable [`Lanes<4>`](super::lanes::Lanes).
#[cfg(target_arch = "aarch64")]
type Baseline = Pair<super::neon::F32x4>;
#[cfg(not(target_arch = "aarch64"))]
type Baseline = super::lanes::Lanes<4>;

#[inline(never)]
fn run_baseline<F: LaneFn>(f: F) -> F::Output {
    f.call::<Baseline>()
}

/// Runs `f` on the instruction set of [`isa`].
pub fn dispatch<F: LaneFn>(f: F) -> F::Output {
    match isa() {
        // SAFETY: `isa` only returns an instruction set the CPU was detected to have.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe { run_avx512(f) },
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { run_avx2(f) },
        _ => run_baseline(f),
    }
}

fn check_len(n: usize, lens: &[usize]) {
    assert!(
        lens.iter().all(|&l| l == n),
        "noise batch: every slice must have the same length ({n}), got {lens:?}"
    );
}

/// Applies a lane kernel to structure-of-arrays inputs, writing `OUTS` output slices.
struct Map<'a, K, const D: usize, const OUTS: usize> {
    inputs: [&'a [f32]; D],
    outputs: [&'a mut [f32]; OUTS],
    kernel: K,
}

/// A kernel from `D` coordinates to `OUTS` values, for any [`Real`].
trait Kernel<const D: usize, const OUTS: usize> {
    fn eval<R: Real>(&self, v: [R; D]) -> [R; OUTS];
}

impl<K: Kernel<D, OUTS>, const D: usize, const OUTS: usize> LaneFn for Map<'_, K, D, OUTS> {
    type Output = ();
    #[inline(always)]
    fn call<V: Simd>(self) {
        let Map {
            inputs,
            outputs,
            kernel,
        } = self;
        let n = outputs[0].len();
        let mut i = 0;
        while i < n {
            let mut v = [V::splat(0.0); D];
            for d in 0..D {
                v[d] = V::load(inputs[d], i);
            }
            let r = kernel.eval(v);
            for o in 0..OUTS {
                r[o].store(outputs[o], i);
            }
            i += V::LANES;
        }
    }
}

struct S3;
impl Kernel<3, 1> for S3 {
    #[inline(always)]
    fn eval<R: Real>(&self, v: [R; 3]) -> [R; 1] {
        [simplex3::snoise3_r(v)]
    }
}
struct S3Grad;
impl Kernel<3, 4> for S3Grad {
    #[inline(always)]
    fn eval<R: Real>(&self, v: [R; 3]) -> [R; 4] {
        let (n, g) = simplex3::snoise3_grad_r(v);
        [n, g[0], g[1], g[2]]
    }
}
struct S4;
impl Kernel<4, 1> for S4 {
    #[inline(always)]
    fn eval<R: Real>(&self, v: [R; 4]) -> [R; 1] {
        [simplex4::snoise4_r(v)]
    }
}
struct S4Grad;
impl Kernel<4, 5> for S4Grad {
    #[inline(always)]
    fn eval<R: Real>(&self, v: [R; 4]) -> [R; 5] {
        let (n, g) = simplex4::snoise4_grad_r(v);
        [n, g[0], g[1], g[2], g[3]]
    }
}
struct C3;
impl Kernel<3, 1> for C3 {
    #[inline(always)]
    fn eval<R: Real>(&self, v: [R; 3]) -> [R; 1] {
        [cnoise3_r(v)]
    }
}

/// `out[i] = snoise3(x[i], y[i], z[i])`.
pub fn snoise3_batch(x: &[f32], y: &[f32], z: &[f32], out: &mut [f32]) {
    check_len(out.len(), &[x.len(), y.len(), z.len()]);
    if !out.is_empty() {
        dispatch(Map {
            inputs: [x, y, z],
            outputs: [out],
            kernel: S3,
        });
    }
}

/// `out[i] = snoise3(...)` and `(gx, gy, gz)[i] = d snoise3 / dv`.
pub fn snoise3_grad_batch(
    x: &[f32],
    y: &[f32],
    z: &[f32],
    out: &mut [f32],
    [gx, gy, gz]: [&mut [f32]; 3],
) {
    check_len(
        out.len(),
        &[x.len(), y.len(), z.len(), gx.len(), gy.len(), gz.len()],
    );
    if !out.is_empty() {
        dispatch(Map {
            inputs: [x, y, z],
            outputs: [out, gx, gy, gz],
            kernel: S3Grad,
        });
    }
}

/// `out[i] = snoise4(x[i], y[i], z[i], w[i])`.
pub fn snoise4_batch(x: &[f32], y: &[f32], z: &[f32], w: &[f32], out: &mut [f32]) {
    check_len(out.len(), &[x.len(), y.len(), z.len(), w.len()]);
    if !out.is_empty() {
        dispatch(Map {
            inputs: [x, y, z, w],
            outputs: [out],
            kernel: S4,
        });
    }
}

/// `out[i] = snoise4(...)` and `(gx, gy, gz, gw)[i] = d snoise4 / dv`.
pub fn snoise4_grad_batch(
    [x, y, z, w]: [&[f32]; 4],
    out: &mut [f32],
    [gx, gy, gz, gw]: [&mut [f32]; 4],
) {
    check_len(
        out.len(),
        &[
            x.len(),
            y.len(),
            z.len(),
            w.len(),
            gx.len(),
            gy.len(),
            gz.len(),
            gw.len(),
        ],
    );
    if !out.is_empty() {
        dispatch(Map {
            inputs: [x, y, z, w],
            outputs: [out, gx, gy, gz, gw],
            kernel: S4Grad,
        });
    }
}

struct C4;
impl Kernel<4, 1> for C4 {
    #[inline(always)]
    fn eval<R: Real>(&self, v: [R; 4]) -> [R; 1] {
        [cnoise4_r(v)]
    }
}

/// `out[i] = cnoise4(x[i], y[i], z[i], w[i])`.
pub fn cnoise4_batch(x: &[f32], y: &[f32], z: &[f32], w: &[f32], out: &mut [f32]) {
    check_len(out.len(), &[x.len(), y.len(), z.len(), w.len()]);
    if !out.is_empty() {
        dispatch(Map {
            inputs: [x, y, z, w],
            outputs: [out],
            kernel: C4,
        });
    }
}

/// `out[i] = cnoise3(x[i], y[i], z[i])`.
pub fn cnoise3_batch(x: &[f32], y: &[f32], z: &[f32], out: &mut [f32]) {
    check_len(out.len(), &[x.len(), y.len(), z.len()]);
    if !out.is_empty() {
        dispatch(Map {
            inputs: [x, y, z],
            outputs: [out],
            kernel: C3,
        });
    }
}

/// `n` deterministic pseudo-random coordinates in `[-scale, scale]` (a 64-bit LCG keyed by
/// `seed`): the inputs of `planet bench`, the benchmarks and the batch tests.
pub fn sample_coords(n: usize, seed: u64, scale: f32) -> Vec<f32> {
    let mut s = seed;
    (0..n)
        .map(|_| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0) * scale
        })
        .collect()
}
