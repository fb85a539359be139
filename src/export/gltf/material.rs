//! The shells' glTF materials: the Phong look of `crate::material` as far as glTF's
//! metallic-roughness model goes, and the ground's baked maps as textures.

use super::builder::Builder;
use crate::bake::GroundTextures;
use crate::color::srgb_to_linear3;
use crate::material::phong;
use crate::params::Params;
use crate::shell::Shell;
use gltf::json;
use json::validation::Checked::Valid;
use std::borrow::Cow;

/// The glTF material carrying a shell's Phong look as far as glTF goes: base colour = the
/// diffuse colour (linear), alpha = opacity (BLEND where below 1), metallic 0, roughness
/// from shininess (1 where there was no specular term), the specular colour through
/// KHR_materials_specular where it is not white (the atmosphere's yellow; 0 for the
/// ground, which had none), and the unlit sun as emission. Water was blended additively in
/// the original, which glTF cannot say: BLEND is the closest.
/// `maps`: the ground's textures. The rings take colour and opacity from their texture
/// (`ring`), blended, both sides drawn.
pub(super) fn material(
    shell: Shell,
    params: &Params,
    maps: Option<Maps>,
    ring: Option<json::Index<json::Texture>>,
) -> json::Material {
    let m = phong(shell, params);
    let base = srgb_to_linear3(m.diffuse);
    let blend = m.opacity < 1.0 || ring.is_some();
    let specular = if m.shininess.is_none() && !m.unlit {
        Some(json::extensions::material::Specular {
            specular_factor: json::extensions::material::SpecularFactor(0.0),
            ..Default::default()
        })
    } else if m.shininess.is_some() && m.specular != [1.0; 3] {
        Some(json::extensions::material::Specular {
            specular_color_factor: json::extensions::material::SpecularColorFactor(
                srgb_to_linear3(m.specular),
            ),
            ..Default::default()
        })
    } else {
        None
    };
    // The night lights: the baked emission at their intensity (KHR_materials_emissive_strength).
    let emissive = maps.and_then(|m| m.emissive);
    let strength = emissive.map(|_| json::extensions::material::EmissiveStrength {
        emissive_strength: json::extensions::material::EmissiveStrengthFactor(params.night_lights),
    });
    json::Material {
        alpha_cutoff: None,
        alpha_mode: Valid(if blend {
            json::material::AlphaMode::Blend
        } else {
            json::material::AlphaMode::Opaque
        }),
        double_sided: shell.double_sided(),
        name: Some(shell.name().into()),
        pbr_metallic_roughness: json::material::PbrMetallicRoughness {
            base_color_factor: json::material::PbrBaseColorFactor([
                base[0], base[1], base[2], m.opacity,
            ]),
            base_color_texture: maps.map(|m| m.color).or(ring).map(|c| json::texture::Info {
                index: c,
                tex_coord: 0,
                extensions: None,
                extras: None,
            }),
            metallic_factor: json::material::StrengthFactor(0.0),
            roughness_factor: json::material::StrengthFactor(m.roughness()),
            metallic_roughness_texture: None,
            extensions: None,
            extras: None,
        },
        normal_texture: maps.map(|m| json::material::NormalTexture {
            index: m.normal,
            scale: 1.0,
            tex_coord: 0,
            extensions: None,
            extras: None,
        }),
        occlusion_texture: None,
        emissive_texture: emissive.map(|e| json::texture::Info {
            index: e,
            tex_coord: 0,
            extensions: None,
            extras: None,
        }),
        emissive_factor: json::material::EmissiveFactor(if m.unlit || emissive.is_some() {
            if m.unlit { base } else { [1.0; 3] }
        } else {
            [0.0; 3]
        }),
        extensions: (specular.is_some() || strength.is_some()).then_some(
            json::extensions::material::Material {
                specular,
                emissive_strength: strength,
            },
        ),
        extras: None,
    }
}

/// The ground's baked textures in the document: colour, normal and, with night lights,
/// emission.
#[derive(Clone, Copy)]
pub(super) struct Maps {
    pub color: json::Index<json::Texture>,
    pub normal: json::Index<json::Texture>,
    pub emissive: Option<json::Index<json::Texture>>,
}

impl Builder<'_> {
    /// The rings' texture (`rings.png`, RGBA) in the buffer, sampled linearly and clamped.
    pub(super) fn ring_texture(&mut self, params: &Params) -> json::Index<json::Texture> {
        use json::texture::{MagFilter, MinFilter, WrappingMode};
        let sampler = self.root.push(json::texture::Sampler {
            mag_filter: Some(Valid(MagFilter::Linear)),
            min_filter: Some(Valid(MinFilter::Linear)),
            wrap_s: Valid(WrappingMode::ClampToEdge),
            wrap_t: Valid(WrappingMode::ClampToEdge),
            name: None,
            extensions: None,
            extras: None,
        });
        let png = crate::export::ring_pngs(params).0;
        self.png_texture(crate::export::RING_TEXTURE_NAMES[0], png, sampler)
    }

    /// A PNG image in the buffer and its texture, named `name`.
    fn png_texture(
        &mut self,
        name: &str,
        png: Vec<u8>,
        sampler: json::Index<json::texture::Sampler>,
    ) -> json::Index<json::Texture> {
        let view = self.view(Cow::Owned(png), None);
        let image = self.root.push(json::Image {
            buffer_view: Some(view),
            mime_type: Some(json::image::MimeType("image/png".into())),
            name: Some(name.into()),
            uri: None,
            extensions: None,
            extras: None,
        });
        self.root.push(json::Texture {
            name: Some(name.into()),
            sampler: Some(sampler),
            source: image,
            extensions: None,
            extras: None,
        })
    }

    /// The ground's colour and normal maps: PNG images in the buffer, one sampler
    /// (trilinear, repeating around, clamped at the poles).
    pub(super) fn textures(&mut self, t: &GroundTextures) -> Maps {
        use json::texture::{MagFilter, MinFilter, WrappingMode};
        let sampler = self.root.push(json::texture::Sampler {
            mag_filter: Some(Valid(MagFilter::Linear)),
            min_filter: Some(Valid(MinFilter::LinearMipmapLinear)),
            wrap_s: Valid(WrappingMode::Repeat),
            wrap_t: Valid(WrappingMode::ClampToEdge),
            name: None,
            extensions: None,
            extras: None,
        });
        let mut texture = |name: &str, png: Vec<u8>| self.png_texture(name, png, sampler);
        Maps {
            color: texture(crate::export::TEXTURE_NAMES[0], t.color_png.clone()),
            normal: texture(crate::export::TEXTURE_NAMES[1], t.normal_png.clone()),
            emissive: t
                .emissive_png
                .clone()
                .map(|png| texture(crate::export::EMISSIVE_TEXTURE_NAME, png)),
        }
    }
}
