//! The WGSL prelude, generated from the Rust definitions: the uniform structs' layouts,
//! the shell ids, the shading codes, the radii, the octave count and the material slots.
//! Nothing in `shaders/` repeats a Rust constant by hand; the shaders use these names.
//!
//! The pattern is Bevy's `ShaderType` derive and shader defs, in a few lines: a uniform
//! struct is declared once with `uniform_struct!`, which makes the `#[repr(C)]` Rust
//! struct and its WGSL text from the same field list, and `WgslType` maps each Rust
//! field type to its WGSL type. Field types are only those whose `repr(C)` layout is the
//! WGSL uniform layout (16-byte vectors and matrices, arrays of them, structs of them), so
//! the two agree by construction; a naga test checks the sizes anyway.

use super::Shading;
use crate::color::srgb;
use crate::keyword::Keyword;
use crate::shell::Shell;
use crate::shells::{CLOUD_RADIUS, OCTAVE_WEIGHTS, OCTAVES, PLANET_RADIUS};
use crate::shells::{gas, lights, palette};
use std::fmt::Write;

/// A Rust type with a WGSL uniform counterpart of the same size and layout.
pub(crate) trait WgslType {
    /// The WGSL type, e.g. `vec4<f32>`.
    fn wgsl_type() -> String;
}

impl WgslType for [f32; 4] {
    fn wgsl_type() -> String {
        "vec4<f32>".into()
    }
}

impl WgslType for [u32; 4] {
    fn wgsl_type() -> String {
        "vec4<u32>".into()
    }
}

/// A column-major 4 x 4 matrix (glam's `Mat4::to_cols_array`).
impl WgslType for [f32; 16] {
    fn wgsl_type() -> String {
        "mat4x4<f32>".into()
    }
}

impl<const N: usize> WgslType for [[f32; 4]; N] {
    fn wgsl_type() -> String {
        format!("array<vec4<f32>, {N}>")
    }
}

/// A struct declared with `uniform_struct!`.
pub(crate) trait WgslStruct {
    /// The struct's WGSL declaration.
    fn wgsl_struct() -> String;
}

/// Declares a uniform struct once for both languages: the `#[repr(C)]`, `Pod` Rust struct
/// and, through [`WgslStruct`], the WGSL `struct NAME { ... }` with the same fields in the
/// same order, its doc comments as WGSL comments. Arrays of such a struct are WGSL
/// arrays of it.
macro_rules! uniform_struct {
    (
        $(#[doc = $doc:literal])*
        $vis:vis struct $name:ident as $wgsl:literal {
            $(
                $(#[doc = $fdoc:literal])*
                $field:ident : $ty:ty
            ),* $(,)?
        }
    ) => {
        $(#[doc = $doc])*
        #[doc = concat!("\n\nIn WGSL: `", $wgsl, "` (generated, see `render::wgsl`).")]
        #[repr(C)]
        #[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
        $vis struct $name {
            $(
                $(#[doc = $fdoc])*
                pub(crate) $field: $ty,
            )*
        }

        impl $crate::render::wgsl::WgslStruct for $name {
            fn wgsl_struct() -> String {
                let mut s = String::new();
                $(s.push_str(&format!("//{}\n", $doc));)*
                s.push_str(concat!("struct ", $wgsl, " {\n"));
                $(
                    $(s.push_str(&format!("    //{}\n", $fdoc));)*
                    s.push_str(&format!(
                        "    {}: {},\n",
                        stringify!($field),
                        <$ty as $crate::render::wgsl::WgslType>::wgsl_type()
                    ));
                )*
                s.push_str("}\n");
                s
            }
        }

        impl<const N: usize> $crate::render::wgsl::WgslType for [$name; N] {
            fn wgsl_type() -> String {
                format!("array<{}, {N}>", $wgsl)
            }
        }

        impl $crate::render::wgsl::WgslType for $name {
            fn wgsl_type() -> String {
                $wgsl.into()
            }
        }
    };
}
pub(crate) use uniform_struct;

/// The upper-case WGSL name of a keyword: `pixel` -> `PIXEL`.
fn const_name(word: &str) -> String {
    word.to_ascii_uppercase()
}

/// The prelude's constants: `SHELL_*` (`Shell::index`), `SHADING_*` (`Shading::code`),
/// the radii, `OCTAVES` and their weights, `SHELL_COUNT` (the material slots), the ground's palette
/// (`GROUND_*`), the sRGB curve (`SRGB_*`), the sRGB target's mode and the probe's shell
/// tag.
pub fn constants() -> String {
    let mut s = String::from("// Generated from the Rust definitions (`render::wgsl`).\n");
    for shell in Shell::ALL {
        let _ = writeln!(
            s,
            "const SHELL_{}: u32 = {}u;",
            const_name(shell.name()),
            shell.index()
        );
    }
    let _ = writeln!(s, "const SHELL_COUNT: u32 = {}u;", Shell::COUNT);
    for mode in Shading::ALL {
        let _ = writeln!(
            s,
            "const SHADING_{}: u32 = {}u;",
            const_name(mode.keyword()),
            mode.code()
        );
    }
    let _ = writeln!(s, "const PLANET_RADIUS: f32 = {PLANET_RADIUS:?};");
    let _ = writeln!(s, "const CLOUD_RADIUS: f32 = {CLOUD_RADIUS:?};");
    let _ = writeln!(s, "const OCTAVES: u32 = {OCTAVES}u;");
    let weights: Vec<String> = OCTAVE_WEIGHTS.iter().map(|w| format!("{w:?}")).collect();
    let _ = writeln!(
        s,
        "const OCTAVE_WEIGHTS: array<f32, {OCTAVES}> = array<f32, {OCTAVES}>({});",
        weights.join(", ")
    );
    for (prefix, table) in [
        ("GROUND", &palette::ALL[..]),
        ("LIGHTS", &lights::consts::ALL[..]),
        ("GAS", &gas::consts::ALL[..]),
    ] {
        for &(name, values) in table {
            constant(&mut s, prefix, name, values);
        }
    }
    for (name, v) in [
        ("GAMMA", srgb::GAMMA),
        ("SCALE", srgb::SCALE),
        ("OFFSET", srgb::OFFSET),
        ("SLOPE", srgb::SLOPE),
        ("DISPLAY_KNEE", srgb::DISPLAY_KNEE),
        ("LINEAR_KNEE", srgb::LINEAR_KNEE),
    ] {
        let _ = writeln!(s, "const SRGB_{name}: f32 = {:?};", v as f32);
    }
    let _ = writeln!(s, "const TARGET_SRGB: u32 = {TARGET_SRGB}u;");
    let _ = writeln!(s, "const PROBE_SHELL_BASE: u32 = {PROBE_SHELL_BASE}u;");
    s
}

/// `const {prefix}_{name}: f32 = ...;` (or a vector of its values) into `s`.
fn constant(s: &mut String, prefix: &str, name: &str, values: &[f32]) {
    let list = values
        .iter()
        .map(|v| format!("{v:?}"))
        .collect::<Vec<_>>()
        .join(", ");
    let (ty, value) = match values.len() {
        1 => ("f32".to_string(), list),
        n => (format!("vec{n}<f32>"), format!("vec{n}<f32>({list})")),
    };
    let _ = writeln!(s, "const {prefix}_{name}: {ty} = {value};");
}

/// `modes.y` when the target is sRGB: the shader writes linear values, which the target
/// encodes (0: the shader's values are stored as they are).
pub(crate) const TARGET_SRGB: u32 = 1;
/// The probe's shell tag: the shell's index plus this, so that 0 is "no shell hit".
pub(crate) const PROBE_SHELL_BASE: u32 = 1;
