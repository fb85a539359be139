//! The lab's noise kernel timers, on `planet bench`'s 65 536 samples:
//! - `lab noise-profile` runs one kernel variant (a target for callgrind, whose count over
//!   the samples is the instructions a sample);
//! - `lab noise-ratio` times it against simdnoise at the same register width, in
//!   alternation. On a shared host the speed of both drifts by up to 1.3x over seconds,
//!   which moves `planet bench`'s rows (each timed apart from the others) against each
//!   other; here each round times the two within a millisecond of each other, so the
//!   median of the rounds' ratios keeps what the drift changes for both.

use little_planet::noise::batch;
use little_planet::peers::{Peer, peers};
use little_planet::simd::{Isa, Variant};
use std::time::Instant;

/// Which kernel, on which instruction set, as which variant.
#[derive(clap::Args)]
pub struct KernelArgs {
    /// `snoise3` or `snoise4`.
    #[arg(long, default_value = "snoise3")]
    kernel: String,
    /// `avx512`, `avx2`, `sse4.1` or `baseline`.
    #[arg(long, default_value = "sse4.1")]
    isa: String,
    /// `pair-table`, `pair-computed`, `single-table` or `single-computed`.
    #[arg(long, default_value = "pair-table")]
    variant: String,
}

/// The samples a call computes.
const N: usize = 1 << 16;

/// A kernel and `planet bench`'s inputs.
struct Job {
    kernel: String,
    isa: Isa,
    variant: Variant,
    xyzw: [Vec<f32>; 4],
}

impl Job {
    fn new(args: KernelArgs) -> Job {
        assert!(
            ["snoise3", "snoise4"].contains(&args.kernel.as_str()),
            "no kernel {}: snoise3 or snoise4",
            args.kernel
        );
        Job {
            isa: args.isa.parse().expect("an instruction set this CPU runs"),
            variant: args.variant.parse().expect("a kernel variant"),
            kernel: args.kernel,
            xyzw: [1, 2, 3, 4].map(|s| batch::sample_coords(N, s, 30.0)),
        }
    }
    fn ours(&self, out: &mut [f32]) {
        let [x, y, z, w] = &self.xyzw;
        match self.kernel.as_str() {
            "snoise3" => batch::snoise3_on(self.isa, self.variant, [x, y, z], out),
            _ => batch::snoise4_on(self.isa, self.variant, [x, y, z, w], out),
        }
    }
    fn theirs(&self, peer: &Peer, out: &mut [f32]) {
        let [x, y, z, w] = &self.xyzw;
        match self.kernel.as_str() {
            "snoise3" => peer.snoise3([x, y, z], out),
            _ => peer.snoise4([x, y, z, w], out),
        }
    }
    fn name(&self) -> String {
        format!(
            "{} {} {}",
            self.kernel,
            self.isa.target_name(),
            self.variant
        )
    }
}

/// `lab noise-profile`: the kernel `runs` times, and its mean time a sample.
pub fn noise_profile(args: KernelArgs, runs: usize) {
    let job = Job::new(args);
    let mut out = vec![0.0f32; N];
    let t = Instant::now();
    for _ in 0..runs {
        job.ours(&mut out);
    }
    let samples = runs * N;
    println!(
        "{}: {samples} samples, {:.2} ns a sample",
        job.name(),
        t.elapsed().as_secs_f64() * 1e9 / samples as f64
    );
}

/// simdnoise's instruction set of the same register width as `isa` (its AVX2 for AVX-512,
/// its widest).
fn same_width(isa: Isa) -> Option<Peer> {
    let name = match isa {
        Isa::Avx512 | Isa::Avx2 => "simdnoise-avx2",
        Isa::Sse41 => "simdnoise-sse4.1",
        Isa::Baseline => "simdnoise-sse2",
    };
    peers().into_iter().find(|p| p.name == name)
}

/// `lab noise-ratio`: for `rounds` rounds of the best of 3 calls each, the median,
/// quartiles and extremes of ours / simdnoise's, and each side's best.
pub fn noise_ratio(args: KernelArgs, rounds: usize) {
    let job = Job::new(args);
    let peer = same_width(job.isa).expect("simdnoise runs on this CPU at that width");
    let mut out = vec![0.0f32; N];
    let mut ns = |f: &dyn Fn(&mut [f32])| {
        (0..3)
            .map(|_| {
                let t = Instant::now();
                f(&mut out);
                std::hint::black_box(&out);
                t.elapsed().as_secs_f64() * 1e9 / N as f64
            })
            .fold(f64::INFINITY, f64::min)
    };
    let (mut ratios, mut best) = (Vec::new(), [f64::INFINITY; 2]);
    for _ in 0..rounds.max(1) {
        let a = ns(&|out| job.ours(out));
        let b = ns(&|out| job.theirs(&peer, out));
        best = [best[0].min(a), best[1].min(b)];
        ratios.push(a / b);
    }
    ratios.sort_by(f64::total_cmp);
    let q = |f: f64| ratios[((ratios.len() - 1) as f64 * f).round() as usize];
    println!(
        "{} / {}: median {:.3} (quartiles {:.3} {:.3}, range {:.3} {:.3}) over {} rounds; \
         best {:.2} / {:.2} ns a sample",
        job.name(),
        peer.name,
        q(0.5),
        q(0.25),
        q(0.75),
        q(0.0),
        q(1.0),
        ratios.len(),
        best[0],
        best[1]
    );
}
