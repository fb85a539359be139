//! The peer rows `planet bench` and `cargo bench --bench peers` time beside this crate's:
//! simdnoise 3.1's simplex noise (`simplex_3d`, `simplex_4d`, seed 0) on the same inputs,
//! at each register width it has and this CPU runs: AVX2 (8 lanes, with FMA as it ships),
//! SSE4.1 and SSE2 (4 lanes). Its simplex noise is another function (another lattice scale
//! and hash), so a row compares cost per sample, never values.
//!
//! On other architectures there are no rows (simdnoise is x86-only).

/// One of simdnoise's instruction sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Peer {
    /// `simdnoise-avx2`, `simdnoise-sse4.1`, `simdnoise-sse2`.
    pub name: &'static str,
    /// Samples a call computes: the register width.
    pub lanes: usize,
    #[cfg(target_arch = "x86_64")]
    isa: x86::PeerIsa,
}

/// The frequency step of [`Peer::ground`]: octave `k` samples at `GROUND_STEP k p`.
pub const GROUND_STEP: f32 = 0.01;

/// The peers this CPU can run, widest first.
pub fn peers() -> Vec<Peer> {
    #[cfg(target_arch = "x86_64")]
    {
        x86::available()
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        Vec::new()
    }
}

#[cfg(target_arch = "x86_64")]
impl Peer {
    /// `out[i] = simplex_3d(x[i], y[i], z[i])`.
    pub fn snoise3(&self, [x, y, z]: [&[f32]; 3], out: &mut [f32]) {
        x86::run(self.isa, x86::Job::S3 { x, y, z, out });
    }
    /// `out[i] = simplex_4d(x[i], y[i], z[i], w[i])`.
    pub fn snoise4(&self, [x, y, z, w]: [&[f32]; 4], out: &mut [f32]) {
        x86::run(self.isa, x86::Job::S4 { x, y, z, w, out });
    }
    /// The ground's workload: `out[i] = sum_{k=1..9} (1/k) simplex_3d(GROUND_STEP k p_i)`.
    pub fn ground(&self, points: &[[f32; 3]], out: &mut [f32]) {
        x86::run(self.isa, x86::Job::Ground { points, out });
    }
}

#[cfg(not(target_arch = "x86_64"))]
impl Peer {
    pub fn snoise3(&self, _: [&[f32]; 3], _: &mut [f32]) {}
    pub fn snoise4(&self, _: [&[f32]; 4], _: &mut [f32]) {}
    pub fn ground(&self, _: &[[f32; 3]], _: &mut [f32]) {}
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::{GROUND_STEP, Peer};
    use std::arch::x86_64::*;

    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub(super) enum PeerIsa {
        Avx2,
        Sse41,
        Sse2,
    }

    pub(super) enum Job<'a> {
        S3 {
            x: &'a [f32],
            y: &'a [f32],
            z: &'a [f32],
            out: &'a mut [f32],
        },
        S4 {
            x: &'a [f32],
            y: &'a [f32],
            z: &'a [f32],
            w: &'a [f32],
            out: &'a mut [f32],
        },
        Ground {
            points: &'a [[f32; 3]],
            out: &'a mut [f32],
        },
    }

    pub(super) fn available() -> Vec<Peer> {
        let mut v = Vec::new();
        if is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") {
            v.push(Peer {
                name: "simdnoise-avx2",
                lanes: 8,
                isa: PeerIsa::Avx2,
            });
        }
        if is_x86_feature_detected!("sse4.1") {
            v.push(Peer {
                name: "simdnoise-sse4.1",
                lanes: 4,
                isa: PeerIsa::Sse41,
            });
        }
        v.push(Peer {
            name: "simdnoise-sse2",
            lanes: 4,
            isa: PeerIsa::Sse2,
        });
        v
    }

    /// `L` lanes of `src` from `i` (the last element again past the end).
    #[inline(always)]
    fn lanes<const L: usize>(src: &[f32], i: usize) -> [f32; L] {
        std::array::from_fn(|l| src[(i + l).min(src.len() - 1)])
    }

    #[inline(always)]
    fn put<const L: usize>(out: &mut [f32], i: usize, v: [f32; L]) {
        let n = L.min(out.len() - i);
        out[i..i + n].copy_from_slice(&v[..n]);
    }

    /// One simdnoise instruction set's loop over a job: `$v` its vector, `$load`/`$store`
    /// and `$set1`/`$add`/`$mul` its intrinsics, `$m` its module.
    macro_rules! peer_loop {
        ($name:ident, $feat:literal, $m:ident, $l:literal, $v:ty, $load:ident, $store:ident,
         $set1:ident, $add:ident, $mul:ident) => {
            #[target_feature(enable = $feat)]
            unsafe fn $name(job: Job) {
                let ld = |a: [f32; $l]| unsafe { $load(a.as_ptr()) };
                let st = |v: $v| {
                    let mut a = [0.0f32; $l];
                    unsafe { $store(a.as_mut_ptr(), v) };
                    a
                };
                match job {
                    Job::S3 { x, y, z, out } => {
                        for i in (0..out.len()).step_by($l) {
                            let [a, b, c] = [x, y, z].map(|s| ld(lanes::<$l>(s, i)));
                            put(out, i, st(unsafe { simdnoise::$m::simplex_3d(a, b, c, 0) }));
                        }
                    }
                    Job::S4 { x, y, z, w, out } => {
                        for i in (0..out.len()).step_by($l) {
                            let [a, b, c, d] = [x, y, z, w].map(|s| ld(lanes::<$l>(s, i)));
                            let v = unsafe { simdnoise::$m::simplex_4d(a, b, c, d, 0) };
                            put(out, i, st(v));
                        }
                    }
                    Job::Ground { points, out } => {
                        for i in (0..out.len()).step_by($l) {
                            let p: [[f32; 3]; $l] =
                                std::array::from_fn(|l| points[(i + l).min(points.len() - 1)]);
                            let xyz = [0, 1, 2].map(|a| ld(p.map(|q| q[a])));
                            let mut sum = $set1(0.0);
                            for k in 1..=9 {
                                let f = $set1(GROUND_STEP * k as f32);
                                let [a, b, c] = xyz.map(|v| $mul(v, f));
                                let n = unsafe { simdnoise::$m::simplex_3d(a, b, c, 0) };
                                sum = $add(sum, $mul($set1(1.0 / k as f32), n));
                            }
                            put(out, i, st(sum));
                        }
                    }
                }
            }
        };
    }

    peer_loop!(
        run_avx2,
        "avx2,fma",
        avx2,
        8,
        __m256,
        _mm256_loadu_ps,
        _mm256_storeu_ps,
        _mm256_set1_ps,
        _mm256_add_ps,
        _mm256_mul_ps
    );
    peer_loop!(
        run_sse41,
        "sse4.1",
        sse41,
        4,
        __m128,
        _mm_loadu_ps,
        _mm_storeu_ps,
        _mm_set1_ps,
        _mm_add_ps,
        _mm_mul_ps
    );
    peer_loop!(
        run_sse2,
        "sse2",
        sse2,
        4,
        __m128,
        _mm_loadu_ps,
        _mm_storeu_ps,
        _mm_set1_ps,
        _mm_add_ps,
        _mm_mul_ps
    );

    pub(super) fn run(isa: PeerIsa, job: Job) {
        // SAFETY: a `Peer` of an instruction set exists only where `available` detected it.
        unsafe {
            match isa {
                PeerIsa::Avx2 => run_avx2(job),
                PeerIsa::Sse41 => run_sse41(job),
                PeerIsa::Sse2 => run_sse2(job),
            }
        }
    }
}
