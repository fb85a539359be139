//! The original's Phong shading constants, shell by shell (`ORIGINAL.md`): one table the
//! exporters read, so glTF and OBJ materials carry the same look.

use crate::params::Params;
use crate::shell::Shell;

/// A shell's Phong material, in the original's terms. Colours are sRGB display values, as
/// the original's shaders used them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Phong {
    /// Ambient term: the original's ambient intensity times its colour.
    pub ambient: [f32; 3],
    /// Diffuse colour (intensity 1 in every shell); the ground's vertex colours multiply it.
    pub diffuse: [f32; 3],
    /// Specular colour (intensity 1); black where the shell had no specular term.
    pub specular: [f32; 3],
    /// Phong exponent of the specular term; `None` where there was none.
    pub shininess: Option<f32>,
    /// Opacity (1 for the opaque ground and sun).
    pub opacity: f32,
    /// Drawn unlit, in its diffuse colour (the sun).
    pub unlit: bool,
}

/// The Phong material of `shell` for `params`.
pub fn phong(shell: Shell, params: &Params) -> Phong {
    let scale = |c: [f32; 3], k: f32| c.map(|v| v * k);
    match shell {
        Shell::Ground => Phong {
            ambient: [0.1; 3],
            diffuse: [1.0; 3],
            specular: [0.0; 3],
            shininess: None,
            opacity: 1.0,
            unlit: false,
        },
        Shell::Water => Phong {
            ambient: [0.0, 0.0, 0.1],
            diffuse: [0.0, 0.0, 1.0],
            specular: [1.0; 3],
            shininess: Some(20.0),
            opacity: 0.6,
            unlit: false,
        },
        Shell::Clouds => {
            let c = params.cloud_color.srgb();
            Phong {
                ambient: scale(c, 0.05),
                diffuse: c,
                specular: [1.0; 3],
                shininess: Some(20.0),
                opacity: params.effective_cloud_density(),
                unlit: false,
            }
        }
        Shell::Atmosphere => {
            let c = params.atmosphere_color.srgb();
            Phong {
                ambient: scale(c, 0.05),
                diffuse: [1.0; 3],
                specular: c,
                shininess: Some(10.0),
                opacity: params.atmosphere_opacity,
                unlit: false,
            }
        }
        Shell::Sun => Phong {
            ambient: [0.0; 3],
            diffuse: [1.0; 3],
            specular: [0.0; 3],
            shininess: None,
            opacity: 1.0,
            unlit: true,
        },
    }
}
