//! `planet view`: the interactive window.

use super::params::ParamArgs;
use super::render::ShadingArgs;
use clap::Args;
use little_planet::render::View;
use little_planet::viewer::{self, ViewerOptions};
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct ViewArgs {
    #[command(flatten)]
    params: ParamArgs,
    #[command(flatten)]
    shading: ShadingArgs,
    /// Window size in pixels, WxH.
    #[arg(long, value_name = "WxH", default_value = "1280x800")]
    size: String,
    /// Render this many frames, then exit (for tests and scripted captures).
    #[arg(long, value_name = "N")]
    frames: Option<u32>,
    /// With --frames: write the last frame (window contents, panel included) to this PNG.
    #[arg(long, value_name = "FILE.png", requires = "frames")]
    screenshot: Option<PathBuf>,
    /// Folder for exports and F12 screenshots.
    #[arg(long, value_name = "DIR", default_value = "out")]
    out: PathBuf,
}

pub fn run(args: ViewArgs) -> anyhow::Result<()> {
    let (shading, normals) = args.shading.resolve()?;
    let params = args.params.resolve_with(&[("normals", &normals)])?;
    let invalid = |key: &str, value: &str, allowed: &str| {
        little_planet::ParamError::invalid(key, value, allowed)
    };
    let size = super::params::parse_size(&args.size, 64, "1280x800")?;
    if args.frames == Some(0) {
        return Err(invalid("--frames", "0", "at least 1").into());
    }
    if let Some(path) = &args.screenshot {
        little_planet::atomic::prepare_file(path)?;
    }
    let start = std::time::Instant::now();
    let frames = viewer::run(ViewerOptions {
        params,
        view: View {
            shading,
            ..View::default()
        },
        size,
        frames: args.frames,
        screenshot: args.screenshot.clone(),
        out_dir: args.out,
    })?;
    if let Some(path) = &args.screenshot {
        println!(
            "rendered {frames} frames in {:.1} s; wrote {}",
            start.elapsed().as_secs_f64(),
            path.display()
        );
    }
    Ok(())
}
