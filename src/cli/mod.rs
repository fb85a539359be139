//! The `planet` subcommands.

mod accuracy;
mod bench;
mod export;
mod params;

use clap::{Parser, Subcommand};

/// The planet of "My Little Planet", computed on the CPU with smooth normals and exported
/// as glTF 2.0 and OBJ for Blender.
#[derive(Parser, Debug)]
#[command(name = "planet", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Build the planet and write it as glTF and/or OBJ (default: out/planet.glb).
    ///
    /// Parameters come from, later ones winning: the defaults, --preset, --config, the
    /// shorthands (--normals, --segments, --sphere, --seed), then each --set in order.
    /// Every file is written to a temporary name and renamed into place at the end, so a
    /// failed export changes nothing. `planet params` lists every parameter.
    Export(export::ExportArgs),
    /// List every parameter with its default, range and effect.
    Params(params::ParamsArgs),
    /// Measure each normal method's angular error against the true surface normal.
    Accuracy(accuracy::AccuracyArgs),
    /// Measure this machine: noise per sample, ground, per-frame update, export.
    Bench(bench::BenchArgs),
}

pub fn run() -> anyhow::Result<()> {
    match Cli::parse().command {
        Command::Export(a) => export::run(a),
        Command::Params(a) => params::run(a),
        Command::Accuracy(a) => accuracy::run(a),
        Command::Bench(a) => bench::run(a),
    }
}
