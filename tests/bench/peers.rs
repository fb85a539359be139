//! This project's noise against the peers on one workload, in one run:
//! `cargo bench --bench peers`.
//!
//! The workload is the ground's noise alone: `sum_{k=1..9} (1/k) S3(s k p)` at every vertex
//! of the 1024-segment UV sphere of radius 300 (1025 x 1025 points), one thread, for
//! - `little-planet`: this project's webgl-noise `snoise3` (bit-exact with the original),
//!   batch SIMD path;
//! - `simdnoise` 3.1, its AVX2 `simplex_3d` (8 points a call; FMA enabled, as it ships);
//! - `fastnoise-lite` 1.1, OpenSimplex2 3D (its closest to simplex), per point;
//! - `noise` 0.9 (noise-rs), `Simplex`, per point (f64).
//!
//! The peers' simplex noises are other functions (other lattices, hashes and scales), so
//! this compares cost per sample, not values.

use criterion::{Criterion, criterion_group, criterion_main};
use little_planet::shells::GroundField;
use little_planet::sphere::uv_sphere;
use little_planet::{Params, shells::PLANET_RADIUS};
use noise::NoiseFn;
use std::hint::black_box;

const S: f32 = 0.01;

fn points() -> Vec<[f32; 3]> {
    uv_sphere(1024, 1024)
        .dirs
        .iter()
        .map(|d| d.map(|c| c * PLANET_RADIUS))
        .collect()
}

fn peers(c: &mut Criterion) {
    let pts = points();
    let n = pts.len();
    let mut out = vec![0.0f32; n];
    let mut group = c.benchmark_group("ground_noise_1025x1025");
    group.sample_size(10);
    group.throughput(criterion::Throughput::Elements(n as u64));

    let field = GroundField::new(&Params::default());
    group.bench_function("little-planet", |b| {
        b.iter(|| field.elevation_batch(&pts, black_box(&mut out)))
    });

    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        group.bench_function("simdnoise-avx2", |b| {
            b.iter(|| unsafe { simdnoise_ground(&pts, black_box(&mut out)) })
        });
    }

    let mut fnl = fastnoise_lite::FastNoiseLite::new();
    fnl.set_noise_type(Some(fastnoise_lite::NoiseType::OpenSimplex2));
    fnl.set_frequency(Some(1.0));
    group.bench_function("fastnoise-lite", |b| {
        b.iter(|| {
            for (o, p) in out.iter_mut().zip(&pts) {
                let mut sum = 0.0;
                for k in 1..=9 {
                    let f = S * k as f32;
                    sum += (1.0 / k as f32) * fnl.get_noise_3d(f * p[0], f * p[1], f * p[2]);
                }
                *o = sum;
            }
            black_box(&mut out);
        })
    });

    let simplex = noise::Simplex::new(0);
    group.bench_function("noise-rs", |b| {
        b.iter(|| {
            for (o, p) in out.iter_mut().zip(&pts) {
                let mut sum = 0.0;
                for k in 1..=9 {
                    let f = (S * k as f32) as f64;
                    sum += (1.0 / k as f64)
                        * simplex.get([f * p[0] as f64, f * p[1] as f64, f * p[2] as f64]);
                }
                *o = sum as f32;
            }
            black_box(&mut out);
        })
    });
    group.finish();
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn simdnoise_ground(pts: &[[f32; 3]], out: &mut [f32]) {
    use std::arch::x86_64::*;
    for (chunk, o) in pts.chunks(8).zip(out.chunks_mut(8)) {
        let mut xyz = [[0.0f32; 8]; 3];
        for (l, p) in chunk.iter().enumerate() {
            for a in 0..3 {
                xyz[a][l] = p[a];
            }
        }
        let mut sum = _mm256_setzero_ps();
        for k in 1..=9 {
            let f = _mm256_set1_ps(S * k as f32);
            let [x, y, z] = xyz.map(|v| unsafe { _mm256_mul_ps(_mm256_loadu_ps(v.as_ptr()), f) });
            let v = unsafe { simdnoise::avx2::simplex_3d(x, y, z, 0) };
            sum = _mm256_add_ps(sum, _mm256_mul_ps(_mm256_set1_ps(1.0 / k as f32), v));
        }
        let mut tmp = [0.0f32; 8];
        unsafe { _mm256_storeu_ps(tmp.as_mut_ptr(), sum) };
        o.copy_from_slice(&tmp[..o.len()]);
    }
}

criterion_group!(benches, peers);
criterion_main!(benches);
