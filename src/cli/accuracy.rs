//! `planet accuracy`: the normal-accuracy table of README.md.

use super::params::ParamArgs;
use clap::Args;
use little_planet::NormalMethod;
use little_planet::accuracy::{measure, table};

#[derive(Args, Debug)]
pub struct AccuracyArgs {
    #[command(flatten)]
    params: ParamArgs,
    /// Resolutions to measure, comma separated.
    #[arg(
        long = "at",
        value_name = "SEGMENTS",
        value_delimiter = ',',
        default_value = "64,256,1024"
    )]
    at: Vec<u32>,
}

pub fn run(args: AccuracyArgs) -> anyhow::Result<()> {
    let params = args.params.resolve()?;
    let mut rows = Vec::new();
    for method in [
        NormalMethod::Analytic,
        NormalMethod::Average,
        NormalMethod::Flat,
    ] {
        for &segments in &args.at {
            let mut p = params.clone();
            p.set("segments", &segments.to_string())?;
            p.validate()?;
            rows.push(measure(&p, segments, method));
        }
    }
    print!("{}", table(&rows));
    Ok(())
}
