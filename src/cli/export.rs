//! `planet export`.

use super::params::{NormalsArg, ParamArgs};
use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use little_planet::Planet;
use little_planet::Shell;
use little_planet::animation::Animation;
use little_planet::export::{self, BlendOptions, ExportOptions, Format};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

#[derive(Args, Debug)]
pub struct ExportArgs {
    #[command(flatten)]
    params: ParamArgs,
    #[command(flatten)]
    normals: NormalsArg,
    // The help names each format's files as the formats do.
    #[arg(long, value_name = "FORMAT", default_value = "glb", value_parser = super::keyword::<Format>(), help = Format::help())]
    format: Format,
    /// Bake the ground's colour and tangent-space normal map, N x N/2 (e.g. 2048 or
    /// 4096), into every format: glTF (baseColorTexture, normalTexture, TANGENT), OBJ
    /// (ground_color.png, ground_normal.png in the .mtl), USD (the same PNGs, as
    /// UsdUVTextures) and blend. A coarse mesh then
    /// shades like the exact surface. UV sphere only.
    #[arg(long, value_name = "N")]
    texture: Option<u32>,
    /// Export an animation of this many seconds: the water and clouds of every frame
    /// (tau advances 4 per second from `time`), the rest once. glTF: one animation, a
    /// flipbook per shell; OBJ: water_0001.obj, clouds_0001.obj, ... per frame; USD: time
    /// samples, frame k at time code k (from 1); blend: the scene's frame range and rate
    /// set, so Play shows it.
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    animate: Option<f32>,
    /// With --animate: frames per second, 1 to 240.
    #[arg(long, value_name = "N", default_value_t = little_planet::animation::DEFAULT_FPS)]
    fps: u32,
    /// With --animate: a seamless loop, the last frame equal to the first (the water and
    /// cloud noise cross-faded over the period; see `planet params`, loop_period).
    #[arg(long = "loop", requires = "animate")]
    looped: bool,
    /// The glTF light for its clients: blender (pi x 683 lux, which Blender's importer
    /// reads as a sun of strength pi) or viewer (pi lux, for three.js, the Khronos Sample
    /// Viewer and the web's glTF viewers, which read lux as it is). The .blend and the USD
    /// are right either way.
    #[arg(long, value_name = "CLIENT", default_value = "blender", value_parser = super::keyword::<export::gltf::Light>())]
    light: export::gltf::Light,
    /// With --format blend: the Blender to run (default: `blender` on PATH).
    #[arg(long, value_name = "PATH")]
    blender: Option<PathBuf>,
    /// With --format blend: the scene's render size, WxH.
    #[arg(long, value_name = "WxH", default_value = "1024x1024")]
    size: String,
    /// With --format blend: the scene's Cycles samples per pixel, 1 to 65536.
    #[arg(long, value_name = "N", default_value_t = export::blend::DEFAULT_SAMPLES)]
    samples: u32,
    /// Output folder (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out")]
    out: PathBuf,
    /// No progress bar and no summary line.
    #[arg(long, short)]
    quiet: bool,
}

/// A progress bar on stderr, hidden when `quiet` or when stderr is not a terminal.
pub fn progress(len: u64, quiet: bool) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(Some(len), ProgressDrawTarget::stderr());
    if quiet || !std::io::stderr().is_terminal() {
        bar.set_draw_target(ProgressDrawTarget::hidden());
    }
    bar.set_style(
        ProgressStyle::with_template("{spinner} [{bar:30}] {pos}/{len} {msg}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar
}

pub fn run(args: ExportArgs) -> anyhow::Result<()> {
    let start = Instant::now();
    let params = args
        .params
        .resolve_with(&[("normals", &args.normals.normals)])?;
    let format = args.format;
    let blend = blend_options(&args, format)?;
    if let Some(n) = args.texture {
        little_planet::bake::check_texture(n, &params)?;
    } else if params.has_night_lights() && !args.quiet {
        eprintln!(
            "note: the night lights travel as an emissive map, which only --texture bakes: \
             add --texture N (e.g. --texture 2048) to export them"
        );
    }
    let animation = animation(&args, &params, format)?;
    let params = animation.map_or(params.clone(), |a| a.params(&params));
    // Fail on an unusable output folder before any work.
    little_planet::atomic::prepare_dir(&args.out)?;

    let frames_len = animation.map_or(0, |a| a.frame_count() as u64);
    let bar = progress(Shell::COUNT as u64 + 1 + frames_len, args.quiet);
    bar.set_message(Shell::ALL[0].name());
    let planet = Planet::build(&params, |shell| {
        bar.inc(1);
        bar.set_message(format!("{shell} done"));
    });
    let frames = animation.map(|a| {
        bar.set_message(format!("{} frames", a.frame_count()));
        little_planet::animation::Frames::new(&params, a, |_| bar.inc(1))
    });
    bar.set_message(match (&blend, args.texture) {
        (Some(_), _) => "Blender is building planet.blend".to_string(),
        (None, Some(n)) => format!("baking {n}x{} textures, writing", n / 2),
        (None, None) => "writing".to_string(),
    });
    let opts = ExportOptions {
        frames: frames.as_ref(),
        blend,
        texture: args.texture,
        light: args.light,
    };
    let files = export::write_with(&planet, &params, format, &args.out, &opts)?;
    bar.finish_and_clear();

    if !args.quiet {
        let mut names: Vec<String> = files.iter().map(|p| p.display().to_string()).collect();
        if names.len() > 12 {
            let n = names.len();
            names = vec![format!("{n} files into {}", args.out.display())];
        }
        let shells: Vec<String> = planet
            .iter()
            .map(|(s, m)| match frames.as_ref().and_then(|f| f.info_of(s)) {
                Some(info) => {
                    let info: Vec<_> = info.collect();
                    format!(
                        "{s} {} frames of {}v/{}t on average",
                        info.len(),
                        info.iter().map(|m| m.vertices).sum::<usize>() / info.len(),
                        info.iter().map(|m| m.indices / 3).sum::<usize>() / info.len()
                    )
                }
                None => format!("{s} {}v/{}t", m.vertex_count(), m.triangle_count()),
            })
            .collect();
        println!(
            "exported {} ({}) in {:.0} ms on {}",
            names.join(", "),
            shells.join(", "),
            start.elapsed().as_secs_f64() * 1000.0,
            little_planet::simd::isa().target_name()
        );
    }
    Ok(())
}

/// The animation of `--animate` (checked, and estimated against the memory and the disk
/// before any work), or `None`.
fn animation(
    args: &ExportArgs,
    params: &little_planet::Params,
    format: Format,
) -> anyhow::Result<Option<Animation>> {
    let Some(seconds) = args.animate else {
        return Ok(None);
    };
    let a = Animation::new(seconds, args.fps, args.looped)?;
    export::check_animation(&a, params, format, &args.out)?;
    Ok(Some(a))
}

/// The Blender options for `--format blend` (found and checked before any work), or `None`
/// for the other formats, which ignore them.
fn blend_options(args: &ExportArgs, format: Format) -> anyhow::Result<Option<BlendOptions>> {
    if format != Format::Blend {
        return Ok(None);
    }
    let size = super::params::parse_size(&args.size, 16, "1024x1024")?;
    if !(1..=65536).contains(&args.samples) {
        return Err(little_planet::ParamError::invalid(
            "--samples",
            args.samples,
            "a whole number from 1 to 65536",
        )
        .into());
    }
    Ok(Some(BlendOptions {
        blender: export::blend::find_blender(args.blender.as_deref())?,
        size,
        samples: args.samples,
    }))
}
