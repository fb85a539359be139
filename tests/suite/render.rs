//! The renderer on a real adapter: lavapipe (Mesa's software Vulkan) in CI, any GPU
//! elsewhere. These tests need an adapter; `tests/run.sh` installs lavapipe. They check
//! properties of the pictures, not golden images: Mesa versions differ in rasterisation
//! details, so pixel-exact references would break on every driver update.

#![cfg(feature = "gpu")]
#![allow(clippy::field_reassign_with_default)]

use crate::common;

use little_planet::Params;
use little_planet::Shell;
use little_planet::render::metrics::measure;
use little_planet::render::offscreen::{self, render_image};
use little_planet::render::probe::Probe;
use little_planet::render::{Look, Renderer, RgbaImage, Shading, View};

use crate::common::gpu;

fn render(params: &Params, mode: Shading, w: u32, h: u32) -> RgbaImage {
    let gpu = gpu().expect("the test checked for an adapter");
    let samples = gpu.msaa_samples(offscreen::FORMAT, 4);
    let mut r = Renderer::new(gpu, offscreen::FORMAT, samples);
    r.set_planet(gpu, &common::build(params));
    let view = View {
        shading: mode,
        ..View::default()
    };
    render_image(gpu, &mut r, w, h, &view, &Look::new(params)).unwrap()
}

/// Pixel radius from the image centre.
fn radius(x: u32, y: u32, w: u32, h: u32) -> f32 {
    ((x as f32 + 0.5 - w as f32 / 2.0).powi(2) + (y as f32 + 0.5 - h as f32 / 2.0).powi(2)).sqrt()
}

/// The projected radius (pixels) of a sphere of radius `r` seen by the original camera in
/// an image `h` pixels high.
fn projected(r: f32, h: u32) -> f32 {
    let half = (r / 1000.0).asin().tan();
    half / 37.5f32.to_radians().tan() * h as f32 / 2.0
}

#[test]
fn default_planet_looks_like_figure_4() {
    let Some(_) = gpu() else { return };
    let (w, h) = (512, 512);
    let img = render(&Params::default(), Shading::Cpu, w, h);
    let ground_max = projected(300.0 + 40.0, h); // most mountains are lower
    let atmosphere = projected(400.0, h);
    let (mut water, mut land, mut white, mut disc, mut outside_lit) = (0, 0, 0, 0, 0);
    for y in 0..h {
        for x in 0..w {
            let [r, g, b, a] = img.get(x, y);
            assert_eq!(a, 255);
            let (r, g, b) = (r as i32, g as i32, b as i32);
            let d = radius(x, y, w, h);
            if d > atmosphere + 3.0 {
                // Nothing outside the atmosphere but the black of space.
                assert!(
                    r + g + b <= 6,
                    "({x},{y}) outside the atmosphere is {r},{g},{b}"
                );
                continue;
            }
            if d < ground_max * 0.9 {
                disc += 1;
                if b > r + 30 && b > g + 30 {
                    water += 1;
                }
                if g > r + 20 && g > b + 20 {
                    land += 1;
                }
                if r > 170 && g > 170 && b > 170 && (r - b).abs() < 40 {
                    white += 1;
                }
                // The lit half (the light is to the right): no black holes, no NaN.
                if x as f32 > w as f32 / 2.0 + 10.0 && d < ground_max * 0.6 {
                    assert!(r + g + b > 15, "black pixel at ({x},{y}) on the lit side");
                }
            }
            // The atmosphere's rim, beyond every cloud and mountain, on the lit side.
            let cloud_max = projected(350.0 + 16.0, h);
            if d > cloud_max + 3.0 && d < atmosphere - 3.0 && x as f32 > w as f32 * 0.75 {
                assert!(r + g + b > 10, "no atmosphere at ({x},{y})");
                assert!(r >= b && g >= b, "the atmosphere is yellowish: {r},{g},{b}");
                outside_lit += 1;
            }
        }
    }
    let share = |n: i32| n as f64 / disc as f64;
    eprintln!(
        "water {:.3}, land {:.3}, white {:.3} of {disc} disc pixels; {outside_lit} rim pixels",
        share(water),
        share(land),
        share(white)
    );
    assert!(share(water) > 0.05, "blue water");
    assert!(share(land) > 0.05, "green land");
    assert!(share(white) > 0.02, "white snow and clouds");
    assert!(outside_lit > 100, "an atmosphere rim");
}

#[test]
fn the_ground_is_where_the_camera_puts_it() {
    let Some(_) = gpu() else { return };
    // The ground alone, through the probe pass (which shell each pixel shows; shading
    // can make a steep slope black, so colour would not tell): its silhouette lies
    // between the projected radii of its lowest and highest vertex, with no hole.
    let (w, h) = (256, 256);
    let gpu = gpu().expect("the test checked for an adapter");
    let params = Params::default();
    let planet = common::build(&params);
    let r = Renderer::new(gpu, offscreen::FORMAT, 1);
    let probe = Probe::new(gpu, &r, &planet);
    let mut view = View::default();
    view.visible = little_planet::ShellSet::of(&[Shell::Ground]);
    let b = probe
        .capture(gpu, &r, w, h, &view, &Look::new(&params))
        .unwrap();
    let radii = planet[Shell::Ground]
        .positions
        .iter()
        .map(|&q| common::length(q));
    let (rmin, rmax) = radii.fold((f32::MAX, 0.0f32), |(a, b), r| (a.min(r), b.max(r)));
    let lo = projected(rmin, h) - 1.0;
    let hi = projected(rmax, h) + 1.0;
    let mut inside = 0;
    for y in 0..h {
        for x in 0..w {
            let ground = b.shell((y * w + x) as usize) == Some(little_planet::Shell::Ground);
            let d = radius(x, y, w, h);
            if d > hi {
                assert!(!ground, "ground drawn at radius {d} > {hi}");
            }
            if d < lo {
                assert!(ground, "hole at ({x},{y}), radius {d} < {lo}");
                inside += 1;
            }
        }
    }
    assert!(inside > 2_000, "{inside} pixels inside the lowest ground");
}

#[test]
fn derivative_normals_are_faceted_and_cpu_normals_are_not() {
    let Some(gpu) = gpu() else { return };
    let params = Params::default();
    let planet = common::build(&params);
    let mut r = Renderer::new(gpu, offscreen::FORMAT, 1);
    r.set_planet(gpu, &planet);
    let probe = Probe::new(gpu, &r, &planet);
    let look = Look::new(&params);
    let stats = Shading::ALL.map(|mode| {
        let view = View {
            shading: mode,
            ..View::default()
        };
        let b = probe.capture(gpu, &r, 512, 512, &view, &look).unwrap();
        measure(&b, &params)
    });
    let [cpu, dfdx, split, pixel] = stats;
    eprintln!("cpu {cpu:?}\ndfdx {dfdx:?}\nsplit {split:?}\npixel {pixel:?}");
    assert!(cpu.pixels > 10_000 && cpu.pixels == dfdx.pixels);
    assert!(
        cpu.faceting < 0.3,
        "cpu normals are smooth: {}",
        cpu.faceting
    );
    assert!(
        dfdx.faceting > 0.8,
        "dfdx normals are faceted: {}",
        dfdx.faceting
    );
    assert!(
        split.faceting > cpu.faceting + 0.2 && split.faceting < dfdx.faceting,
        "split lies between: {}",
        split.faceting
    );
    // The CPU normals are nearer the true surface normal than the facets.
    assert!(cpu.mean_error_deg < dfdx.mean_error_deg);
    // The per-pixel normal is the exact one, to float32 rounding, and not faceted: its
    // faceting is the measure's floor (triangle edges are denser where the lighting varies
    // most, near the rim), below the smooth CPU normals'.
    assert!(pixel.pixels == cpu.pixels);
    assert!(
        pixel.mean_error_deg < 0.05,
        "pixel error {}",
        pixel.mean_error_deg
    );
    assert!(
        pixel.p95_error_deg < 0.1,
        "pixel p95 error {}",
        pixel.p95_error_deg
    );
    assert!(
        pixel.faceting < 0.1 && pixel.faceting < cpu.faceting,
        "pixel faceting {}",
        pixel.faceting
    );
}

#[test]
fn split_view_has_a_divider_and_two_halves() {
    let Some(_) = gpu() else { return };
    let (w, h) = (256, 256);
    let params = Params::default();
    let img = render(&params, Shading::Split, w, h);
    // The divider: a white column at the middle, top to bottom (over black space too).
    for y in [2, h / 2, h - 3] {
        let p = img.get(w / 2, y);
        assert!(
            p[0] > 200 && p[1] > 200 && p[2] > 200,
            "divider at y={y}: {p:?}"
        );
    }
    // Left of the divider the picture equals the cpu render, right of it the dfdx one
    // (away from the divider itself).
    let cpu = render(&params, Shading::Cpu, w, h);
    let dfdx = render(&params, Shading::Dfdx, w, h);
    let diff = |a: &RgbaImage, xs: std::ops::Range<u32>| {
        let mut n = 0;
        for y in 0..h {
            for x in xs.clone() {
                let (p, q) = (img.get(x, y), a.get(x, y));
                if (0..3).any(|k| (p[k] as i32 - q[k] as i32).abs() > 2) {
                    n += 1;
                }
            }
        }
        n
    };
    assert_eq!(diff(&cpu, 0..w / 2 - 3), 0);
    assert_eq!(diff(&dfdx, w / 2 + 3..w), 0);
    assert!(diff(&cpu, w / 2 + 3..w) > 100, "the right half is not cpu");
}

/// Runs compute shader `src` (entry `main`, one invocation per element of `data`,
/// `@group(0) @binding(1) var<storage, read_write> pts: array<vec4<f32>>`) with `uniform`
/// at binding 0 when given; returns `pts` after the run.
fn run_compute(src: &str, uniform: Option<&[u8]>, data: &[[f32; 4]], per: u32) -> Vec<[f32; 4]> {
    use wgpu::util::DeviceExt;
    let gpu = gpu().expect("the test checked for an adapter");
    let d = &gpu.device;
    let module = d.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: None,
        source: wgpu::ShaderSource::Wgsl(src.into()),
    });
    let pipeline = d.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: None,
        layout: None,
        module: &module,
        entry_point: Some("main"),
        compilation_options: Default::default(),
        cache: None,
    });
    let bytes: &[u8] = bytemuck::cast_slice(data);
    let buf = d.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: None,
        contents: bytes,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
    });
    let ubuf = uniform.map(|u| {
        d.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: None,
            contents: u,
            usage: wgpu::BufferUsages::UNIFORM,
        })
    });
    let read = d.create_buffer(&wgpu::BufferDescriptor {
        label: None,
        size: bytes.len() as u64,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut entries = vec![wgpu::BindGroupEntry {
        binding: 1,
        resource: buf.as_entire_binding(),
    }];
    if let Some(u) = &ubuf {
        entries.push(wgpu::BindGroupEntry {
            binding: 0,
            resource: u.as_entire_binding(),
        });
    }
    let bg = d.create_bind_group(&wgpu::BindGroupDescriptor {
        label: None,
        layout: &pipeline.get_bind_group_layout(0),
        entries: &entries,
    });
    let mut enc = d.create_command_encoder(&Default::default());
    {
        let mut pass = enc.begin_compute_pass(&Default::default());
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &bg, &[]);
        pass.dispatch_workgroups((data.len() as u32 / per).div_ceil(64), 1, 1);
    }
    enc.copy_buffer_to_buffer(&buf, 0, &read, 0, bytes.len() as u64);
    gpu.queue.submit([enc.finish()]);
    read.map_async(wgpu::MapMode::Read, .., |_| {});
    gpu.wait().unwrap();
    bytemuck::pod_collect_to_vec(&read.get_mapped_range(..).unwrap())
}

#[test]
fn wgsl_classic_noise_matches_the_reference() {
    let Some(_) = gpu() else { return };
    // The ground's per-pixel colour detail, evaluated by the GPU from the same WGSL the
    // renderer uses, against the original GLSL's values (reference tolerance 5e-6).
    let text = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/noise_cnoise3.csv"),
    )
    .unwrap();
    let rows: Vec<[f32; 4]> = text
        .lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f32> = l.split(',').map(|s| s.trim().parse().unwrap()).collect();
            [v[0], v[1], v[2], v[3]]
        })
        .collect();
    let src = format!(
        "{}\n@group(0) @binding(1) var<storage, read_write> pts: array<vec4<f32>>;\n\
         @compute @workgroup_size(64) fn main(@builtin(global_invocation_id) id: vec3<u32>) {{\n\
         if id.x < arrayLength(&pts) {{ pts[id.x].w = cnoise3(pts[id.x].xyz); }} }}",
        include_str!("../../shaders/noise.wgsl")
    );
    let got = run_compute(&src, None, &rows, 1);
    let mut worst = 0.0f32;
    for (i, (g, want)) in got.iter().zip(&rows).enumerate() {
        let err = (g[3] - want[3]).abs();
        worst = worst.max(err);
        assert!(
            err <= 5e-6,
            "row {}: {:?} gave {}, reference {}",
            i + 2,
            &want[..3],
            g[3],
            want[3]
        );
    }
    eprintln!(
        "WGSL cnoise3 worst error {worst:e} over {} rows",
        rows.len()
    );
}

/// The renderer's per-pixel ground colour (WGSL `ground_color`) equals the CPU's
/// (`GroundField::color_srgb`, the exported vertex colours) at the ground's vertices, with
/// snow caps and a moved sea level so every band and the pole rule are exercised.
#[test]
fn wgsl_ground_colour_matches_the_cpu() {
    let Some(_) = gpu() else { return };
    use little_planet::shells::{GroundField, PLANET_RADIUS};
    let mut params = Params::default();
    params.segments = 48;
    params.pole_size = 0.3;
    params.sea_level = 8.0;
    params.altitude = 60.0;
    let field = GroundField::new(&params);
    let base = little_planet::sphere::BaseSphere::new(params.sphere, params.segments);
    let mut data = Vec::new();
    let mut want = Vec::new();
    for (d, &t) in base.dirs.iter().zip(&base.pole_t) {
        let p = d.map(|c| c * PLANET_RADIUS);
        let e = field.elevation(p);
        let q = [0, 1, 2].map(|k| p[k] + d[k] * e);
        data.push([q[0], q[1], q[2], e]);
        data.push([t, 0.0, 0.0, 0.0]);
        want.push(field.color_srgb(q, e, t));
    }
    let gpu = gpu().expect("the test checked for an adapter");
    let renderer = Renderer::new(gpu, offscreen::FORMAT, 1);
    let uniform =
        renderer.view_uniform(&View::default(), &Look::new(&params), [0.0, 0.0, 1.0, 1.0]);
    let src = format!(
        "{}\n@group(0) @binding(1) var<storage, read_write> pts: array<vec4<f32>>;\n\
         @compute @workgroup_size(64) fn main(@builtin(global_invocation_id) id: vec3<u32>) {{\n\
         if 2u * id.x < arrayLength(&pts) {{ let a = pts[2u * id.x]; let t = pts[2u * id.x + 1u].x;\n\
         pts[2u * id.x + 1u] = vec4<f32>(ground_color(a.xyz, a.w, t), 0.0); }} }}",
        little_planet::render::shader_source()
    );
    let got = run_compute(&src, Some(bytemuck::bytes_of(&uniform)), &data, 2);
    let (mut worst, mut off, mut snow) = (0.0f32, 0, 0);
    for (i, w) in want.iter().enumerate() {
        let g = got[2 * i + 1];
        let err = (0..3).map(|k| (g[k] - w[k]).abs()).fold(0.0, f32::max);
        worst = worst.max(err);
        off += (err > 1e-4) as usize;
        snow += (w[1] > 0.85) as usize;
    }
    eprintln!(
        "WGSL ground colour: worst {worst:e}, {off} of {} over 1e-4",
        want.len()
    );
    assert!(
        snow * 20 > want.len() && snow * 20 < want.len() * 19,
        "{snow} of {} vertices snow: the test misses a band or the poles",
        want.len()
    );
    // The pole rule is a step of a noise value: a vertex within a few ulps of it may fall
    // on the other side on the GPU.
    assert!(
        off * 1000 <= want.len(),
        "{off} of {} vertices differ",
        want.len()
    );
}

/// Rows of a reference CSV of `dims` coordinates, as `[coords..., value]` padded to 8.
fn reference_rows(name: &str, dims: usize) -> Vec<[f32; 8]> {
    let text = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/data")
            .join(name),
    )
    .unwrap();
    text.lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f32> = l.split(',').map(|s| s.trim().parse().unwrap()).collect();
            let mut r = [0.0; 8];
            r[..=dims].copy_from_slice(&v[..=dims]);
            r
        })
        .collect()
}

/// The `pixel` mode's WGSL simplex noise (`shaders/simplex.wgsl`), run on the GPU: its
/// values against the original GLSL's reference values within the reference's tolerance
/// (snoise3's triple-tie rows against the fixed, continuous value, as on the CPU), and its
/// analytic gradients against the CPU's.
#[test]
fn wgsl_simplex_noise_and_gradients_match() {
    let Some(_) = gpu() else { return };
    use little_planet::noise::{snoise3, snoise3_grad, snoise4_grad};
    for (name, dims) in [("noise_snoise3.csv", 3), ("noise_snoise4.csv", 4)] {
        let rows = reference_rows(name, dims);
        // Two vec4 per row: the point in, then (value, gradient) out.
        let data: Vec<[f32; 4]> = rows
            .iter()
            .flat_map(|r| [[r[0], r[1], r[2], r[3]], [0.0; 4]])
            .collect();
        let call = if dims == 3 {
            "let r = snoise3_grad(a.xyz); pts[2u * id.x + 1u] = r; let w = r.x;"
        } else {
            "let r = snoise4_grad(a); pts[2u * id.x + 1u] = vec4<f32>(r.value, r.grad.xyz); \
             let w = r.grad.w;"
        };
        let src = format!(
            "{}\n{}\n@group(0) @binding(1) var<storage, read_write> pts: array<vec4<f32>>;\n\
             @compute @workgroup_size(64) fn main(@builtin(global_invocation_id) id: vec3<u32>) {{\n\
             if 2u * id.x < arrayLength(&pts) {{ let a = pts[2u * id.x]; {call} pts[2u * id.x].w = w; }} }}",
            include_str!("../../shaders/noise.wgsl"),
            include_str!("../../shaders/simplex.wgsl")
        );
        let got = run_compute(&src, None, &data, 2);
        let (mut worst_v, mut worst_g) = (0.0f32, 0.0f32);
        for (i, r) in rows.iter().enumerate() {
            let p = &r[..dims];
            let scale = 1.0 + p.iter().fold(0.0f32, |m, v| m.max(v.abs()));
            let out = got[2 * i + 1];
            let (want, grad): (f32, Vec<f32>) = if dims == 3 {
                let (_, g) = snoise3_grad([p[0], p[1], p[2]]);
                // The file's value off the triple tie (there the CPU's is the continuous one).
                let file = if p.iter().all(|c| c.fract() == 0.0) {
                    snoise3([p[0], p[1], p[2]])
                } else {
                    r[3]
                };
                (file, g.to_vec())
            } else {
                let (_, g) = snoise4_grad([p[0], p[1], p[2], p[3]]);
                (r[4], g.to_vec())
            };
            let gpu_grad: Vec<f32> = if dims == 3 {
                vec![out[1], out[2], out[3]]
            } else {
                vec![out[1], out[2], out[3], got[2 * i][3]]
            };
            let ev = (out[0] - want).abs() / (1e-6 * scale);
            let eg = grad
                .iter()
                .zip(&gpu_grad)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f32::max)
                / (1e-4 * scale);
            worst_v = worst_v.max(ev);
            worst_g = worst_g.max(eg);
            assert!(
                ev <= 1.0,
                "{name} row {}: {p:?} gave {}, want {want}",
                i + 2,
                out[0]
            );
            assert!(
                eg <= 1.0,
                "{name} row {}: {p:?} gradient {gpu_grad:?}, CPU {grad:?}",
                i + 2
            );
        }
        eprintln!(
            "WGSL {name}: worst value error {worst_v:.3} x tol, gradient {worst_g:.3} x 1e-4 (1 + |p|)"
        );
    }
}

/// The `pixel` mode follows a loop's cross-fade (`loop_period`) as the CPU's fields do:
/// in the middle of a loop, where both time windows weigh, its normal is still exact.
#[test]
fn pixel_normals_follow_a_looped_field() {
    let Some(gpu) = gpu() else { return };
    let params = Params {
        loop_period: 16.0,
        time: 9.0,
        ..Params::default()
    };
    let planet = common::build(&params);
    let mut r = Renderer::new(gpu, offscreen::FORMAT, 1);
    r.set_planet(gpu, &planet);
    let probe = Probe::new(gpu, &r, &planet);
    let view = View {
        shading: Shading::Pixel,
        ..View::default()
    };
    let b = probe
        .capture(gpu, &r, 384, 384, &view, &Look::new(&params))
        .unwrap();
    let pixel = measure(&b, &params);
    assert!(
        pixel.mean_error_deg < 0.05 && pixel.p95_error_deg < 0.1,
        "{pixel:?}"
    );
}
