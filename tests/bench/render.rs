//! Frame time of each shading mode: the default planet rendered offscreen at 1024x1024
//! with 4x MSAA (where the adapter has it) and read back, on whatever adapter `Gpu::headless`
//! finds (lavapipe on a machine without a GPU).
//!
//! `cargo bench --bench render`

use criterion::{Criterion, criterion_group, criterion_main};
use little_planet::render::offscreen::{self, render_image};
use little_planet::render::{Gpu, Look, Renderer, Shading, View};
use little_planet::{Params, Planet};
use std::time::Duration;

fn shading_modes(c: &mut Criterion) {
    let gpu = Gpu::headless().expect("a GPU adapter (or lavapipe)");
    let params = Params::default();
    let planet = Planet::build(&params, |_| {});
    let samples = gpu.msaa_samples(offscreen::FORMAT, 4);
    let mut renderer = Renderer::new(&gpu, offscreen::FORMAT, samples);
    renderer.set_planet(&gpu, &planet);
    let look = Look::new(&params);
    let mut group = c.benchmark_group(format!("render 1024x1024 ({})", gpu.describe()));
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(8));
    for mode in Shading::ALL {
        let view = View {
            shading: mode,
            ..View::default()
        };
        group.bench_function(mode.name(), |b| {
            b.iter(|| render_image(&gpu, &mut renderer, 1024, 1024, &view, &look).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, shading_modes);
criterion_main!(benches);
