//! The shells' materials: the original's Phong constants shell by shell (`MODEL.md`),
//! how each shell is composited, and the GGX terms derived from them; one table that the
//! exporters, the renderer and the Blender scene read, so every client carries the same
//! look. (Where the renderer's shading *normal* comes from is `render::Shading`.)

use crate::params::Params;
use crate::shell::Shell;

/// A shell's Phong material, in the original's terms. Colours are sRGB display values, as
/// the original's shaders used them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Phong {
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
    /// How the shell is composited over what is behind it.
    pub blending: Blending,
    /// The ground's vertex colours (or baked colour map) multiply the ambient and diffuse
    /// terms.
    pub colored: bool,
}

/// How a shell is composited, as the original's three.js materials were.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Blending {
    /// Drawn as it is (the ground, the sun).
    Opaque,
    /// `AdditiveBlending`: the lit colour times the opacity, added to what is behind (the
    /// water).
    Additive,
    /// Alpha blending at the opacity (the clouds, the atmosphere).
    Alpha,
}

impl Blending {
    /// The name `scene.json` gives it.
    pub(crate) const fn name(self) -> &'static str {
        match self {
            Blending::Opaque => "opaque",
            Blending::Additive => "additive",
            Blending::Alpha => "alpha",
        }
    }
}

/// How `shell` is composited (the renderer's pipelines and the Blender scene's node trees
/// read this).
pub(crate) const fn blending(shell: Shell) -> Blending {
    match shell {
        Shell::Ground | Shell::Sun => Blending::Opaque,
        Shell::Water => Blending::Additive,
        Shell::Clouds | Shell::Atmosphere | Shell::Rings => Blending::Alpha,
    }
}

/// The metallic-roughness `roughness` whose specular lobe matches Phong exponent `n`: the
/// Phong lobe `(r.v)^n` matches a Beckmann / GGX distribution of `alpha^2 = 2 / (n + 2)`
/// (Walter et al., "Microfacet models for refraction", EGSR 2007), and glTF's (and
/// Blender's) `roughness` is `sqrt(alpha)`.
pub(crate) fn roughness_from_shininess(n: f32) -> f32 {
    // The fourth root as two f64 square roots, correctly rounded on every target: `powf` is
    // the platform's libm, and wasm's is a bit off glibc's, which would change the bytes.
    ((2.0 / (n + 2.0)) as f64).sqrt().sqrt() as f32
}

impl Phong {
    /// The roughness of the specular lobe ([`roughness_from_shininess`]; 1 without one).
    pub(crate) fn roughness(&self) -> f32 {
        self.shininess.map_or(1.0, roughness_from_shininess)
    }

    /// The factor on the specular colour that gives a normalized GGX lobe the Phong lobe's
    /// energy: the Phong lobe holds `2 pi / (n + 1)` of radiance over the sphere, a
    /// normalized lobe under a sun of strength pi about pi (0 without a lobe).
    pub(crate) fn glossy_scale(&self) -> f32 {
        self.shininess.map_or(0.0, |n| 2.0 / (n + 1.0))
    }
}

/// The Phong material of `shell` for `params`.
pub(crate) fn phong(shell: Shell, params: &Params) -> Phong {
    let scale = |c: [f32; 3], k: f32| c.map(|v| v * k);
    match shell {
        Shell::Ground => Phong {
            ambient: [0.1; 3],
            diffuse: [1.0; 3],
            specular: [0.0; 3],
            shininess: None,
            opacity: 1.0,
            unlit: false,
            blending: blending(shell),
            colored: true,
        },
        Shell::Water => Phong {
            ambient: [0.0, 0.0, 0.1],
            diffuse: [0.0, 0.0, 1.0],
            specular: [1.0; 3],
            shininess: Some(20.0),
            opacity: 0.6,
            unlit: false,
            blending: blending(shell),
            colored: false,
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
                blending: blending(shell),
                colored: false,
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
                blending: blending(shell),
                colored: false,
            }
        }
        // The ground's light (no specular), times the rings' texture's colour and opacity.
        Shell::Rings => Phong {
            blending: blending(shell),
            colored: false,
            ..phong(Shell::Ground, params)
        },
        Shell::Sun => Phong {
            ambient: [0.0; 3],
            diffuse: [1.0; 3],
            specular: [0.0; 3],
            shininess: None,
            opacity: 1.0,
            unlit: true,
            blending: blending(shell),
            colored: false,
        },
    }
}
