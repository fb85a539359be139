//! The wgpu renderer: the original's Phong shading of the five shells (`shaders/`), with
//! the shading normal taken from the CPU meshes or from screen-space derivatives as the
//! paper did. One [`Renderer`] draws into any texture view: offscreen for
//! `planet render` and `planet compare` ([`offscreen`]), a window's surface for
//! `planet view`.

pub mod compare;
pub mod figures;
pub mod gpu;
pub(crate) mod gpu_mesh;
pub mod image;
pub mod metrics;
pub mod offscreen;
pub mod probe;
pub mod renderer;
pub mod wgsl;

use crate::scene::OrbitCamera;
use crate::shell::ShellSet;
pub use gpu::Gpu;
pub use image::RgbaImage;
pub(crate) use renderer::Target;
pub use renderer::{Look, Renderer};

use crate::keyword::keyword_enum;

/// The WGSL the renderer compiles: the prelude generated from the Rust definitions
/// ([`wgsl`]: constants and uniform structs), the classic noise, the simplex noise with
/// gradients (the `pixel` mode), then the shells' shaders.
pub fn shader_source() -> String {
    use wgsl::WgslStruct;
    [
        wgsl::constants(),
        renderer::MaterialUniform::wgsl_struct(),
        renderer::FieldsUniform::wgsl_struct(),
        renderer::ViewUniform::wgsl_struct(),
        include_str!("../../shaders/noise.wgsl").to_string(),
        include_str!("../../shaders/simplex.wgsl").to_string(),
        include_str!("../../shaders/planet.wgsl").to_string(),
    ]
    .join("\n")
}

/// The depth buffer's format.
pub(crate) const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// Where the shading normal comes from (`--shading`): the mesh's normals, or the paper's
/// screen-space derivatives. Which normals the mesh holds is the parameter `normals`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Shading {
    /// The mesh's smooth vertex normals, computed on the CPU.
    #[default]
    Cpu,
    /// The paper's `normalize(cross(dFdx(q), dFdy(q)))`: constant per triangle.
    Dfdx,
    /// Left half cpu, right half dfdx, with a thin divider.
    Split,
    /// The exact shell normal per fragment: the shell's noise and its analytic gradient
    /// evaluated in the fragment shader at the fragment's direction (the paper's third
    /// method). The atmosphere and the sun, plain spheres, keep their mesh normals.
    Pixel,
}

keyword_enum!(Shading { Cpu = "cpu", Dfdx = "dfdx", Split = "split", Pixel = "pixel" });

impl Shading {
    /// The shader's code for the mode (`View.modes.x`, `SHADING_*` in the WGSL prelude).
    pub fn code(self) -> u32 {
        self as u32
    }

    /// The next mode (the viewer's N key).
    pub fn next(self) -> Shading {
        Shading::ALL[(self as usize + 1) % Shading::ALL.len()]
    }
}

/// How to look at the planet: plain data, kept apart from GPU resources.
#[derive(Clone, Debug, PartialEq)]
pub struct View {
    pub camera: OrbitCamera,
    pub shading: Shading,
    pub wireframe: bool,
    /// The shells drawn.
    pub visible: ShellSet,
}

impl Default for View {
    /// The original's view: its camera, every shell, CPU normals.
    fn default() -> Self {
        View {
            camera: OrbitCamera::default(),
            shading: Shading::Cpu,
            wireframe: false,
            visible: ShellSet::ALL,
        }
    }
}
