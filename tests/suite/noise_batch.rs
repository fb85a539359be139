//! The batch (SIMD) kernels give the scalar kernels' bits on every instruction set this
//! CPU has, as every kernel variant (`simd::variant`), for any slice length.

use little_planet::noise::batch;
use little_planet::noise::choice::with_variant;
use little_planet::noise::{cnoise3, cnoise4, snoise3, snoise3_grad, snoise4, snoise4_grad};
use little_planet::simd::{Isa, Variant, available, with_isa};

fn same(a: &[f32], b: &[f32], what: &str, on: impl std::fmt::Display) {
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert_eq!(
            x.to_bits(),
            y.to_bits(),
            "{what} on {on}: lane {i}: {x} vs {y}"
        );
    }
}

/// Every instruction set this CPU has, as every variant: `f` runs on each, with its name.
fn on_every_kernel(mut f: impl FnMut(&str)) {
    for isa in available() {
        for v in Variant::ALL {
            let name = format!("{isa} {v}");
            with_isa(isa, || with_variant(v, || f(&name)));
        }
    }
}

#[test]
fn batches_match_the_scalar_kernels_bit_for_bit() {
    assert!(available().contains(&Isa::Baseline));
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("sse4.1") {
        assert!(available().contains(&Isa::Sse41), "{:?}", available());
    }
    {
        // Lengths that leave every possible tail, and coordinates from lattice scale to
        // the planet's, up to the 2^22 below which the hashes are exact (noise::common).
        let lattice = |s: usize| -> Vec<f32> {
            // Lattice points, halves and thirds, where ties and simplex faces are.
            (0..600)
                .map(|i| ((i * (s + 3)) % 41) as f32 / 6.0 - 3.0)
                .collect()
        };
        for (n, scale) in [
            (1, 3.0),
            (7, 50.0),
            (8, 500.0),
            (1000, 5.0),
            (4099, 300.0),
            (2000, 4.0e6),
            (600, 0.0),
        ] {
            let [x, y, z, w] = [1, 2, 3, 4].map(|s| {
                if scale == 0.0 {
                    lattice(s)
                } else {
                    batch::sample_coords(n, s as u64, scale)
                }
            });
            let mut out = vec![0.0; n];
            let mut g = vec![vec![0.0f32; n]; 4];
            on_every_kernel(|isa| {
                batch::snoise3_batch(&x, &y, &z, &mut out);
                let want: Vec<f32> = (0..n).map(|i| snoise3([x[i], y[i], z[i]])).collect();
                same(&out, &want, "snoise3", isa);

                batch::snoise4_batch(&x, &y, &z, &w, &mut out);
                let want: Vec<f32> = (0..n).map(|i| snoise4([x[i], y[i], z[i], w[i]])).collect();
                same(&out, &want, "snoise4", isa);

                batch::cnoise3_batch(&x, &y, &z, &mut out);
                let want: Vec<f32> = (0..n).map(|i| cnoise3([x[i], y[i], z[i]])).collect();
                same(&out, &want, "cnoise3", isa);

                batch::cnoise4_batch(&x, &y, &z, &w, &mut out);
                let want: Vec<f32> = (0..n).map(|i| cnoise4([x[i], y[i], z[i], w[i]])).collect();
                same(&out, &want, "cnoise4", isa);

                let [gx, gy, gz, gw] = &mut g[..] else {
                    unreachable!()
                };
                batch::snoise3_grad_batch(&x, &y, &z, &mut out, [gx, gy, gz]);
                for i in 0..n {
                    let (v, d) = snoise3_grad([x[i], y[i], z[i]]);
                    same(
                        &[out[i], gx[i], gy[i], gz[i]],
                        &[v, d[0], d[1], d[2]],
                        "snoise3_grad",
                        isa,
                    );
                }
                batch::snoise4_grad_batch([&x, &y, &z, &w], &mut out, [gx, gy, gz, gw]);
                for i in 0..n {
                    let (v, d) = snoise4_grad([x[i], y[i], z[i], w[i]]);
                    same(
                        &[out[i], gx[i], gy[i], gz[i], gw[i]],
                        &[v, d[0], d[1], d[2], d[3]],
                        "snoise4_grad",
                        isa,
                    );
                }
            });
        }
    }
}

#[test]
fn the_floor_replacement_is_floor() {
    use little_planet::simd::floor_f32;
    let specials = [
        0.0f32,
        -0.0,
        0.5,
        -0.5,
        1.0,
        -1.0,
        2.5,
        -2.5,
        8388607.5,
        -8388607.5,
        8388608.0,
        1e30,
        -1e30,
        f32::INFINITY,
        f32::NEG_INFINITY,
        f32::MIN_POSITIVE,
        -f32::MIN_POSITIVE,
        0.99999994,
        -0.99999994,
    ];
    for x in specials
        .into_iter()
        .chain(batch::sample_coords(100_000, 9, 1e4))
        .chain(batch::sample_coords(100_000, 10, 2.0))
    {
        assert_eq!(floor_f32(x).to_bits(), x.floor().to_bits(), "floor({x})");
    }
    assert!(floor_f32(f32::NAN).is_nan());
}

/// `x0`, the offset from the first corner of the skewed cell, as the kernel computes it.
fn x0(v: [f32; 3]) -> [f32; 3] {
    let s = (v[0] + (v[1] + v[2])) * (1.0f32 / 3.0);
    let i = v.map(|c| (c + s).floor());
    let t = (i[0] + (i[1] + i[2])) * (1.0f32 / 6.0);
    [0, 1, 2].map(|k| v[k] - i[k] + t)
}

/// Points with two equal coordinates and the third different: there `x0` has two equal
/// components (the same float operations on equal inputs), a pairwise tie on a simplex
/// face. Through many lattice cells, from unit scale to 4e6. Points where the third
/// component rounds to the same value (a triple tie after all) are left out.
fn pairwise_ties() -> Vec<[f32; 3]> {
    let mut pts = Vec::new();
    for (k, scale) in [1.0f32, 7.0, 50.0, 300.0, 5000.0, 4.0e6]
        .into_iter()
        .enumerate()
    {
        let a = batch::sample_coords(700, 10 + k as u64, scale);
        let b = batch::sample_coords(700, 20 + k as u64, scale);
        for (&a, &b) in a.iter().zip(&b) {
            // Also lattice-aligned values, where the cell boundaries are.
            for (a, b) in [(a, b), (a.round(), b), (a, b.round() + 0.5)] {
                for p in [[a, a, b], [b, a, a], [a, b, a]] {
                    let x = x0(p);
                    if !(x[0] == x[1] && x[1] == x[2]) {
                        pts.push(p);
                    }
                }
            }
        }
    }
    pts
}

/// On pairwise ties the planet's `snoise3` (value and gradient, scalar and every batch
/// path) is the unmodified original: only the triple tie `x0.x = x0.y = x0.z` differs.
#[test]
fn pairwise_ties_keep_the_originals_value_on_every_path() {
    use little_planet::noise::snoise3_webgl;
    let pts = pairwise_ties();
    assert!(pts.len() > 10_000);
    let want: Vec<f32> = pts.iter().map(|&p| snoise3_webgl(p)).collect();
    let scalar: Vec<f32> = pts.iter().map(|&p| snoise3(p)).collect();

    same(
        &scalar,
        &want,
        "snoise3 (scalar) against the original",
        Isa::Baseline,
    );
    let grad_value: Vec<f32> = pts.iter().map(|&p| snoise3_grad(p).0).collect();
    same(
        &grad_value,
        &want,
        "snoise3_grad (scalar) against the original",
        Isa::Baseline,
    );
    let [x, y, z] = [0, 1, 2].map(|k| pts.iter().map(|p| p[k]).collect::<Vec<f32>>());
    let n = pts.len();
    {
        on_every_kernel(|isa| {
            let mut out = vec![0.0; n];
            batch::snoise3_batch(&x, &y, &z, &mut out);
            same(&out, &want, "snoise3 batch against the original", isa);
            let mut g = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
            let [gx, gy, gz] = &mut g;
            batch::snoise3_grad_batch(&x, &y, &z, &mut out, [gx, gy, gz]);
            same(&out, &want, "snoise3_grad batch against the original", isa);
        });
    }
    // And the triple tie does differ (the defect the fix removes): the origin.
    assert_ne!(
        snoise3([0.0; 3]).to_bits(),
        snoise3_webgl([0.0; 3]).to_bits()
    );
}

/// The portable vector, which x86-64 and aarch64 no longer dispatch to (they have explicit
/// baselines) but every other target runs: the kernels on `Lanes<4>` give the scalar
/// kernels' bits, lane by lane.
#[test]
fn the_portable_lanes_match_the_scalar_kernels_bit_for_bit() {
    use little_planet::noise::{cnoise3_r, snoise3_grad_r, snoise4_grad_r};
    use little_planet::simd::Lanes;
    let n = 4 * 300;
    let [x, y, z, w] = [1, 2, 3, 4].map(|s| batch::sample_coords(n, s, 300.0));
    for i in (0..n).step_by(4) {
        let v = |c: &[f32]| Lanes::<4>([c[i], c[i + 1], c[i + 2], c[i + 3]]);
        let (s3, g3) = snoise3_grad_r([v(&x), v(&y), v(&z)]);
        let (s4, g4) = snoise4_grad_r([v(&x), v(&y), v(&z), v(&w)]);
        let c3 = cnoise3_r([v(&x), v(&y), v(&z)]);
        for l in 0..4 {
            let (p3, p4) = (
                [x[i + l], y[i + l], z[i + l]],
                [x[i + l], y[i + l], z[i + l], w[i + l]],
            );
            let (want3, want_g3) = snoise3_grad(p3);
            let (want4, want_g4) = snoise4_grad(p4);
            assert_eq!(s3.0[l].to_bits(), want3.to_bits(), "snoise3 at {p3:?}");
            assert_eq!(s4.0[l].to_bits(), want4.to_bits(), "snoise4 at {p4:?}");
            assert_eq!(
                c3.0[l].to_bits(),
                cnoise3(p3).to_bits(),
                "cnoise3 at {p3:?}"
            );
            for k in 0..3 {
                assert_eq!(
                    g3[k].0[l].to_bits(),
                    want_g3[k].to_bits(),
                    "snoise3' at {p3:?}"
                );
            }
            for k in 0..4 {
                assert_eq!(
                    g4[k].0[l].to_bits(),
                    want_g4[k].to_bits(),
                    "snoise4' at {p4:?}"
                );
            }
        }
    }
}
