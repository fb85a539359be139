//! `planet bench`: the main speed figures of this machine, in a few seconds.

use clap::Args;
use little_planet::Shell;
use little_planet::noise::batch;
use little_planet::sphere::BaseSphere;
use little_planet::{Params, Planet, shells};
use std::time::Instant;

#[derive(Args, Debug)]
pub struct BenchArgs {
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

/// The best of `runs` timings of `f`, in seconds (the least disturbed run).
fn best<T>(runs: usize, mut f: impl FnMut() -> T) -> f64 {
    (0..runs)
        .map(|_| {
            let t = Instant::now();
            std::hint::black_box(f());
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

pub fn run(args: BenchArgs) -> anyhow::Result<()> {
    // The kernels on 65 536 samples (1-1.25 MiB of inputs and outputs, in L2), one thread.
    let n = 1 << 16;
    let [x, y, z, w] = [1, 2, 3, 4].map(|s| batch::sample_coords(n, s, 30.0));
    let mut out = vec![0.0f32; n];
    let per_sample = |secs: f64| secs * 1e9 / n as f64;
    let snoise3_ns = per_sample(best(40, || batch::snoise3_batch(&x, &y, &z, &mut out)));
    let snoise4_ns = per_sample(best(40, || batch::snoise4_batch(&x, &y, &z, &w, &mut out)));

    let p1024 = Params {
        segments: 1024,
        ..Params::default()
    };
    let base1024 = BaseSphere::new(p1024.sphere, 1024);
    let ground_1024_ms = best(3, || shells::build(Shell::Ground, &p1024, &base1024)) * 1e3;

    // The viewer's per-frame update: water and clouds, buffers kept between frames.
    let mut p256 = Params::default();
    let mut animator = shells::Animator::new(&p256);
    let frame_256_ms = best(20, || {
        p256.time += 0.0667;
        animator.update(&p256).1.vertex_count()
    }) * 1e3;

    let params = Params::default();
    let dir = std::env::temp_dir().join(format!("little-planet-bench-{}", std::process::id()));
    let export_default_ms = best(5, || {
        let planet = Planet::build(&params, |_| {});
        little_planet::export::write(&planet, &params, little_planet::export::Format::Glb, &dir)
    }) * 1e3;
    let _ = std::fs::remove_dir_all(&dir);

    let isa = little_planet::simd::isa().label();
    let threads = rayon::current_num_threads();
    if args.json {
        println!(
            "{}",
            serde_json::json!({
                "isa": isa,
                "threads": threads,
                "snoise3_ns": snoise3_ns,
                "snoise4_ns": snoise4_ns,
                "ground_1024_ms": ground_1024_ms,
                "frame_256_ms": frame_256_ms,
                "export_default_ms": export_default_ms,
            })
        );
    } else {
        println!("planet bench ({isa}, {threads} threads; best of several runs)");
        println!("  snoise3, one thread              {snoise3_ns:8.2} ns per sample");
        println!("  snoise4, one thread              {snoise4_ns:8.2} ns per sample");
        println!("  ground, 1024 segments, all cores {ground_1024_ms:8.1} ms");
        println!("  water + clouds frame, 256        {frame_256_ms:8.2} ms");
        println!("  default export (.glb), in process{export_default_ms:8.1} ms");
    }
    Ok(())
}
