//! `planet params`, and the parameter options every planet-making command shares.

use clap::Args;
use little_planet::Params;
use little_planet::params::{Preset, params_markdown, params_table};
use std::path::PathBuf;

/// Where parameters come from. Later sources win: defaults, `--preset`, `--config`, the
/// shorthand options, then each `--set` in order.
#[derive(Args, Debug, Clone, Default)]
pub struct ParamArgs {
    /// Start from a preset: default (Figure 4), poles (Figure 2), highlands (Figure 3).
    #[arg(long, value_name = "NAME", default_value = "default", value_parser = super::keyword::<Preset>())]
    pub preset: Preset,
    /// Read parameters from a TOML file (keys as `planet params` lists; a planet.toml
    /// written by an export regenerates that export exactly).
    #[arg(long, value_name = "FILE.toml")]
    pub config: Option<PathBuf>,
    /// Segments of the base sphere (default 256).
    #[arg(long, value_name = "N")]
    pub segments: Option<String>,
    /// Base sphere: uv (the original's) or ico (geodesic, no poles or seam).
    #[arg(long, value_name = "KIND")]
    pub sphere: Option<String>,
    /// Seed: 0 is the original planet, any other value another planet.
    #[arg(long, value_name = "N")]
    pub seed: Option<String>,
    /// Set one parameter, e.g. `--set altitude=60 --set cloud_color=#ffeedd` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

/// `--normals`: the mesh normals (the parameter `normals`), on the commands that build
/// meshes to write or draw.
#[derive(Args, Debug, Clone, Default)]
pub struct NormalsArg {
    /// Vertex normals of the meshes: analytic (exact, from the noise gradient), average
    /// (angle-weighted) or flat (faceted). Shorthand for --set normals=METHOD.
    #[arg(long, value_name = "METHOD")]
    pub normals: Option<String>,
}

impl ParamArgs {
    /// The validated parameters.
    pub fn resolve(&self) -> anyhow::Result<Params> {
        self.resolve_with(&[])
    }

    /// The validated parameters, with a command's own shorthands (`(key, value)`) applied
    /// after the shared ones and before `--set`.
    pub fn resolve_with(&self, extra: &[(&str, &Option<String>)]) -> anyhow::Result<Params> {
        let mut p = self.preset.params();
        if let Some(path) = &self.config {
            p.apply_toml_file(path)?;
        }
        let shared = [
            ("segments", &self.segments),
            ("sphere", &self.sphere),
            ("seed", &self.seed),
        ];
        for &(key, value) in shared.iter().chain(extra) {
            if let Some(v) = value {
                p.set(key, v)?;
            }
        }
        for assignment in &self.set {
            p.set_assignment(assignment)?;
        }
        p.validate()?;
        little_planet::memory::check(&p)?;
        Ok(p)
    }
}

#[derive(Args, Debug)]
pub struct ParamsArgs {
    /// Print a Markdown table (as in README.md) instead of plain text.
    #[arg(long)]
    markdown: bool,
}

pub fn run(args: ParamsArgs) -> anyhow::Result<()> {
    if args.markdown {
        print!("{}", params_markdown());
    } else {
        println!("Parameters (set with --set KEY=VALUE or in a --config TOML file):");
        print!("{}", params_table());
        println!("\nPresets (--preset NAME):");
        for preset in Preset::ALL {
            println!("  {:<10} {}", preset.name(), preset.about());
        }
    }
    Ok(())
}

/// `WxH` with each side from `min` to the largest image side, or the `--size` error.
pub fn parse_size(
    text: &str,
    min: u32,
    example: &str,
) -> Result<(u32, u32), little_planet::ParamError> {
    let max = little_planet::scene::MAX_IMAGE_SIDE;
    text.split_once(['x', 'X'])
        .and_then(|(w, h)| Some((w.trim().parse::<u32>().ok()?, h.trim().parse::<u32>().ok()?)))
        .filter(|&(w, h)| (min..=max).contains(&w) && (min..=max).contains(&h))
        .ok_or_else(|| {
            little_planet::ParamError::invalid(
                "--size",
                text,
                format!("WxH, e.g. {example}, each side {min} to {max}"),
            )
        })
}
