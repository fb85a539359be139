//! `planet render` and `planet compare`: pictures without a window.

use super::params::{NormalsArg, ParamArgs, parse_size};
use anyhow::Context;
use clap::Args;
use little_planet::render::metrics::{NormalStats, measure};
use little_planet::render::offscreen::{self, render_image};
use little_planet::render::probe::Probe;
use little_planet::render::{Gpu, Look, Renderer, RgbaImage, Shading, View, compare, figures};
use little_planet::scene::{
    MAX_DISTANCE, MAX_PITCH_DEG, MIN_DISTANCE, OrbitCamera, TAU_PER_SECOND,
};
use little_planet::{ParamError, Params, Planet};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The camera and image options `render` and `compare` share.
#[derive(Args, Debug, Clone)]
pub struct CameraArgs {
    /// Image size in pixels, WxH.
    #[arg(long, value_name = "WxH", default_value = "1024x1024")]
    size: String,
    /// Time in seconds: water and clouds at tau = 4 x T, as the original animated them
    /// (`--set time=TAU` sets tau itself).
    #[arg(long, value_name = "T", allow_negative_numbers = true)]
    seconds: Option<f32>,
    /// The old spelling of --seconds (seconds, though the parameter `time` is tau).
    #[arg(long, value_name = "T", hide = true, conflicts_with = "seconds")]
    time: Option<f32>,
    /// Camera rotation about the vertical axis, degrees (0: the original's view).
    #[arg(
        long,
        value_name = "DEG",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
    yaw: f32,
    /// Camera elevation, degrees, -89.9 to 89.9 (the orbit controls' limit).
    #[arg(
        long,
        value_name = "DEG",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
    pitch: f32,
    /// Camera distance from the planet's centre (the original: 1000).
    #[arg(long, value_name = "D", default_value_t = 1000.0)]
    distance: f32,
    /// MSAA samples (1 turns it off; the largest supported up to this is used).
    #[arg(long, value_name = "N", default_value_t = 4)]
    msaa: u32,
}

impl CameraArgs {
    /// The validated image size.
    pub fn size(&self) -> anyhow::Result<(u32, u32)> {
        Ok(parse_size(&self.size, 16, "1024x1024")?)
    }

    /// The validated camera.
    pub fn camera(&self) -> anyhow::Result<OrbitCamera> {
        let invalid = |key: &str, value: f32, allowed: &str| {
            anyhow::Error::new(little_planet::ParamError::invalid(key, value, allowed))
        };
        if !self.yaw.is_finite() {
            return Err(invalid("--yaw", self.yaw, "a finite number of degrees"));
        }
        if !(self.pitch.is_finite() && self.pitch.abs() <= MAX_PITCH_DEG) {
            let allowed = format!("-{MAX_PITCH_DEG} to {MAX_PITCH_DEG} degrees");
            return Err(invalid("--pitch", self.pitch, &allowed));
        }
        if !(self.distance.is_finite() && (MIN_DISTANCE..=MAX_DISTANCE).contains(&self.distance)) {
            let allowed = format!("{MIN_DISTANCE} to {MAX_DISTANCE}");
            return Err(invalid("--distance", self.distance, &allowed));
        }
        Ok(OrbitCamera {
            yaw_deg: self.yaw,
            pitch_deg: self.pitch,
            distance: self.distance,
            ..OrbitCamera::default()
        })
    }

    /// The parameters with `--normals` and `--seconds` applied (`time` = tau = 4 x T).
    pub fn params(&self, args: &ParamArgs, normals: &Option<String>) -> anyhow::Result<Params> {
        if self.time.is_some() {
            eprintln!(
                "warning: `--time` is deprecated: it is seconds, while the parameter `time` is \
                 tau; use `--seconds T` (or `--set time=TAU`)"
            );
        }
        let seconds = self.seconds.or(self.time);
        let tau = seconds.map(|t| (t * TAU_PER_SECOND).to_string());
        args.resolve_with(&[("normals", normals), ("time", &tau)])
    }
}

/// `--shading`, and the old spelling `--normals cpu|dfdx|split`.
#[derive(Args, Debug, Clone)]
pub struct ShadingArgs {
    /// Shading normal: cpu (the mesh's normals, as --normals made them), dfdx (the paper's
    /// screen-space derivative normals, faceted), split (left cpu, right dfdx) or pixel
    /// (the exact shell normal evaluated per fragment).
    #[arg(long, value_name = "MODE", default_value = "cpu")]
    shading: String,
    #[command(flatten)]
    normals: NormalsArg,
}

impl ShadingArgs {
    /// The shading mode and the mesh normals' `--normals` value. `--normals cpu`, `dfdx`
    /// or `split` is the spelling of earlier releases (when --normals named the shading
    /// here): it still works, with a warning, for one release.
    pub fn resolve(&self) -> anyhow::Result<(Shading, Option<String>)> {
        let invalid =
            |key: &str, value: &str, allowed: String| ParamError::invalid(key, value, allowed);
        let mut shading = self.shading.clone();
        let mut normals = self.normals.normals.clone();
        if let Some(old) = normals.as_deref().filter(|v| v.parse::<Shading>().is_ok()) {
            eprintln!(
                "warning: `--normals {old}` is deprecated: --normals now picks the mesh \
                 normals (analytic, average, flat); use `--shading {old}`"
            );
            shading = old.to_string();
            normals = None;
        }
        let mode = shading
            .parse()
            .map_err(|allowed| invalid("--shading", &shading, allowed))?;
        Ok((mode, normals))
    }
}

#[derive(Args, Debug)]
pub struct RenderArgs {
    #[command(flatten)]
    params: ParamArgs,
    #[command(flatten)]
    shading: ShadingArgs,
    #[command(flatten)]
    camera: CameraArgs,
    /// Render the view of the paper's Figure N (1 to 5) with the parameters it shows: its
    /// preset, its camera (found by matching the figure's land and sea), the derivative
    /// shading the original had, in the figure's frame and size (times --scale); --set and
    /// --normals still apply. Default output: out/figure-N.png.
    #[arg(long, value_name = "N")]
    figure: Option<u32>,
    /// With --figure: the output's size as a multiple of the figure's, 0.1 to 2.
    #[arg(long, value_name = "K", default_value_t = 1.0, requires = "figure")]
    scale: f32,
    /// Output PNG (default: out/planet.png).
    #[arg(long, value_name = "FILE.png")]
    out: Option<PathBuf>,
    /// No summary line.
    #[arg(long, short)]
    quiet: bool,
}

#[derive(Args, Debug)]
pub struct CompareArgs {
    #[command(flatten)]
    params: ParamArgs,
    #[command(flatten)]
    normals: NormalsArg,
    #[command(flatten)]
    camera: CameraArgs,
    /// Output PNG: cpu, dfdx and pixel shading left to right, each with a zoomed inset.
    #[arg(long, value_name = "FILE.png", default_value = "out/compare.png")]
    out: PathBuf,
    /// Also write the numbers as JSON to this file.
    #[arg(long, value_name = "FILE.json")]
    json: Option<PathBuf>,
    /// No table, no summary line.
    #[arg(long, short)]
    quiet: bool,
}

/// Checks that `path` can be written (its folder made) before any work.
fn prepare_out(path: &Path) -> anyhow::Result<()> {
    Ok(little_planet::atomic::prepare_file(path)?)
}

/// The GPU, a renderer for offscreen images and the planet uploaded to it.
fn setup(params: &Params, msaa: u32) -> anyhow::Result<(Gpu, Renderer, Planet)> {
    let gpu = Gpu::headless()?;
    let samples = gpu.msaa_samples(offscreen::FORMAT, msaa.max(1));
    let mut renderer = Renderer::new(&gpu, offscreen::FORMAT, samples);
    let planet = Planet::build(params, |_| {});
    renderer.set_planet(&gpu, &planet);
    Ok((gpu, renderer, planet))
}

pub fn run_render(args: RenderArgs) -> anyhow::Result<()> {
    if let Some(n) = args.figure {
        return run_figure(n, &args);
    }
    let start = Instant::now();
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out/planet.png"));
    let (mode, normals) = args.shading.resolve()?;
    let params = args.camera.params(&args.params, &normals)?;
    let (w, h) = args.camera.size()?;
    let view = View {
        camera: args.camera.camera()?,
        shading: mode,
        ..View::default()
    };
    prepare_out(&out)?;
    let (gpu, mut renderer, _) = setup(&params, args.camera.msaa)?;
    let img = render_image(&gpu, &mut renderer, w, h, &view, &Look::new(&params))?;
    img.write_png(&out)?;
    if !args.quiet {
        println!(
            "rendered {} ({w}x{h}, {} shading, {} normals, {}x MSAA, {}) in {:.0} ms",
            out.display(),
            mode,
            params.normals,
            renderer.samples,
            gpu.describe(),
            start.elapsed().as_secs_f64() * 1e3
        );
    }
    Ok(())
}

/// `planet render --figure N`.
fn run_figure(n: u32, args: &RenderArgs) -> anyhow::Result<()> {
    let start = Instant::now();
    let invalid =
        |key: &str, value: String, allowed: &str| ParamError::invalid(key, value, allowed);
    let fig = figures::figure(n).ok_or_else(|| invalid("--figure", n.to_string(), "1 to 5"))?;
    if !(args.scale.is_finite() && (0.1..=2.0).contains(&args.scale)) {
        return Err(invalid("--scale", args.scale.to_string(), "0.1 to 2").into());
    }
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("out/figure-{n}.png")));
    let (_, normals) = args.shading.resolve()?;
    let mut sources = args.params.clone();
    sources.preset = fig.preset;
    let params = args.camera.params(&sources, &normals)?;
    let framing = fig.framing(
        figures::atmosphere_radius(params.atmosphere_altitude),
        args.scale,
    );
    let (cw, ch) = framing.canvas;
    if cw > offscreen::MAX_SIDE || ch > offscreen::MAX_SIDE {
        let allowed = format!("a smaller --scale: the frame needs {cw}x{ch} pixels");
        return Err(invalid("--scale", args.scale.to_string(), &allowed).into());
    }
    prepare_out(&out)?;
    let (gpu, mut renderer, _) = setup(&params, args.camera.msaa)?;
    let view = View {
        camera: fig.camera,
        shading: fig.shading,
        ..View::default()
    };
    let canvas = render_image(&gpu, &mut renderer, cw, ch, &view, &Look::new(&params))?;
    figures::crop(&canvas, &framing).write_png(&out)?;
    if !args.quiet {
        let (w, h) = framing.size;
        println!(
            "rendered Figure {n} ({}) as {} ({w}x{h}, preset {}, yaw {} pitch {} distance {}, {} shading) in {:.0} ms",
            fig.caption,
            out.display(),
            fig.preset,
            fig.camera.yaw_deg,
            fig.camera.pitch_deg,
            fig.camera.distance,
            fig.shading,
            start.elapsed().as_secs_f64() * 1e3
        );
    }
    Ok(())
}

pub fn run_compare(args: CompareArgs) -> anyhow::Result<()> {
    let start = Instant::now();
    let params = args.camera.params(&args.params, &args.normals.normals)?;
    let (w, h) = args.camera.size()?;
    let camera = args.camera.camera()?;
    prepare_out(&args.out)?;
    if let Some(j) = &args.json {
        prepare_out(j)?;
    }
    let (gpu, mut renderer, planet) = setup(&params, args.camera.msaa)?;
    let look = Look::new(&params);
    let probe = Probe::new(&gpu, &renderer, &planet);
    let mut images = Vec::new();
    let mut stats: Vec<(Shading, NormalStats)> = Vec::new();
    for mode in Shading::ALL {
        let view = View {
            camera,
            shading: mode,
            ..View::default()
        };
        if mode != Shading::Split {
            images.push(render_image(&gpu, &mut renderer, w, h, &view, &look)?);
        }
        let buffers = probe.capture(&gpu, &renderer, w, h, &view, &look)?;
        stats.push((mode, measure(&buffers, &params)));
    }
    let labels = ["CPU NORMALS", "DFDX NORMALS", "PIXEL NORMALS"];
    let panels: Vec<(&RgbaImage, &str)> = images.iter().zip(labels).collect();
    let picture = compare::side_by_side(&panels, &camera);
    let json = serde_json::json!({
        "size": [w, h],
        "camera": {"yaw": camera.yaw_deg, "pitch": camera.pitch_deg, "distance": camera.distance},
        "time": params.time,
        "mesh_normals": params.normals.name(),
        "adapter": gpu.describe(),
        "modes": stats.iter().map(|(m, s)| (m.name().to_string(), serde_json::to_value(s).unwrap())).collect::<serde_json::Map<_, _>>(),
    });
    let mut files = vec![(args.out.clone(), picture.encode_png()?)];
    if let Some(j) = &args.json {
        files.push((j.clone(), serde_json::to_vec_pretty(&json)?));
    }
    let parts: Vec<(PathBuf, Vec<std::borrow::Cow<[u8]>>)> = files
        .into_iter()
        .map(|(p, b)| (p, vec![std::borrow::Cow::Owned(b)]))
        .collect();
    let set: Vec<little_planet::atomic::SetFile> = parts
        .iter()
        .map(|(p, b)| (p.clone(), b as &dyn little_planet::atomic::Contents))
        .collect();
    little_planet::atomic::write_set(&set).context("writing the comparison")?;

    if !args.quiet {
        println!("normal error against the exact surface normal, over {w}x{h} pixels:");
        println!("  mode    pixels   mean deg   p95 deg   faceting  (edge share / edge pairs)");
        for (m, s) in &stats {
            println!(
                "  {:<6} {:>8} {:>10.2} {:>9.2} {:>10.3}  ({:.3} / {:.3})",
                m.name(),
                s.pixels,
                s.mean_error_deg,
                s.p95_error_deg,
                s.faceting,
                s.edge_share,
                s.edge_pair_share
            );
        }
        let json_note = args
            .json
            .as_ref()
            .map(|j| format!(" and {}", j.display()))
            .unwrap_or_default();
        println!(
            "compared cpu, dfdx and pixel normals in {}{json_note} in {:.0} ms",
            args.out.display(),
            start.elapsed().as_secs_f64() * 1e3
        );
    }
    Ok(())
}
