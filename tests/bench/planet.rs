//! Criterion benchmarks: `cargo bench --bench planet` (add `-- NAME` to pick some).
//!
//! - `noise/*`: the batch kernels, per 4096 samples, one thread.
//! - `ground/*`: the ground shell (elevation, analytic normals, colours), all cores.
//! - `frame/256`: the per-frame update of the animated shells: water and clouds
//!   displaced, with normals, and the clouds cut, all cores.
//! - `export/default`: the default planet built and encoded as .glb, and written.
//! - `animation/*`: `--animate 1` at 24 fps (25 frames of water and clouds) built in
//!   parallel over frames and measured (an export's first pass; the second builds them
//!   again as it writes), all cores.
//! - `bake/*`: `--texture N`: the ground's colour and normal maps baked (and PNG-encoded)
//!   for the 64-segment ground, all cores.

#![allow(clippy::field_reassign_with_default)]

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use little_planet::noise::batch;
use little_planet::sphere::BaseSphere;
use little_planet::{Params, Planet, Shell, shells};
use std::hint::black_box;

fn noise(c: &mut Criterion) {
    let n = 4096;
    let [x, y, z, w] = [1, 2, 3, 4].map(|s| batch::sample_coords(n, s, 30.0));
    let mut out = vec![0.0f32; n];
    let mut g = vec![vec![0.0f32; n]; 4];
    let mut group = c.benchmark_group("noise");
    group.throughput(Throughput::Elements(n as u64));
    group.bench_function("snoise3", |b| {
        b.iter(|| batch::snoise3_batch(&x, &y, &z, black_box(&mut out)))
    });
    group.bench_function("snoise4", |b| {
        b.iter(|| batch::snoise4_batch(&x, &y, &z, &w, black_box(&mut out)))
    });
    group.bench_function("cnoise3", |b| {
        b.iter(|| batch::cnoise3_batch(&x, &y, &z, black_box(&mut out)))
    });
    group.bench_function("cnoise4", |b| {
        b.iter(|| batch::cnoise4_batch(&x, &y, &z, &w, black_box(&mut out)))
    });
    group.bench_function("snoise3_grad", |b| {
        let [gx, gy, gz, _] = &mut g[..] else {
            unreachable!()
        };
        b.iter(|| batch::snoise3_grad_batch(&x, &y, &z, black_box(&mut out), [gx, gy, gz]))
    });
    group.bench_function("snoise4_grad", |b| {
        let [gx, gy, gz, gw] = &mut g[..] else {
            unreachable!()
        };
        b.iter(|| {
            batch::snoise4_grad_batch([&x, &y, &z, &w], black_box(&mut out), [gx, gy, gz, gw])
        })
    });
    group.finish();
}

fn ground(c: &mut Criterion) {
    let mut group = c.benchmark_group("ground");
    group.sample_size(20);
    for segments in [256u32, 1024] {
        let mut params = Params::default();
        params.segments = segments;
        let base = BaseSphere::new(params.sphere, segments);
        group.throughput(Throughput::Elements(base.vertex_count() as u64));
        group.bench_with_input(BenchmarkId::from_parameter(segments), &base, |b, base| {
            b.iter(|| shells::build(Shell::Ground, &params, base))
        });
    }
    group.finish();
}

fn frame(c: &mut Criterion) {
    let mut group = c.benchmark_group("frame");
    group.sample_size(30);
    for segments in [256u32, 1024] {
        let mut params = Params::default();
        params.segments = segments;
        let base = BaseSphere::new(params.sphere, segments);
        let mut tau = 0.0f32;
        // The viewer's path: buffers kept from frame to frame.
        let mut animator = shells::Animator::new(&params);
        group.throughput(Throughput::Elements(base.vertex_count() as u64));
        group.bench_function(BenchmarkId::from_parameter(segments), |b| {
            b.iter(|| {
                tau += 0.0667; // one 60 Hz frame at 4 units per second
                params.time = tau;
                animator
                    .update(&params)
                    .iter()
                    .map(|(_, m)| m.vertex_count())
                    .sum::<usize>()
            })
        });
    }
    group.finish();
}

fn export(c: &mut Criterion) {
    let params = Params::default();
    let dir = std::env::temp_dir().join("little-planet-bench");
    let mut group = c.benchmark_group("export");
    group.sample_size(20);
    group.bench_function("default", |b| {
        b.iter(|| {
            let planet = Planet::build(&params, |_| {});
            little_planet::export::write(&planet, &params, little_planet::export::Format::Glb, &dir)
                .unwrap()
        })
    });
    group.finish();
}

fn bake(c: &mut Criterion) {
    let mut params = Params::default();
    params.segments = 64;
    let base = BaseSphere::new(params.sphere, params.segments);
    let ground = shells::build(Shell::Ground, &params, &base);
    let mut group = c.benchmark_group("bake");
    group.sample_size(10);
    for n in [1024u32, 4096] {
        group.throughput(Throughput::Elements(n as u64 * n as u64 / 2));
        group.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, &n| {
            b.iter(|| little_planet::bake::bake_ground(&params, black_box(&ground), n))
        });
    }
    group.finish();
}

fn animation(c: &mut Criterion) {
    use little_planet::animation::{Animation, Frames};
    let mut group = c.benchmark_group("animation");
    group.sample_size(10);
    for segments in [256u32, 1024] {
        let mut params = Params::default();
        params.segments = segments;
        let a = Animation::new(1.0, 24, false).unwrap();
        group.throughput(Throughput::Elements(a.frame_count() as u64));
        group.bench_function(BenchmarkId::from_parameter(segments), |b| {
            // Every frame built once (what an export's first pass does).
            b.iter(|| Frames::new(black_box(&params), a, |_| {}).info.len())
        });
    }
    group.finish();
}

criterion_group!(benches, noise, ground, frame, export, bake, animation);
criterion_main!(benches);
