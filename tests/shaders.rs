//! The WGSL the renderer loads, parsed and validated by naga: no GPU needed.

use little_planet::render::SHADER_SOURCE;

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
    let module = validate(SHADER_SOURCE);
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
        include_str!("../shaders/noise.wgsl")
    );
    validate(&src);
}

#[test]
fn the_frame_uniform_matches_the_shader() {
    // The Rust side's layout is checked by wgpu at bind time; here the WGSL struct size.
    let module = validate(SHADER_SOURCE);
    let frame = module
        .types
        .iter()
        .find(|(_, t)| t.name.as_deref() == Some("Frame"))
        .expect("struct Frame");
    let size = frame.1.inner.size(module.to_ctx());
    // mat4x4 (64) + 5 vec4 (80) + 5 materials of 3 vec4 (240).
    assert_eq!(size, 64 + 80 + 240);
}
