//! The animation export (`planet export --animate SECONDS`): the water and clouds frame
//! by frame, as the original moved them (tau advances 4 per second from `time`), or as a
//! seamless loop (`Params::loop_period`, see `shells::Fade`).
//!
//! Frames are independent (each a pure function of the parameters and its time), so they
//! are built in parallel over frames, each with the shells' own parallel build, and they
//! need not be kept: [`Frames`] is a recipe that the exporters run as they write. Frame
//! `k` is `shells::build` at `time + 4 k / fps`: exactly what `planet export --set
//! time=...` makes. There are `N + 1` frames, `N = round(seconds x fps)`, the last at
//! `seconds`; with a loop the last is built with the first's parameters (so it equals it,
//! bit for bit), and players show frames 0 to `N - 1` in a cycle.

use crate::ParamError;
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
/// The number of an animation's frame 0 in every file: Blender's first frame (a flipbook's
/// `water_0001`, USD's time code, the `.blend`'s start).
pub const FIRST_FRAME: usize = 1;

/// The time tau of frame `k` (from 0; negative before the start) of an animation that
/// starts at `time` and plays `fps` frames a second: `time + 4 k / fps`, in f64, rounded
/// once to f32. The one rule: the export's frames and Blender's frame handler both call it,
/// so that their frames agree bit for bit.
pub fn frame_time(time: f32, k: f64, fps: f64) -> f32 {
    (time as f64 + k / fps * TAU_PER_SECOND as f64) as f32
}

/// The parameters of frame `frame` (from 0 at `params.time`; a fraction is a motion-blur
/// subframe) at `fps` frames a second: what the bindings' `frame` and `frame_time` build,
/// checked here for all of them alike, with `--animate`'s ranges: `fps` from [`MIN_FPS`]
/// to [`MAX_FPS`] (a fraction too: Blender's 29.97), `frame` from 0 to the last frame of
/// the longest animation, [`MAX_SECONDS`] at `fps`.
pub fn frame_params(params: &Params, frame: f64, fps: f64) -> Result<Params, ParamError> {
    if !(fps.is_finite() && (MIN_FPS as f64..=MAX_FPS as f64).contains(&fps)) {
        return Err(ParamError::invalid(
            "fps",
            fps,
            format!("frames per second, {MIN_FPS} to {MAX_FPS}"),
        ));
    }
    let last = MAX_SECONDS as f64 * fps;
    if !(frame.is_finite() && (0.0..=last).contains(&frame)) {
        return Err(ParamError::invalid(
            "frame",
            frame,
            format!(
                "a frame number from 0 (at `time`; a fraction is a subframe) to {last}, the \
                 last of the longest animation ({MAX_SECONDS} s) at {fps} fps"
            ),
        ));
    }
    let mut p = params.clone();
    p.time = frame_time(params.time, frame, fps);
    Ok(p)
}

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
            return Err(ParamError::invalid(
                "--animate",
                seconds,
                format!("a length in seconds above 0, at most {MAX_SECONDS}"),
            ));
        }
        if !(MIN_FPS..=MAX_FPS).contains(&fps) {
            return Err(ParamError::invalid(
                "--fps",
                fps,
                format!("frames per second, {MIN_FPS} to {MAX_FPS}"),
            ));
        }
        let a = Animation {
            seconds,
            fps,
            looped,
        };
        if a.steps() == 0 {
            return Err(ParamError::invalid(
                "--animate",
                seconds,
                format!("at least one frame's length, 1/{fps} s at --fps {fps}"),
            ));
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
            // The loop is as long as the animation's last frame is from its first.
            p.loop_period = frame_time(0.0, self.steps() as f64, self.fps as f64);
        }
        p
    }

    /// The parameters of frame `k`: [`Animation::params`] at [`frame_time`].
    pub fn frame_params(&self, params: &Params, k: usize) -> Params {
        let mut p = self.params(params);
        p.time = frame_time(params.time, k as f64, self.fps as f64);
        p
    }

    /// About how many bytes the frames take, in memory and in a `.glb`: per frame each
    /// animated shell's `frame_bytes_per_vertex`. An upper estimate, to refuse what
    /// cannot fit.
    pub fn estimate_bytes(&self, params: &Params) -> u64 {
        let per_vertex: u64 = params
            .moving_shells()
            .iter()
            .map(frame_bytes_per_vertex)
            .sum();
        self.frame_count() as u64 * base_vertices(params.segments) * per_vertex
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
            Some(a) if need > a => Err(ParamError::invalid(
                "--animate",
                self.seconds,
                format!(
                    "an animation that fits: {} frames of {} segments need about {} of {what}, \
                     and only {} is free; shorten it, lower --fps or --segments",
                    self.frame_count(),
                    params.segments,
                    human_bytes(need),
                    human_bytes(a)
                ),
            )),
            _ => Ok(()),
        }
    }
}

/// The name of frame `k` (from 0) of `shell`, in every format: `water_0001` for frame 0
/// (the glTF's flipbook nodes, the OBJ sequence's files, the `.blend`'s objects).
pub fn frame_name(shell: Shell, k: usize) -> String {
    format!("{shell}_{:04}", k + FIRST_FRAME)
}

/// At most how many bytes a frame of `shell` takes per base-sphere vertex: the water's
/// vertices (position and normal, 24 bytes each), the clouds' (at most about as many
/// again with their indices), a drifting gas giant's ground (and its colour); nothing for a
/// shell that does not move.
const fn frame_bytes_per_vertex(shell: Shell) -> u64 {
    match shell {
        Shell::Water => 24,
        Shell::Clouds => 32,
        Shell::Ground => 36,
        Shell::Atmosphere | Shell::Rings | Shell::Sun => 0,
    }
}

/// What the exporters must know of a frame's mesh before its bytes exist: its counts and
/// its POSITION bounds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshInfo {
    pub vertices: usize,
    pub indices: usize,
    pub bounds: ([f32; 3], [f32; 3]),
    pub texcoords: bool,
    /// Whether it has vertex colours (a gas giant's ground).
    pub colors: bool,
    /// Whether the frame's triangles and texture coordinates are the base sphere's own,
    /// which every such frame shares (the water, unless its normals are flat and unweld it).
    pub base_topology: bool,
}

impl MeshInfo {
    /// What the exporters must know of `m`, a mesh displaced from `base`.
    pub fn of(m: &Mesh, base: &BaseSphere) -> MeshInfo {
        MeshInfo {
            vertices: m.vertex_count(),
            indices: m.indices.len(),
            bounds: m.bounds(),
            texcoords: m.texcoords.is_some(),
            colors: m.colors.is_some(),
            base_topology: std::sync::Arc::ptr_eq(&m.indices, &base.indices)
                && match (&m.texcoords, &base.uv) {
                    (Some(a), Some(b)) => std::sync::Arc::ptr_eq(a, b),
                    (None, None) => true,
                    _ => false,
                },
        }
    }
}

/// The water and clouds of every frame, as a recipe: each frame is rebuilt when its bytes
/// are written (in parallel batches), so an export holds a batch of frames in memory, not
/// the whole animation. [`Frames::new`] builds every frame once to learn its counts and
/// bounds (the glTF's JSON, which comes first, needs them); the frames are pure functions
/// of the parameters, so the second build is the same, bit for bit.
#[derive(Clone, Debug)]
pub struct Frames {
    pub animation: Animation,
    /// The export's own parameters (frame times count from their `time`).
    start: Params,
    /// The base sphere every frame is displaced from: its triangles and texture
    /// coordinates are the water frames' own.
    pub base: BaseSphere,
    /// The shells that move (`Params::moving_shells`), in [`Shell::ALL`] order.
    pub shells: Vec<Shell>,
    /// Per frame: each moving shell's counts and bounds, in `shells` order.
    pub info: Vec<Vec<MeshInfo>>,
}

impl Frames {
    /// Learns every frame of `animation` for `params` (built in parallel over frames, each
    /// dropped once measured); `progress` is called, from any thread, after each frame.
    pub fn new(params: &Params, animation: Animation, progress: impl Fn(usize) + Sync) -> Frames {
        let mut f = Frames {
            animation,
            start: params.clone(),
            base: BaseSphere::new(params.sphere, params.segments),
            shells: params.moving_shells().iter().collect(),
            info: Vec::new(),
        };
        let info: Vec<Vec<MeshInfo>> = (0..animation.frame_count())
            .into_par_iter()
            .map(|k| {
                let meshes = f.frame(k);
                progress(k);
                meshes
                    .iter()
                    .map(|(_, m)| MeshInfo::of(m, &f.base))
                    .collect()
            })
            .collect();
        f.info = info;
        f
    }

    /// Whether `shell` is animated here, and its frames' counts.
    pub fn info_of(&self, shell: Shell) -> Option<impl Iterator<Item = &MeshInfo>> {
        let s = self.shells.iter().position(|&s| s == shell)?;
        Some(self.info.iter().map(move |i| &i[s]))
    }

    /// The parameters of frame `k`.
    pub fn frame_params(&self, k: usize) -> Params {
        // With a loop, frame N is frame 0 (bit for bit, not a time a period later).
        let k = if self.animation.looped && k == self.animation.steps() {
            0
        } else {
            k
        };
        self.animation.frame_params(&self.start, k)
    }

    /// Frame `k`'s mesh of `shell` (an animated shell).
    pub fn mesh(&self, shell: Shell, k: usize) -> Mesh {
        build(shell, &self.frame_params(k), &self.base)
    }

    /// Frame `k`'s moving shells, in [`Frames::shells`] order.
    pub fn frame(&self, k: usize) -> Vec<(Shell, Mesh)> {
        let p = self.frame_params(k);
        self.shells
            .iter()
            .map(|&shell| (shell, build(shell, &p, &self.base)))
            .collect()
    }

    /// Frames `ks` of `shell`, built in parallel.
    pub fn batch(&self, shell: Shell, ks: std::ops::Range<usize>) -> Vec<Mesh> {
        ks.into_par_iter().map(|k| self.mesh(shell, k)).collect()
    }
}
