//! The `planet` subcommands.

mod accuracy;
mod bench;
mod export;
mod maps;
mod params;
#[cfg(feature = "gpu")]
mod render;
#[cfg(feature = "gpu")]
mod view;

use clap::builder::{PossibleValuesParser, TypedValueParser};
use clap::{Parser, Subcommand};
use little_planet::keyword::Keyword;

/// clap's parser for a keyword enum: a bad value is a usage error (exit status 2) that
/// lists the allowed names, and `--help` shows them.
pub fn keyword<K: Keyword + Send + Sync>() -> impl TypedValueParser<Value = K> {
    PossibleValuesParser::new(K::NAMES)
        .map(|name| K::from_keyword(&name).expect("clap accepted only a listed name"))
}

/// The planet of "My Little Planet", computed on the CPU with smooth normals and exported
/// as glTF 2.0, OBJ, USD and .blend.
#[derive(Parser, Debug)]
#[command(name = "planet", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Build the planet and write it as glTF, OBJ, USD or a .blend (default: out/planet.glb).
    ///
    /// Parameters come from, later ones winning: the defaults, --preset, --config, the
    /// shorthands (--normals, --segments, --sphere, --seed), then each --set in order.
    /// Every file is written to a temporary name and renamed into place at the end, so a
    /// failed export changes nothing. `planet params` lists every parameter.
    Export(export::ExportArgs),
    /// Write texture maps of the planet, without a mesh: height, albedo, normals,
    /// roughness, water, clouds, emission and biomes (default: every layer, into out/maps).
    ///
    /// Each texel is the planet's field at its centre's direction, through the meshes'
    /// kernels: seamless, and a cube's face edges agree. maps.json lists what each file
    /// holds (layer, face, size, bits, a 16-bit map's scale and offset, the biome ids) and
    /// the parameters. The maps are made and written in bands, so any size fits in memory.
    Maps(maps::MapsArgs),
    /// List every parameter with its default, range and effect.
    Params(params::ParamsArgs),
    /// Measure each normal method's angular error against the true surface normal.
    Accuracy(accuracy::AccuracyArgs),
    /// Measure this machine: noise per sample, ground, per-frame update, export.
    ///
    /// The noise rows: every instruction set and kernel variant this CPU runs, beside
    /// simdnoise's at the same register width, and the variant chosen for each kernel
    /// (LITTLE_PLANET_KERNEL=pair-table|pair-computed|single-table|single-computed forces
    /// one; every variant gives the same bits).
    Bench(bench::BenchArgs),
    /// Render the planet to a PNG with the original's shading, without a window
    /// (default: out/planet.png, the original's camera, 1024x1024).
    ///
    /// Runs on any GPU, or on a CPU through a software Vulkan driver (Mesa's lavapipe).
    /// --shading picks the shading normal: cpu (the mesh's normals), dfdx (the paper's
    /// screen-space derivative normals), split (left cpu, right dfdx) or pixel (the exact
    /// normal evaluated per fragment, the paper's third method); --normals picks
    /// the mesh's normals (analytic, average, flat), as on export.
    #[cfg(feature = "gpu")]
    Render(render::RenderArgs),
    /// Render the same view with cpu, dfdx and pixel shading side by side, with zoomed
    /// insets, and print how far each mode's normals are from the exact surface normal and
    /// how faceted each looks (default: out/compare.png).
    #[cfg(feature = "gpu")]
    Compare(render::CompareArgs),
    /// Open a window: orbit the planet (left drag rotates, right drag pans, the wheel
    /// zooms), change every parameter in the side panel, animate water and clouds, export.
    ///
    /// Keys: F12 saves a screenshot into out/, Space plays or pauses, W toggles the
    /// wireframe, N cycles the shading mode.
    #[cfg(feature = "gpu")]
    View(view::ViewArgs),
}

impl Cli {
    /// Whether the command opens a GPU adapter (render, compare, view).
    pub fn uses_gpu(&self) -> bool {
        match self.command {
            Command::Export(_)
            | Command::Maps(_)
            | Command::Params(_)
            | Command::Accuracy(_)
            | Command::Bench(_) => false,
            #[cfg(feature = "gpu")]
            Command::Render(_) | Command::Compare(_) | Command::View(_) => true,
        }
    }
}

pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Export(a) => export::run(a),
        Command::Maps(a) => maps::run(a),
        Command::Params(a) => params::run(a),
        Command::Accuracy(a) => accuracy::run(a),
        Command::Bench(a) => bench::run(a),
        #[cfg(feature = "gpu")]
        Command::Render(a) => render::run_render(a),
        #[cfg(feature = "gpu")]
        Command::Compare(a) => render::run_compare(a),
        #[cfg(feature = "gpu")]
        Command::View(a) => view::run(a),
    }
}
