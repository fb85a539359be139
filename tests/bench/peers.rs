//! This project's noise against the peers, row by row at each register width, in one run:
//! `cargo bench --bench peers`.
//!
//! Three workloads, one thread each:
//! - `snoise3_65536`, `snoise4_65536`: one 3D / 4D simplex sample at each of 65 536
//!   pseudo-random points in [-30, 30]^3 (or ^4), structure of arrays;
//! - `ground_noise_1025x1025`: the ground's noise alone, `sum_{k=1..9} (1/k) S3(f_k p)` at
//!   every vertex of the 1024-segment UV sphere of radius 300 (1025 x 1025 points).
//!
//! Rows:
//! - `little-planet/<isa>`: this project's webgl-noise kernels (bit-exact with the
//!   original) on every instruction set this CPU runs (`avx512`: 512-bit registers,
//!   `avx2`: 256, `sse4.1`: 128, `baseline`: 128, SSE2 or NEON), as the variant
//!   `noise::choice` chose for it;
//! - `simdnoise-<isa>` 3.1 (`avx2`: 256-bit, `sse4.1` and `sse2`: 128-bit), its
//!   `simplex_3d` / `simplex_4d` (`little_planet::peers`);
//! - for the ground, also `fastnoise-lite` 1.1 (OpenSimplex2 3D, per point) and `noise` 0.9
//!   (noise-rs `Simplex`, per point, f64).
//!
//! The peers' simplex noises are other functions (other lattices, hashes and scales), so
//! this compares cost per sample, not values. `planet bench` prints the same rows, and
//! every variant's, in a few seconds.

use criterion::{
    BenchmarkGroup, Criterion, criterion_group, criterion_main, measurement::WallTime,
};
use little_planet::noise::batch;
use little_planet::noise::choice::{self, Family};
use little_planet::peers::{GROUND_STEP, peers};
use little_planet::shells::GroundField;
use little_planet::simd::{available, with_isa};
use little_planet::sphere::uv_sphere;
use little_planet::{Params, shells::PLANET_RADIUS};
use noise::NoiseFn;
use std::hint::black_box;

fn sphere_points() -> Vec<[f32; 3]> {
    uv_sphere(1024, 1024)
        .dirs
        .iter()
        .map(|d| d.map(|c| c * PLANET_RADIUS))
        .collect()
}

fn group<'a>(c: &'a mut Criterion, name: &str, n: usize) -> BenchmarkGroup<'a, WallTime> {
    let mut g = c.benchmark_group(name);
    g.sample_size(10);
    g.throughput(criterion::Throughput::Elements(n as u64));
    g
}

fn kernels(c: &mut Criterion) {
    let n = 1 << 16;
    let [x, y, z, w] = [1, 2, 3, 4].map(|s| batch::sample_coords(n, s, 30.0));
    let mut out = vec![0.0f32; n];
    for family in Family::ALL {
        let mut g = group(c, &format!("{}_65536", family.name()), n);
        for isa in available() {
            let v = choice::choice(isa, family).variant;
            g.bench_function(format!("little-planet/{} ({v})", isa.target_name()), |b| {
                b.iter(|| match family {
                    Family::Simplex3 => {
                        batch::snoise3_on(isa, v, [&x, &y, &z], black_box(&mut out))
                    }
                    Family::Simplex4 => {
                        batch::snoise4_on(isa, v, [&x, &y, &z, &w], black_box(&mut out))
                    }
                })
            });
        }
        for peer in peers() {
            g.bench_function(peer.name, |b| {
                b.iter(|| match family {
                    Family::Simplex3 => peer.snoise3([&x, &y, &z], black_box(&mut out)),
                    Family::Simplex4 => peer.snoise4([&x, &y, &z, &w], black_box(&mut out)),
                })
            });
        }
        g.finish();
    }
}

fn ground(c: &mut Criterion) {
    let pts = sphere_points();
    let mut out = vec![0.0f32; pts.len()];
    let mut g = group(c, "ground_noise_1025x1025", pts.len());

    let field = GroundField::new(&Params::default());
    for isa in available() {
        let v = choice::choice(isa, Family::Simplex3).variant;
        g.bench_function(format!("little-planet/{} ({v})", isa.target_name()), |b| {
            b.iter(|| with_isa(isa, || field.elevation_batch(&pts, black_box(&mut out))))
        });
    }
    for peer in peers() {
        g.bench_function(peer.name, |b| {
            b.iter(|| peer.ground(&pts, black_box(&mut out)))
        });
    }

    let mut fnl = fastnoise_lite::FastNoiseLite::new();
    fnl.set_noise_type(Some(fastnoise_lite::NoiseType::OpenSimplex2));
    fnl.set_frequency(Some(1.0));
    g.bench_function("fastnoise-lite", |b| {
        b.iter(|| {
            for (o, p) in out.iter_mut().zip(&pts) {
                let mut sum = 0.0;
                for k in 1..=9 {
                    let f = GROUND_STEP * k as f32;
                    sum += (1.0 / k as f32) * fnl.get_noise_3d(f * p[0], f * p[1], f * p[2]);
                }
                *o = sum;
            }
            black_box(&mut out);
        })
    });

    let simplex = noise::Simplex::new(0);
    g.bench_function("noise-rs", |b| {
        b.iter(|| {
            for (o, p) in out.iter_mut().zip(&pts) {
                let mut sum = 0.0;
                for k in 1..=9 {
                    let f = (GROUND_STEP * k as f32) as f64;
                    sum += (1.0 / k as f64)
                        * simplex.get([f * p[0] as f64, f * p[1] as f64, f * p[2] as f64]);
                }
                *o = sum as f32;
            }
            black_box(&mut out);
        })
    });
    g.finish();
}

criterion_group!(benches, kernels, ground);
criterion_main!(benches);
