//! The batch (SIMD) kernels give the scalar kernels' bits on every instruction set this
//! CPU has, for any slice length.

use little_planet::noise::batch;
use little_planet::noise::{cnoise3, cnoise4, snoise3, snoise3_grad, snoise4, snoise4_grad};
use little_planet::simd::{Isa, available, with_isa};

fn same(a: &[f32], b: &[f32], what: &str, isa: Isa) {
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert_eq!(
            x.to_bits(),
            y.to_bits(),
            "{what} on {}: lane {i}: {x} vs {y}",
            isa.name()
        );
    }
}

#[test]
fn batches_match_the_scalar_kernels_bit_for_bit() {
    assert!(available().contains(&Isa::Baseline));
    for isa in available() {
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
            with_isa(isa, || {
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
