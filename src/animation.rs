//! The animation export (`planet export --animate SECONDS`): the water and clouds frame
//! by frame, as the original moved them (tau advances 4 per second from `time`), or as a
//! seamless loop (`Params::loop_period`, see `shells::Fade`).
//!
//! Frames are independent (each a pure function of the parameters and its time), so they
//! are built in parallel over frames, each with the shells' own parallel build. Frame `k`
//! is `shells::build` at `time + 4 k / fps`: exactly what `planet export --set time=...`
//! makes. There are `N + 1` frames, `N = round(seconds x fps)`, the last at `seconds`; with
//! a loop the last equals the first (it is the first, copied), and players show frames 0 to
//! `N - 1` in a cycle.

use crate::error::ParamError;
use crate::memory::{base_vertices, human_bytes};
use crate::mesh::Mesh;
use crate::params::Params;
use crate::scene::TAU_PER_SECOND;
use crate::shell::Shell;
use crate::shells::build;
use crate::sphere::BaseSphere;
use rayon::prelude::*;

/// The longest animation accepted, seconds.
pub const MAX_SECONDS: f32 = 3600.0;
/// The frame rates accepted.
pub const MIN_FPS: u32 = 1;
pub const MAX_FPS: u32 = 240;
/// The default frame rate (Blender's and the glTF importer's default scene rate).
pub const DEFAULT_FPS: u32 = 24;

/// An animation's length and rate, checked (see [`Animation::new`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Animation {
    pub seconds: f32,
    pub fps: u32,
    /// Whether frame N is frame 0 (`--loop`: the parameters get `loop_period`).
    pub looped: bool,
}

impl Animation {
    /// Checks `--animate SECONDS` and `--fps N` where they enter.
    pub fn new(seconds: f32, fps: u32, looped: bool) -> Result<Animation, ParamError> {
        if !(seconds.is_finite() && seconds > 0.0 && seconds <= MAX_SECONDS) {
            return Err(ParamError::Invalid {
                key: "--animate".into(),
                value: seconds.to_string(),
                allowed: format!("a length in seconds above 0, at most {MAX_SECONDS}"),
            });
        }
        if !(MIN_FPS..=MAX_FPS).contains(&fps) {
            return Err(ParamError::Invalid {
                key: "--fps".into(),
                value: fps.to_string(),
                allowed: format!("frames per second, {MIN_FPS} to {MAX_FPS}"),
            });
        }
        let a = Animation {
            seconds,
            fps,
            looped,
        };
        if a.steps() == 0 {
            return Err(ParamError::Invalid {
                key: "--animate".into(),
                value: seconds.to_string(),
                allowed: format!("at least one frame's length, 1/{fps} s at --fps {fps}"),
            });
        }
        Ok(a)
    }

    /// `N`: the frame steps; there are `N + 1` frames.
    pub fn steps(&self) -> usize {
        (self.seconds as f64 * self.fps as f64).round() as usize
    }

    pub fn frame_count(&self) -> usize {
        self.steps() + 1
    }

    /// The time of frame `k` in seconds from the start: `k / fps`.
    pub fn seconds_at(&self, k: usize) -> f32 {
        (k as f64 / self.fps as f64) as f32
    }

    /// The parameters of the whole animation: `params`, with `loop_period` = 4 x seconds
    /// when looped.
    pub fn params(&self, params: &Params) -> Params {
        let mut p = params.clone();
        if self.looped {
            p.loop_period = (self.steps() as f64 / self.fps as f64 * TAU_PER_SECOND as f64) as f32;
        }
        p
    }

    /// The parameters of frame `k`: [`Animation::params`] at `time + 4 k / fps`.
    pub fn frame_params(&self, params: &Params, k: usize) -> Params {
        let mut p = self.params(params);
        p.time = (params.time as f64 + k as f64 / self.fps as f64 * TAU_PER_SECOND as f64) as f32;
        p
    }

    /// About how many bytes the frames take, in memory and in a `.glb`: per frame the
    /// water's vertices (position and normal, 24 bytes each) and the clouds' (at most about
    /// as many again with their indices). An upper estimate, to refuse what cannot fit.
    pub fn estimate_bytes(&self, params: &Params) -> u64 {
        self.frame_count() as u64 * base_vertices(params.segments) * 56
    }

    /// Fails with the estimate when `copies` times the frames would not fit in `available`
    /// bytes (of memory or disk, as `what` names it).
    pub fn check_fits(
        &self,
        params: &Params,
        copies: u64,
        available: Option<u64>,
        what: &str,
    ) -> Result<(), ParamError> {
        let need = self.estimate_bytes(params) * copies;
        match available {
            Some(a) if need > a => Err(ParamError::Invalid {
                key: "--animate".into(),
                value: self.seconds.to_string(),
                allowed: format!(
                    "an animation that fits: {} frames of {} segments need about {} of {what}, \
                     and only {} is free; shorten it, lower --fps or --segments",
                    self.frame_count(),
                    params.segments,
                    human_bytes(need),
                    human_bytes(a)
                ),
            }),
            _ => Ok(()),
        }
    }
}

/// Water and clouds of every frame.
#[derive(Clone, Debug)]
pub struct Frames {
    pub animation: Animation,
    pub water: Vec<Mesh>,
    pub clouds: Vec<Mesh>,
}

impl Frames {
    /// The shell's frames (water or clouds).
    pub fn of(&self, shell: Shell) -> Option<&[Mesh]> {
        match shell {
            Shell::Water => Some(&self.water),
            Shell::Clouds => Some(&self.clouds),
            _ => None,
        }
    }
}

/// Builds every frame of `animation` for `params` (the animation's own parameters are
/// derived here), in parallel over frames; `progress` is called (from any thread) after
/// each frame.
pub fn build_frames(
    params: &Params,
    animation: Animation,
    progress: impl Fn(usize) + Sync,
) -> Frames {
    let base = BaseSphere::new(params.sphere, params.segments);
    let n = animation.steps();
    // With a loop, frame N is frame 0: it is copied, not rebuilt (bit-identical).
    let built = if animation.looped { n } else { n + 1 };
    let mut frames: Vec<(Mesh, Mesh)> = (0..built)
        .into_par_iter()
        .map(|k| {
            let p = animation.frame_params(params, k);
            let pair = (
                build(Shell::Water, &p, &base),
                build(Shell::Clouds, &p, &base),
            );
            progress(k);
            pair
        })
        .collect();
    if animation.looped {
        frames.push(frames[0].clone());
        progress(n);
    }
    let (water, clouds) = frames.into_iter().unzip();
    Frames {
        animation,
        water,
        clouds,
    }
}
