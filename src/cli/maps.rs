//! `planet maps`.

use super::params::ParamArgs;
use clap::Args;
use little_planet::animation::Animation;
use little_planet::maps::{self, Layer, Layout, MapSpec};
use std::path::PathBuf;
use std::time::Instant;

#[derive(Args, Debug)]
pub struct MapsArgs {
    #[command(flatten)]
    params: ParamArgs,
    /// equirect: one 2:1 image, row 0 north, u as the UV sphere's; cube: six faces px, nx,
    /// py, ny, pz, nz in OpenGL's (and KTX2's, glTF's, three.js's) order and orientation.
    #[arg(long, value_name = "LAYOUT", default_value = "equirect", value_parser = super::keyword::<Layout>())]
    layout: Layout,
    /// The equirectangular width (the map is N x N/2; even, up to 65536), or the cube's
    /// face side (up to 32768).
    #[arg(long, value_name = "N", default_value_t = 2048)]
    size: u32,
    /// The layers, comma-separated (default: every layer this planet has): height (16-bit),
    /// albedo, normal (object space), normal_tangent (equirect only), roughness, water
    /// (mask), depth (16-bit), clouds, emission (night lights), biome (8-bit ids).
    #[arg(long, value_name = "LIST", value_delimiter = ',', value_parser = super::keyword::<Layer>())]
    layers: Option<Vec<Layer>>,
    /// Heights and depths as 32-bit float TIFFs (height.tif) instead of 16-bit PNGs.
    #[arg(long)]
    float32: bool,
    /// The clouds of every frame of an animation this many seconds long
    /// (clouds_0001.png, ...; tau advances 4 per second from `time`).
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    animate: Option<f32>,
    /// With --animate: frames per second, 1 to 240.
    #[arg(long, value_name = "N", default_value_t = little_planet::animation::DEFAULT_FPS)]
    fps: u32,
    /// With --animate: a seamless loop, the last frame equal to the first.
    #[arg(long = "loop", requires = "animate")]
    looped: bool,
    /// Output folder (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out/maps")]
    out: PathBuf,
    /// No summary line.
    #[arg(long, short)]
    quiet: bool,
}

pub fn run(args: MapsArgs) -> anyhow::Result<()> {
    let start = Instant::now();
    let params = args.params.resolve()?;
    let mut spec = MapSpec::new(
        &params,
        args.layout,
        args.size,
        args.layers.as_deref(),
        args.float32,
    )?;
    let params = match args.animate {
        Some(seconds) => {
            let a = Animation::new(seconds, args.fps, args.looped)?;
            spec.animation = Some(a);
            a.params(&params)
        }
        None => params,
    };
    maps::check_memory(&spec, false)?;
    little_planet::atomic::prepare_dir(&args.out)?;
    let files = maps::write(&params, &spec, &args.out)?;
    if !args.quiet {
        let (w, h) = spec.image_size();
        println!(
            "wrote {} maps of {w}x{h} ({}) and maps.json into {} in {:.0} ms",
            files.len() - 2,
            spec.layers
                .iter()
                .map(|l| l.name())
                .collect::<Vec<_>>()
                .join(", "),
            args.out.display(),
            start.elapsed().as_secs_f64() * 1000.0
        );
    }
    Ok(())
}
