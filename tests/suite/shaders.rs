//! The WGSL the renderer loads, parsed and validated by naga: no GPU needed.

#![cfg(feature = "gpu")]

use little_planet::render::renderer::{MaterialUniform, ViewUniform};
use little_planet::render::{Shading, shader_source};

fn validate(source: &str) -> naga::Module {
    let module = naga::front::wgsl::parse_str(source)
        .unwrap_or_else(|e| panic!("WGSL does not parse:\n{}", e.emit_to_string(source)));
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::default(),
    )
    .validate(&module)
    .unwrap_or_else(|e| panic!("WGSL does not validate:\n{}", e.emit_to_string(source)));
    module
}

#[test]
fn the_renderers_shaders_validate() {
    let module = validate(&shader_source());
    let entries: Vec<&str> = module
        .entry_points
        .iter()
        .map(|e| e.name.as_str())
        .collect();
    // Every entry point the pipelines name exists.
    for name in [
        "vs_main",
        "vs_sun",
        "vs_wire",
        "vs_divider",
        "vs_probe",
        "fs_ground",
        "fs_water",
        "fs_clouds",
        "fs_atmosphere",
        "fs_sun",
        "fs_wire",
        "fs_divider",
        "fs_probe",
    ] {
        assert!(entries.contains(&name), "missing entry point {name}");
    }
}

#[test]
fn the_noise_file_validates_on_its_own() {
    let src = format!(
        "{}\n@fragment fn fs(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> \
         {{ return vec4<f32>(cnoise3(p.xyz)); }}",
        include_str!("../../shaders/noise.wgsl")
    );
    validate(&src);
}

/// The size naga gives the WGSL struct `name`.
fn wgsl_size(module: &naga::Module, name: &str) -> u32 {
    let (_, ty) = module
        .types
        .iter()
        .find(|(_, t)| t.name.as_deref() == Some(name))
        .unwrap_or_else(|| panic!("struct {name}"));
    ty.inner.size(module.to_ctx())
}

#[test]
fn the_uniforms_match_the_rust_structs() {
    let module = validate(&shader_source());
    assert_eq!(
        wgsl_size(&module, "View") as usize,
        std::mem::size_of::<ViewUniform>()
    );
    assert_eq!(
        wgsl_size(&module, "Material") as usize,
        std::mem::size_of::<MaterialUniform>()
    );
}

/// The files in `shaders/` repeat none of the Rust side's constants or layouts: those come
/// from the generated prelude (`render::wgsl`), so a change on the Rust side cannot leave
/// a stale copy behind.
#[test]
fn the_shader_files_repeat_no_rust_constant() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
    let hand_written = [
        "const SHELL_",
        "const SHADING_",
        "const PLANET_RADIUS",
        "const CLOUD_RADIUS",
        "const OCTAVES",
        "const OCTAVE_WEIGHTS",
        "1.0 / f32(k",
        "struct View",
        "struct Material",
        "struct Fields",
        "materials[0",
        "materials[1",
        "materials[2",
        "materials[3",
        "materials[4",
        "< 9u",
        "300.0",
        "350.0",
        "const GROUND_",
        "const SRGB_",
        "const TARGET_SRGB",
        "const PROBE_SHELL_BASE",
        "0.75, 0.68",
        "12.92",
        "1.055",
        "0.04045",
        "modes.y == 1u",
        ") - 1u",
    ];
    let mut files = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "wgsl") {
            continue;
        }
        files += 1;
        let text = std::fs::read_to_string(&path).unwrap();
        for (n, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap();
            for h in hand_written {
                assert!(
                    !code.contains(h),
                    "{}:{}: `{h}` is the Rust side's; take it from the prelude",
                    path.display(),
                    n + 1
                );
            }
        }
    }
    assert_eq!(files, 3, "shaders/ holds noise, simplex and planet");
}

/// The value of WGSL constant `name`.
fn wgsl_const(module: &naga::Module, name: &str) -> naga::Literal {
    let (_, c) = module
        .constants
        .iter()
        .find(|(_, c)| c.name.as_deref() == Some(name))
        .unwrap_or_else(|| panic!("const {name}"));
    match module.global_expressions[c.init] {
        naga::Expression::Literal(l) => l,
        ref e => panic!("{name} = {e:?}"),
    }
}

#[test]
fn the_shaders_constants_match_the_rust_side() {
    use little_planet::Shell;
    use little_planet::shells::{CLOUD_RADIUS, PLANET_RADIUS};
    let module = validate(&shader_source());
    for (name, mode) in [
        ("SHADING_CPU", Shading::Cpu),
        ("SHADING_DFDX", Shading::Dfdx),
        ("SHADING_SPLIT", Shading::Split),
        ("SHADING_PIXEL", Shading::Pixel),
    ] {
        assert_eq!(
            wgsl_const(&module, name),
            naga::Literal::U32(mode.code()),
            "{name}"
        );
    }
    for (name, shell) in [
        ("SHELL_GROUND", Shell::Ground),
        ("SHELL_WATER", Shell::Water),
        ("SHELL_CLOUDS", Shell::Clouds),
        ("SHELL_ATMOSPHERE", Shell::Atmosphere),
        ("SHELL_SUN", Shell::Sun),
    ] {
        let want = naga::Literal::U32(shell.index() as u32);
        assert_eq!(wgsl_const(&module, name), want, "{name}");
    }
    assert_eq!(
        wgsl_const(&module, "PLANET_RADIUS"),
        naga::Literal::F32(PLANET_RADIUS)
    );
    assert_eq!(
        wgsl_const(&module, "CLOUD_RADIUS"),
        naga::Literal::F32(CLOUD_RADIUS)
    );
    // The ground's palette and the sRGB curve, as the CPU's colours use them.
    use little_planet::color::srgb;
    use little_planet::shells::palette;
    for (name, want) in [
        ("GROUND_ROCK", palette::ROCK),
        ("GROUND_FOREST", palette::FOREST),
        ("GROUND_DIM", palette::DIM),
        ("GROUND_BLEND", palette::BLEND),
        ("SRGB_GAMMA", srgb::GAMMA as f32),
        ("SRGB_SLOPE", srgb::SLOPE as f32),
        ("SRGB_DISPLAY_KNEE", srgb::DISPLAY_KNEE as f32),
    ] {
        assert_eq!(
            wgsl_const(&module, name),
            naga::Literal::F32(want),
            "{name}"
        );
    }
}
