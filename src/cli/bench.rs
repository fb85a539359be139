//! `planet bench`: the main speed figures of this machine, in a few seconds: the noise
//! kernels on every instruction set and kernel variant this CPU runs, beside simdnoise's at
//! the same register widths, the variant chosen for each, and the shells' build times.

use clap::Args;
use little_planet::Shell;
use little_planet::noise::batch;
use little_planet::noise::choice::{self, Family};
use little_planet::peers;
use little_planet::shells::{GroundField, PLANET_RADIUS};
use little_planet::simd::{self, Isa, Variant, with_isa};
use little_planet::sphere::{BaseSphere, uv_sphere};
use little_planet::{Params, Planet, Preset, shells};
use serde_json::json;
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

/// One row of the noise table: who ran, at what register width, ns per sample.
struct Row {
    name: String,
    /// Bits per register.
    width: u32,
    snoise3: f64,
    snoise4: f64,
    /// The nine-octave ground noise over the 1025 x 1025 sphere, ns per point.
    ground: f64,
}

fn register_bits(isa: Isa) -> u32 {
    match isa {
        Isa::Avx512 => 512,
        Isa::Avx2 => 256,
        Isa::Sse41 | Isa::Baseline => 128,
    }
}

pub fn run(args: BenchArgs) -> anyhow::Result<()> {
    if let Some(Err(why)) = choice::forced() {
        eprintln!("planet bench: {why}");
    }
    let rows = noise_rows();
    let isa = simd::isa();
    let chosen: Vec<(Family, &choice::Choice)> = Family::ALL
        .iter()
        .map(|&f| (f, choice::choice(isa, f)))
        .collect();
    let shells = shell_times();
    if args.json {
        print_json(isa, &rows, &chosen, &shells);
    } else {
        print_table(isa, &rows, &chosen, &shells);
    }
    Ok(())
}

/// The noise table: every instruction set and kernel variant this CPU runs, then the peers.
fn noise_rows() -> Vec<Row> {
    // The kernels on 65 536 samples (1-1.25 MiB of inputs and outputs, in L2), one thread.
    let n = 1 << 16;
    let [x, y, z, w] = [1, 2, 3, 4].map(|s| batch::sample_coords(n, s, 30.0));
    let mut out = vec![0.0f32; n];
    let per_sample = |secs: f64| secs * 1e9 / n as f64;
    // The ground's noise alone, as the peers benchmark: the 1025 x 1025 sphere, one thread.
    let points: Vec<[f32; 3]> = uv_sphere(1024, 1024)
        .dirs
        .iter()
        .map(|d| d.map(|c| c * PLANET_RADIUS))
        .collect();
    let mut ground_out = vec![0.0f32; points.len()];
    let per_point = |secs: f64| secs * 1e9 / points.len() as f64;
    let field = GroundField::new(&Params::default());

    let mut rows = Vec::new();
    for isa in simd::available() {
        for v in Variant::ALL {
            let snoise3 = per_sample(best(20, || {
                batch::snoise3_on(isa, v, [&x, &y, &z], &mut out)
            }));
            let snoise4 = per_sample(best(20, || {
                batch::snoise4_on(isa, v, [&x, &y, &z, &w], &mut out)
            }));
            let ground = per_point(best(2, || {
                with_isa(isa, || {
                    choice::with_variant(v, || field.elevation_batch(&points, &mut ground_out))
                })
            }));
            rows.push(Row {
                name: format!("little-planet {} {v}", isa.target_name()),
                width: register_bits(isa),
                snoise3,
                snoise4,
                ground,
            });
        }
    }
    for peer in peers::peers() {
        let snoise3 = per_sample(best(20, || peer.snoise3([&x, &y, &z], &mut out)));
        let snoise4 = per_sample(best(20, || peer.snoise4([&x, &y, &z, &w], &mut out)));
        let ground = per_point(best(2, || peer.ground(&points, &mut ground_out)));
        rows.push(Row {
            name: peer.name.to_string(),
            width: 32 * peer.lanes as u32,
            snoise3,
            snoise4,
            ground,
        });
    }
    rows
}

/// The shells' times, milliseconds, all cores.
struct ShellTimes {
    ground_1024: f64,
    /// The same ground with the moon's 400 craters.
    craters_1024: f64,
    /// A gas giant's ground (`ringed`'s bands and storms) at 1024 segments.
    gas_1024: f64,
    /// The night lights' 2048 x 1024 map (`night`), as the add-on bakes it.
    night_2048: f64,
    /// Every layer `planet maps` makes of the default planet at 4096 x 2048, written.
    maps_4096: f64,
    /// The viewer's per-frame update: water and clouds, buffers kept between frames.
    frame_256: f64,
    export_default: f64,
}

fn shell_times() -> ShellTimes {
    let p1024 = Params {
        segments: 1024,
        ..Params::default()
    };
    let base1024 = BaseSphere::new(p1024.sphere, 1024);
    let craters = Params {
        craters: 400,
        ..p1024.clone()
    };
    // Alternated, so that both see the same machine.
    let gas = Params {
        segments: 1024,
        ..Preset::Ringed.params()
    };
    let night = Preset::Night.params();
    let (mut ground_1024, mut craters_1024) = (f64::INFINITY, f64::INFINITY);
    let gas_1024 = best(3, || shells::build(Shell::Ground, &gas, &base1024)) * 1e3;
    let night_2048 = best(2, || little_planet::bake::bake_night(&night, 2048)) * 1e3;
    for _ in 0..5 {
        ground_1024 =
            ground_1024.min(best(1, || shells::build(Shell::Ground, &p1024, &base1024)) * 1e3);
        craters_1024 =
            craters_1024.min(best(1, || shells::build(Shell::Ground, &craters, &base1024)) * 1e3);
    }

    let mut p256 = Params::default();
    let mut animator = shells::Animator::new(&p256);
    let frame_256 = best(20, || {
        p256.time += 0.0667;
        animator
            .update(&p256)
            .iter()
            .map(|(_, m)| m.vertex_count())
            .sum::<usize>()
    }) * 1e3;

    let params = Params::default();
    let dir = std::env::temp_dir().join(format!("little-planet-bench-{}", std::process::id()));
    let export_default = best(5, || {
        let planet = Planet::build(&params, |_| {});
        little_planet::export::write(&planet, &params, little_planet::export::Format::Glb, &dir)
    }) * 1e3;
    let spec = little_planet::maps::MapSpec::new(
        &params,
        little_planet::maps::Layout::Equirect,
        4096,
        None,
        false,
    )
    .expect("the default planet's maps");
    let maps_dir = dir.join("maps");
    let _ = little_planet::atomic::prepare_dir(&maps_dir);
    let maps_4096 = best(3, || little_planet::maps::write(&params, &spec, &maps_dir)) * 1e3;
    let _ = std::fs::remove_dir_all(&dir);
    ShellTimes {
        ground_1024,
        craters_1024,
        gas_1024,
        night_2048,
        maps_4096,
        frame_256,
        export_default,
    }
}

fn print_json(isa: Isa, rows: &[Row], chosen: &[(Family, &choice::Choice)], t: &ShellTimes) {
    let rows: Vec<_> = rows
        .iter()
        .map(|r| {
            json!({"name": r.name, "width": r.width, "snoise3_ns": r.snoise3,
                   "snoise4_ns": r.snoise4, "ground_noise_ns": r.ground})
        })
        .collect();
    let chosen: serde_json::Map<_, _> = chosen
        .iter()
        .map(|(f, c)| (f.name().to_string(), json!(c.variant.name())))
        .collect();
    println!(
        "{}",
        json!({
            "isa": isa.target_name(),
            "threads": rayon::current_num_threads(),
            "noise": rows,
            "chosen": chosen,
            "ground_1024_ms": t.ground_1024,
            "ground_1024_400_craters_ms": t.craters_1024,
            "gas_giant_1024_ms": t.gas_1024,
            "night_lights_map_2048_ms": t.night_2048,
            "maps_4096_all_layers_ms": t.maps_4096,
            "frame_256_ms": t.frame_256,
            "export_default_ms": t.export_default,
        })
    );
}

fn print_table(isa: Isa, rows: &[Row], chosen: &[(Family, &choice::Choice)], t: &ShellTimes) {
    println!(
        "planet bench ({}, {} threads; best of several runs)",
        isa.target_name(),
        rayon::current_num_threads()
    );
    println!(
        "  noise, one thread, ns per sample        bits  snoise3  snoise4  ground (9 octaves)"
    );
    for r in rows {
        println!(
            "    {:36} {:4} {:8.2} {:8.2} {:8.2}",
            r.name, r.width, r.snoise3, r.snoise4, r.ground
        );
    }
    for (f, c) in chosen {
        let how = if c.forced {
            "LITTLE_PLANET_KERNEL".to_string()
        } else {
            let ns: Vec<String> = Variant::ALL
                .iter()
                .zip(&c.ns_per_sample)
                .map(|(v, t)| format!("{v} {t:.2}"))
                .collect();
            format!("calibrated: {} ns", ns.join(", "))
        };
        println!(
            "  {} runs {} {} ({how})",
            f.name(),
            isa.target_name(),
            c.variant
        );
    }
    println!(
        "  ground, 1024 segments, all cores {:8.1} ms",
        t.ground_1024
    );
    println!(
        "  the same, 400 craters             {:8.1} ms",
        t.craters_1024
    );
    println!("  gas giant ground, 1024           {:8.1} ms", t.gas_1024);
    println!(
        "  night lights map, 2048 x 1024     {:8.1} ms",
        t.night_2048
    );
    println!("  maps, every layer, 4096 x 2048    {:8.1} ms", t.maps_4096);
    println!("  water + clouds frame, 256        {:8.2} ms", t.frame_256);
    println!(
        "  default export (.glb), in process{:8.1} ms",
        t.export_default
    );
}
