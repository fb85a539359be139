//! The lab: the searches that found the constants `planet` ships with (the figures'
//! cameras, the presets of Figures 2 and 3) and the tools that write README.md's pictures.
//! Not the product, and not run by CI, which builds it so that it keeps compiling.
//!
//! `cargo run --release --example lab -- --help`; PERFORMANCE.md gives each command with
//! what it found.

mod blender;
mod figures;
mod kernels;
#[path = "../suite/measure.rs"]
mod measure;
mod ops;
#[path = "../suite/tools.rs"]
mod tools;

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::{Command, Output};

/// The lab's searches and picture writers (dev-only; see tests/lab/main.rs).
#[derive(Parser)]
struct Lab {
    #[command(subcommand)]
    task: Task,
}

#[derive(Subcommand)]
enum Task {
    /// Search the orbit camera of each paper figure (minutes on lavapipe).
    FigureCameras {
        /// Only this figure (1 to 5).
        #[arg(long)]
        figure: Option<u32>,
    },
    /// Search the presets of Figures 2 and 3 (minutes on lavapipe).
    FigurePresets {
        /// Only this figure (2 or 3).
        #[arg(long)]
        figure: Option<u32>,
    },
    /// Write tests/images/figure-N.png: each figure beside its re-render.
    FigureImages,
    /// Write tests/images/blender.png: planet render, the .blend in Cycles, a plain import.
    BlenderImages,
    /// Write tests/images/blender-textures.png and print the texture measure.
    TextureImages,
    /// Render the .blend in Eevee under xvfb-run and print the Blender measure.
    Eevee,
    /// Write tests/images/blender-addon.png: the add-on's planet and panel in Blender's
    /// window under xvfb-run (needs out/little_planet_blender.zip: src/python/build.sh).
    AddonImage,
    /// Count the vector operations of one noise sample, by kind, per kernel variant.
    OpCount,
    /// Build the ground at `segments` `runs` times and print each time (a target for
    /// `perf record`: PERFORMANCE.md, "Noise per instruction set").
    GroundProfile {
        #[arg(long, default_value_t = 1024)]
        segments: u32,
        #[arg(long, default_value_t = 20)]
        runs: usize,
    },
    /// Run one noise kernel on one instruction set and variant over `runs` x 65 536
    /// samples, `planet bench`'s inputs (a target for `valgrind --tool=callgrind`, whose
    /// count over the samples is the instructions a sample).
    NoiseProfile {
        #[command(flatten)]
        job: kernels::KernelArgs,
        #[arg(long, default_value_t = 20)]
        runs: usize,
    },
    /// Time one noise kernel variant against simdnoise at the same register width, the
    /// two in alternation, and print the median ratio of `rounds` rounds.
    NoiseRatio {
        #[command(flatten)]
        job: kernels::KernelArgs,
        #[arg(long, default_value_t = 300)]
        rounds: usize,
    },
}

/// The `planet` binary beside this example (`target/<profile>/planet`), built if missing.
fn planet_bin() -> PathBuf {
    let exe = std::env::current_exe().expect("the lab's own path");
    let bin = exe
        .parent()
        .and_then(|examples| examples.parent())
        .map(|profile| profile.join("planet"))
        .expect("target/<profile>/examples/lab");
    if !bin.is_file() {
        let ok = Command::new("cargo")
            .args(["build", "--release", "--bin", "planet"])
            .status()
            .is_ok_and(|s| s.success());
        assert!(ok, "cargo build --release --bin planet failed");
    }
    bin
}

/// Runs `planet` with `args`.
pub fn planet(args: &[&str]) -> Output {
    Command::new(planet_bin()).args(args).output().unwrap()
}

/// A fresh empty folder under the system's temporary folder.
pub fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("lp-lab-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn main() {
    let lab = Lab::parse();
    match lab.task {
        Task::GroundProfile { segments, runs } => return ground_profile(segments, runs),
        Task::OpCount => return ops::op_count(),
        Task::NoiseProfile { job, runs } => return kernels::noise_profile(job, runs),
        Task::NoiseRatio { job, rounds } => return kernels::noise_ratio(job, rounds),
        _ => {}
    }
    // The lab needs its tools: a missing one is a failure here, not a skip.
    // SAFETY: set before any thread is started.
    unsafe { std::env::set_var("LITTLE_PLANET_REQUIRE_TOOLS", "1") };
    let gpu = || tools::gpu().expect("required above");
    let blender = || tools::need(tools::Tool::Blender).expect("required above");
    match lab.task {
        Task::FigureCameras { figure } => figures::cameras(gpu(), figure),
        Task::FigurePresets { figure } => figures::presets(gpu(), figure),
        Task::FigureImages => figures::images(gpu()),
        Task::BlenderImages => blender::images(gpu(), &blender()),
        Task::TextureImages => blender::texture_images(&blender()),
        Task::AddonImage => blender::addon_image(
            &tools::need(tools::Tool::XvfbRun).expect("required above"),
            &blender(),
            &tools::need(tools::Tool::AddonZip).expect("required above"),
        ),
        Task::GroundProfile { .. }
        | Task::OpCount
        | Task::NoiseProfile { .. }
        | Task::NoiseRatio { .. } => {
            unreachable!("handled above")
        }
        Task::Eevee => blender::eevee(
            gpu(),
            &tools::need(tools::Tool::XvfbRun).expect("required above"),
            &blender(),
        ),
    }
}

fn ground_profile(segments: u32, runs: usize) {
    use little_planet::{Params, Shell, shells, sphere::BaseSphere};
    let p = Params {
        segments,
        ..Params::default()
    };
    let base = BaseSphere::new(p.sphere, segments);
    let mut buffers = shells::ShellBuffers::default();
    for _ in 0..runs {
        let t = std::time::Instant::now();
        shells::build_into(Shell::Ground, &p, &base, &mut buffers);
        println!(
            "ground {segments}: {:.1} ms",
            t.elapsed().as_secs_f64() * 1e3
        );
    }
}
