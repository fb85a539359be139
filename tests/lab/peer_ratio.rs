//! `lab noise-ratio`: one kernel variant against simdnoise at the same register width,
//! timed in alternation. On a shared host the speed of both drifts by up to 1.3x over
//! seconds, which moves `planet bench`'s rows (each timed apart from the others) against
//! each other; here each round times the two within a millisecond of each other, so the
//! median of the rounds' ratios keeps what the drift changes for both.

use little_planet::noise::batch;
use little_planet::peers::{Peer, peers};
use little_planet::simd::{Isa, Variant};
use std::time::Instant;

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

/// Prints, for `rounds` rounds of the best of 3 calls each on 65 536 of `planet bench`'s
/// samples, the median, quartiles and extremes of ours / simdnoise's, and each side's best.
pub fn noise_ratio(kernel: &str, isa: &str, variant: &str, rounds: usize) {
    let isa: Isa = isa.parse().expect("an instruction set this CPU runs");
    let variant: Variant = variant.parse().expect("a kernel variant");
    let peer = same_width(isa).expect("simdnoise runs on this CPU at that width");
    let n = 1 << 16;
    let [x, y, z, w] = [1, 2, 3, 4].map(|s| batch::sample_coords(n, s, 30.0));
    let mut out = vec![0.0f32; n];
    let mut ours = |out: &mut [f32]| match kernel {
        "snoise3" => batch::snoise3_on(isa, variant, [&x, &y, &z], out),
        "snoise4" => batch::snoise4_on(isa, variant, [&x, &y, &z, &w], out),
        other => panic!("no kernel {other}: snoise3 or snoise4"),
    };
    let theirs = |out: &mut [f32]| match kernel {
        "snoise3" => peer.snoise3([&x, &y, &z], out),
        _ => peer.snoise4([&x, &y, &z, &w], out),
    };
    let ns = |f: &mut dyn FnMut(&mut [f32]), out: &mut [f32]| {
        (0..3)
            .map(|_| {
                let t = Instant::now();
                f(out);
                std::hint::black_box(&*out);
                t.elapsed().as_secs_f64() * 1e9 / n as f64
            })
            .fold(f64::INFINITY, f64::min)
    };
    let (mut ratios, mut best) = (Vec::new(), [f64::INFINITY; 2]);
    for _ in 0..rounds {
        let a = ns(&mut ours, &mut out);
        let b = ns(&mut { theirs }, &mut out);
        best = [best[0].min(a), best[1].min(b)];
        ratios.push(a / b);
    }
    ratios.sort_by(f64::total_cmp);
    let q = |f: f64| ratios[((ratios.len() - 1) as f64 * f).round() as usize];
    println!(
        "{kernel} {} {variant} / {}: median {:.3} (quartiles {:.3} {:.3}, range {:.3} {:.3}) \
         over {rounds} rounds; best {:.2} / {:.2} ns a sample",
        isa.label(),
        peer.name,
        q(0.5),
        q(0.25),
        q(0.75),
        q(0.0),
        q(1.0),
        best[0],
        best[1]
    );
}
