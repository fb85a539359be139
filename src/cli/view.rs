//! `planet view`: the interactive window.

use super::params::ParamArgs;
use clap::Args;
use little_planet::render::{NormalMode, View};
use little_planet::viewer::{self, ViewerOptions};
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct ViewArgs {
    #[command(flatten)]
    params: ParamArgs,
    /// Shading normals to start with: cpu, dfdx or split (N cycles them).
    #[arg(long, value_name = "MODE", default_value = "cpu")]
    normals: String,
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
    let params = args.params.resolve()?;
    let invalid = |key: &str, value: &str, allowed: &str| little_planet::ParamError::Invalid {
        key: key.into(),
        value: value.into(),
        allowed: allowed.into(),
    };
    let normals: NormalMode = args
        .normals
        .parse()
        .map_err(|a: String| invalid("--normals", &args.normals, &a))?;
    let size = super::render::parse_size(&args.size, 64, "1280x800")?;
    if args.frames == Some(0) {
        return Err(invalid("--frames", "0", "at least 1").into());
    }
    if let Some(path) = &args.screenshot {
        let dir = path.parent().filter(|d| !d.as_os_str().is_empty());
        little_planet::export::atomic::prepare_dir(dir.unwrap_or(std::path::Path::new(".")))?;
    }
    let start = std::time::Instant::now();
    let frames = viewer::run(ViewerOptions {
        params,
        view: View {
            normals,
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
