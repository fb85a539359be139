//! The wgpu renderer: the original's Phong shading of the five shells (`shaders/`), with
//! the shading normal taken from the CPU meshes or from screen-space derivatives as the
//! paper did. One [`Renderer`] draws into any texture view: offscreen for
//! `planet render` and `planet compare` ([`offscreen`]), a window's surface for
//! `planet view`.

pub mod camera;
pub mod compare;
pub mod gpu;
pub mod gpu_mesh;
pub mod image;
pub mod metrics;
pub mod offscreen;
pub mod probe;
pub mod renderer;

pub use camera::OrbitCamera;
pub use gpu::Gpu;
pub use image::RgbaImage;
pub use renderer::{Look, Renderer, Target, Viewport};

use std::fmt;
use std::str::FromStr;

/// The WGSL the renderer compiles: the classic noise, then the shells' shaders.
pub const SHADER_SOURCE: &str = concat!(
    include_str!("../../shaders/noise.wgsl"),
    "\n",
    include_str!("../../shaders/planet.wgsl")
);

/// The depth buffer's format.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// The shells, in the order of `Planet::meshes` and of the shader's material table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Shell {
    Ground = 0,
    Water = 1,
    Clouds = 2,
    Atmosphere = 3,
    Sun = 4,
}

impl Shell {
    pub const ALL: [Shell; 5] = [
        Shell::Ground,
        Shell::Water,
        Shell::Clouds,
        Shell::Atmosphere,
        Shell::Sun,
    ];

    pub fn name(self) -> &'static str {
        crate::shading::SHELLS[self as usize]
    }
}

/// Where the shading normal comes from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum NormalMode {
    /// The mesh's smooth vertex normals, computed on the CPU.
    #[default]
    Cpu,
    /// The paper's `normalize(cross(dFdx(q), dFdy(q)))`: constant per triangle.
    Dfdx,
    /// Left half cpu, right half dfdx, with a thin divider.
    Split,
}

impl NormalMode {
    pub const NAMES: [&'static str; 3] = ["cpu", "dfdx", "split"];
    pub const ALL: [NormalMode; 3] = [NormalMode::Cpu, NormalMode::Dfdx, NormalMode::Split];

    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }
}

impl FromStr for NormalMode {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| "cpu, dfdx or split".to_string())
    }
}

impl fmt::Display for NormalMode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// How to look at the planet: plain data, kept apart from GPU resources.
#[derive(Clone, Debug, PartialEq)]
pub struct View {
    pub camera: OrbitCamera,
    pub normals: NormalMode,
    pub wireframe: bool,
    /// Per shell, in [`Shell`] order.
    pub visible: [bool; 5],
}

impl Default for View {
    /// The original's view: its camera, every shell, CPU normals.
    fn default() -> Self {
        View {
            camera: OrbitCamera::default(),
            normals: NormalMode::Cpu,
            wireframe: false,
            visible: [true; 5],
        }
    }
}
