//! Worlds beyond the paper's Earth: shells that switch off (`water`, `clouds`,
//! `atmosphere`), each in no export, render or frame; the paper's planet, with them on,
//! keeps its bytes (`paper_bytes.rs`).

use crate::common;
use little_planet::animation::{Animation, Frames};
use little_planet::export::{self, ExportOptions, Format};
use little_planet::{Params, Planet, Shell};

/// `segments=32` and `key=off` for each of `off`.
fn params_with(off: &[&str]) -> Params {
    let mut p = Params {
        segments: 32,
        ..Params::default()
    };
    for key in off {
        p.set(key, "off").unwrap();
    }
    p.validate().unwrap();
    p
}

#[test]
fn a_shell_switched_off_is_in_no_export_and_no_frame() {
    for off in [
        &["water"][..],
        &["clouds"],
        &["atmosphere"],
        &["water", "clouds", "atmosphere"],
    ] {
        let p = params_with(off);
        let gone: Vec<Shell> = Shell::ALL
            .into_iter()
            .filter(|s| off.contains(&Params::switch_of(*s).unwrap_or("")) || *s == Shell::Rings)
            .collect();
        assert_eq!(gone.len(), off.len() + 1, "and the rings, off by default");
        assert!(gone.iter().all(|s| !p.shells().has(*s)));
        let animation = Animation::new(0.25, 8, false).unwrap();
        let export_params = animation.params(&p);
        let frames = Frames::new(&export_params, animation, |_| {});
        let planet = Planet::build(&export_params, |_| {});
        let opts = ExportOptions {
            frames: Some(&frames),
            ..ExportOptions::default()
        };
        let files = export::encode_with(&planet, &export_params, Format::All, &opts).unwrap();
        let names: Vec<&str> = files.iter().map(|f| f.name.as_str()).collect();
        let glb = files
            .iter()
            .find(|f| f.name == "planet.glb")
            .unwrap()
            .bytes();
        let (doc, _, _) = gltf::import_slice(&glb).expect("the gltf crate reads it");
        let nodes: Vec<String> = doc
            .nodes()
            .filter_map(|n| n.name().map(str::to_string))
            .collect();
        for shell in Shell::ALL {
            let name = shell.name();
            let is_off = gone.contains(&shell);
            // glTF: no node of the shell, nor of its frames (`water_0001`, ...).
            assert_eq!(
                nodes
                    .iter()
                    .any(|n| n == name || n.starts_with(&format!("{name}_"))),
                !is_off,
                "{off:?}: {name} among the glTF's nodes {nodes:?}"
            );
            assert_eq!(planet.has(shell), !is_off, "{off:?}: {name}");
            // OBJ: no file of the shell (the sun has none anyway).
            if shell.in_obj() {
                assert_eq!(
                    names
                        .iter()
                        .any(|n| n.starts_with(name) && n.ends_with(".obj")),
                    !is_off,
                    "{off:?}: {name} among {names:?}"
                );
            }
        }
        // Every mesh that is exported re-imports with a vertex; none is an empty stand-in.
        for mesh in doc.meshes() {
            assert!(mesh.primitives().all(|p| p.attributes().count() > 0));
        }
        // The scene of the `.blend` and the add-on lists only the shells there are.
        let opts = export::BlendOptions {
            blender: Default::default(),
            size: (64, 64),
            samples: 1,
        };
        let scene = export::blend::scene(&p, &opts, None, false);
        let listed: Vec<&str> = scene.shells.iter().map(|s| s.name).collect();
        for shell in &gone {
            assert!(!listed.contains(&shell.name()), "{off:?}: {listed:?}");
        }
        assert_eq!(listed.len(), Shell::COUNT - gone.len());
    }
}

/// The USD file of a planet without water has no water prim (Pixar's library reads it).
#[test]
fn usd_leaves_out_a_shell_switched_off() {
    let Some(python) = common::need(common::Tool::UsdPython) else {
        return;
    };
    let dir = common::export_into(
        "worlds-usd",
        &["--format", "usd", "--segments", "24", "--set", "water=off"],
    );
    let o = std::process::Command::new(python)
        .args([
            "-c",
            "import sys; from pxr import Usd; stage = Usd.Stage.Open(sys.argv[1]); \
             print(' '.join(str(p.GetName()) for p in stage.Traverse()))",
        ])
        .arg(dir.join("planet.usdc"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let prims = String::from_utf8_lossy(&o.stdout);
    assert!(prims.split(' ').any(|p| p == "ground"), "{prims}");
    assert!(!prims.split(' ').any(|p| p.starts_with("water")), "{prims}");
}

/// `planet render` of a planet whose clouds are off is the same picture as the planet's
/// with clouds of no density, which draw nothing.
#[cfg(feature = "gpu")]
#[test]
fn a_render_without_clouds_is_a_render_of_invisible_clouds() {
    let Some(_) = common::gpu() else { return };
    let dir = common::temp_dir("worlds-render");
    let render = |name: &str, set: &str| {
        let o = common::planet(
            &dir,
            &[
                "render",
                "--size",
                "96x96",
                "--segments",
                "48",
                "--set",
                set,
                "--out",
                name,
            ],
        );
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        little_planet::render::RgbaImage::read_png(&dir.join(name)).unwrap()
    };
    let off = render("off.png", "clouds=off");
    let invisible = render("invisible.png", "cloud_density=0");
    let on = render("on.png", "clouds=on");
    assert!(
        off.pixels == invisible.pixels,
        "clouds off draws as clouds of no density"
    );
    assert!(
        off.pixels != on.pixels,
        "the clouds are in the default render"
    );
}

/// Lague's crater shape (`MODEL.md`, "Craters"), in f64, from an exported catalogue.
fn crater_height(catalogue: &serde_json::Value, n: [f64; 3]) -> f64 {
    let f = |v: &serde_json::Value| v.as_f64().unwrap();
    let (big_r, depth) = (f(&catalogue["planet_radius"]), f(&catalogue["depth"]));
    let (steep, width) = (f(&catalogue["rim_steepness"]), f(&catalogue["rim_width"]));
    let smin = |a: f64, b: f64, k: f64| {
        let h = ((b - a + k) / (2.0 * k)).clamp(0.0, 1.0);
        a * h + b * (1.0 - h) - k * h * (1.0 - h)
    };
    let mut sum = 0.0;
    for c in catalogue["craters"].as_array().unwrap() {
        let centre: Vec<f64> = c["centre"].as_array().unwrap().iter().map(f).collect();
        let (r, floor, k) = (f(&c["radius"]), f(&c["floor"]), f(&c["smoothness"]));
        let d = (0..3)
            .map(|a| (n[a] - centre[a]).powi(2))
            .sum::<f64>()
            .sqrt();
        let x = d / r;
        let cavity = x * x - 1.0;
        let rim = steep * (x - 1.0 - width).min(0.0).powi(2);
        sum += r * smin(smin(cavity, floor, -k), rim, k);
    }
    big_r * depth * sum
}

/// The ground with craters, less the same ground without them, is at every vertex the sum
/// of the exported catalogue's crater shapes; the glTF's ground node carries the same
/// catalogue, and a planet without craters none.
#[test]
fn craters_are_the_catalogues_shapes_at_every_vertex() {
    let p = Params {
        segments: 96,
        craters: 400,
        crater_depth: 2.0,
        ..Params::default()
    };
    let planet = Planet::build(&p, |_| {});
    let files = export::encode(&planet, &p, Format::Glb).unwrap();
    let file = |name: &str| files.iter().find(|f| f.name == name).map(|f| f.bytes());
    let catalogue: serde_json::Value =
        serde_json::from_slice(&file("craters.json").expect("craters.json")).unwrap();
    assert_eq!(catalogue["craters"].as_array().unwrap().len(), 400);
    let (doc, _, _) = gltf::import_slice(file("planet.glb").unwrap()).unwrap();
    let ground = doc.nodes().find(|n| n.name() == Some("ground")).unwrap();
    let extras: serde_json::Value =
        serde_json::from_str(ground.extras().as_ref().unwrap().get()).unwrap();
    assert_eq!(
        extras["craters"], catalogue,
        "the glTF's catalogue is craters.json's"
    );

    let plain = Params {
        craters: 0,
        ..p.clone()
    };
    let plain_planet = Planet::build(&plain, |_| {});
    let flat_files = export::encode(&plain_planet, &plain, Format::Glb).unwrap();
    assert!(flat_files.iter().all(|f| f.name != "craters.json"));

    let base = common::base_for(&p);
    let with = little_planet::shells::build(Shell::Ground, &p, &base);
    let without = little_planet::shells::build(Shell::Ground, &plain, &base);
    let (mut inside, mut worst) = (0, 0.0f64);
    for ((a, b), n) in with
        .positions
        .iter()
        .zip(&without.positions)
        .zip(&base.dirs)
    {
        let len = |v: &[f32; 3]| v.iter().map(|&x| (x as f64).powi(2)).sum::<f64>().sqrt();
        let n = n.map(|x| x as f64);
        let want = crater_height(&catalogue, n);
        let got = len(a) - len(b);
        worst = worst.max((got - want).abs());
        inside += usize::from(want.abs() > 0.01);
    }
    assert!(
        worst < 2e-3,
        "the ground moved by the craters' shapes, to {worst}"
    );
    assert!(
        inside > with.positions.len() / 10,
        "{inside} vertices in a crater"
    );
}

#[cfg(feature = "gpu")]
/// The rings of `ringed_plain`: a bare sphere (altitude 0, nothing but the ground and the
/// rings) tilted -25 degrees (the sun low over the rings, their shadow on the planet in
/// view), so that a pixel's point is where a ray meets radius 300.
const RINGED_PLAIN: [&str; 12] = [
    "--set",
    "rings=on",
    "--set",
    "axial_tilt=-25",
    "--set",
    "altitude=0",
    "--set",
    "water=off",
    "--set",
    "clouds=off",
    "--set",
    "atmosphere=off",
];

#[cfg(feature = "gpu")]
fn ringed_plain() -> Params {
    let mut p = Params::default();
    for pair in RINGED_PLAIN.chunks(2) {
        p.set_assignment(pair[1]).unwrap();
    }
    p
}

type V3 = [f64; 3];

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[cfg(feature = "gpu")]
fn add(a: V3, b: V3, k: f64) -> V3 {
    [a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2]]
}

#[cfg(feature = "gpu")]
fn unit(a: V3) -> V3 {
    let l = dot(a, a).sqrt();
    a.map(|c| c / l)
}

#[cfg(feature = "gpu")]
/// What the renderer's shadows need of the rings, recomputed here from their texture.
struct Rings {
    texels: Vec<[u8; 4]>,
    radii: [f64; 2],
    normal: V3,
    light: V3,
}

#[cfg(feature = "gpu")]
impl Rings {
    fn new(p: &Params) -> Rings {
        let t = (p.axial_tilt as f64).to_radians();
        Rings {
            texels: little_planet::shells::rings::ring_texels(p),
            radii: [p.ring_inner as f64 * 300.0, p.ring_outer as f64 * 300.0],
            normal: [0.0, t.cos(), t.sin()],
            light: little_planet::scene::LIGHT_POSITION.map(f64::from),
        }
    }

    /// The texture at radius r, filtered linearly between texel centres (0 outside).
    fn texel(&self, r: f64) -> [f64; 4] {
        let u = (r - self.radii[0]) / (self.radii[1] - self.radii[0]);
        if !(0.0..=1.0).contains(&u) {
            return [0.0; 4];
        }
        let n = self.texels.len();
        let x = (u * n as f64 - 0.5).clamp(0.0, n as f64 - 1.0);
        let (i, f) = (x.floor() as usize, x.fract());
        let j = (i + 1).min(n - 1);
        std::array::from_fn(|c| {
            (self.texels[i][c] as f64 * (1.0 - f) + self.texels[j][c] as f64 * f) / 255.0
        })
    }

    /// Where the line from `p` along `d` meets the ring plane (its parameter), if ahead.
    fn plane_hit(&self, p: V3, d: V3) -> Option<f64> {
        let dn = dot(d, self.normal);
        let t = -dot(p, self.normal) / dn;
        (dn.abs() > 1e-9 && t > 0.0).then_some(t)
    }

    /// The rings' opacity on the way from `p` to the sun.
    fn shadow_alpha(&self, p: V3) -> f64 {
        let l = unit(add(self.light, p, -1.0));
        self.plane_hit(p, l).map_or(0.0, |t| {
            self.texel(dot(add(p, l, t), add(p, l, t)).sqrt())[3]
        })
    }
}

#[cfg(feature = "gpu")]
/// The ray from the original camera through pixel (x, y) of a `size`-square render.
fn camera_ray(x: u32, y: u32, size: u32) -> (V3, V3) {
    let k = (little_planet::scene::CAMERA_FOV_Y_DEG as f64).to_radians() / 2.0;
    let nx = ((x as f64 + 0.5) / size as f64) * 2.0 - 1.0;
    let ny = 1.0 - ((y as f64 + 0.5) / size as f64) * 2.0;
    (
        little_planet::scene::CAMERA_POSITION.map(f64::from),
        unit([nx * k.tan(), ny * k.tan(), -1.0]),
    )
}

#[cfg(feature = "gpu")]
/// Where a ray meets the sphere of radius r about the origin first, if it does.
fn sphere_hit(o: V3, d: V3, r: f64) -> Option<f64> {
    let b = dot(o, d);
    let c = dot(o, o) - r * r;
    let disc = b * b - c;
    (disc > 0.0).then(|| -b - disc.sqrt())
}

#[cfg(feature = "gpu")]
#[test]
fn the_rings_shadow_the_planet_by_their_opacity_and_the_planet_shadows_them() {
    let Some(_) = common::gpu() else { return };
    let dir = common::temp_dir("worlds-rings");
    const SIZE: u32 = 512;
    let render = |name: &str, rings: &str| {
        let size = format!("{SIZE}x{SIZE}");
        let mut args = vec!["render", "--size", &size, "--segments", "256"];
        args.extend(RINGED_PLAIN);
        args.extend(["--set", rings, "--out", name]);
        let o = common::planet(&dir, &args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        little_planet::render::RgbaImage::read_png(&dir.join(name)).unwrap()
    };
    let ringed = render("ringed.png", "rings=on");
    let bare = render("bare.png", "rings=off");
    let p = ringed_plain();
    let rings = Rings::new(&p);
    let sum = |c: [u8; 4]| c[..3].iter().map(|&v| v as f64).sum::<f64>();
    let (mut shadowed, mut lit_ring, mut dark_ring, mut bad) = (0, 0, 0, Vec::new());
    for y in 0..SIZE {
        for x in 0..SIZE {
            let (o, d) = camera_ray(x, y, SIZE);
            let ring_t = rings.plane_hit(o, d);
            let on_ring = |t: f64, margin: f64| {
                let r = dot(add(o, d, t), add(o, d, t)).sqrt();
                r > rings.radii[0] - margin && r < rings.radii[1] + margin
            };
            match sphere_hit(o, d, 300.0) {
                // A planet pixel that no ring covers: lit as the bare planet's, times the
                // light the rings let through, where that varies slowly.
                Some(ts) if ring_t.is_none_or(|tr| tr > ts || !on_ring(tr, 3.0)) => {
                    let q = add(o, d, ts);
                    let n = unit(q);
                    let l = unit(add(rings.light, q, -1.0));
                    let lambert = dot(n, l);
                    let a = rings.shadow_alpha(q);
                    let near = [-2.0, 2.0].map(|k| rings.shadow_alpha(add(q, [0.0, k, 0.0], 1.0)));
                    let b = sum(bare.get(x, y));
                    if lambert < 0.3 || b < 90.0 || near.iter().any(|v| (v - a).abs() > 0.03) {
                        continue;
                    }
                    let want = b * (0.1 + lambert * (1.0 - a)) / (0.1 + lambert);
                    let got = sum(ringed.get(x, y));
                    shadowed += usize::from(a > 0.3);
                    if (got - want).abs() > 4.0 + 0.03 * b {
                        bad.push(format!(
                            "planet ({x}, {y}): {got} for {want:.1} (opacity {a:.2})"
                        ));
                    }
                }
                // A ring pixel over the black background: its texel, lit where the planet
                // does not shadow it, at its opacity.
                None if ring_t.is_some_and(|tr| on_ring(tr, -3.0)) => {
                    let h = add(o, d, ring_t.unwrap());
                    let r = dot(h, h).sqrt();
                    let tex = rings.texel(r);
                    if [-1.5, 1.5]
                        .iter()
                        .any(|k| (rings.texel(r + k)[3] - tex[3]).abs() > 0.03)
                        || tex[3] < 0.3
                    {
                        continue;
                    }
                    let l = unit(add(rings.light, h, -1.0));
                    let hl = dot(h, l);
                    let in_shadow = hl < 0.0 && dot(add(h, l, -hl), add(h, l, -hl)).sqrt() < 300.0;
                    let lit = if in_shadow {
                        0.0
                    } else {
                        dot(rings.normal, l).abs()
                    };
                    let want: f64 = (0..3).map(|c| 255.0 * tex[3] * tex[c] * (0.1 + lit)).sum();
                    let got = sum(ringed.get(x, y));
                    if in_shadow {
                        dark_ring += 1;
                    } else {
                        lit_ring += 1;
                    }
                    if (got - want).abs() > 5.0 + 0.04 * want {
                        bad.push(format!(
                            "ring ({x}, {y}): {got} for {want:.1} (shadowed: {in_shadow})"
                        ));
                    }
                }
                _ => {}
            }
        }
    }
    assert!(
        shadowed > 200 && lit_ring > 2000 && dark_ring > 200,
        "{shadowed} planet pixels under the rings, {lit_ring} lit and {dark_ring} shadowed ring pixels"
    );
    assert!(
        bad.len() * 200 < shadowed + lit_ring + dark_ring,
        "{} of {} pixels off: {:?}",
        bad.len(),
        shadowed + lit_ring + dark_ring,
        &bad[..bad.len().min(20)]
    );
}

/// The rings in every format: glTF's is an annulus within its radii in the tilted
/// equatorial plane, blended, double-sided, coloured by the texture the renderer reads;
/// OBJ's material maps its colour and opacity; the `.blend`'s scene names the image.
#[test]
fn the_rings_are_an_annulus_with_their_texture_in_every_format() {
    let mut p = Params::preset("ringed").unwrap();
    p.segments = 32;
    p.validate().unwrap();
    let planet = Planet::build(&p, |_| {});
    let files = export::encode(&planet, &p, Format::All).unwrap();
    let file = |name: &str| {
        files
            .iter()
            .find(|f| f.name == name)
            .unwrap_or_else(|| panic!("{name} is written"))
            .bytes()
    };
    let (doc, buffers, images) = gltf::import_slice(file("planet.glb")).unwrap();
    let node = doc.nodes().find(|n| n.name() == Some("rings")).unwrap();
    let prim = node.mesh().unwrap().primitives().next().unwrap();
    let reader = prim.reader(|b| Some(&buffers[b.index()]));
    let t = (p.axial_tilt as f64).to_radians();
    let normal = [0.0, t.cos(), t.sin()];
    let [inner, outer] = [p.ring_inner, p.ring_outer].map(|r| r as f64 * 300.0);
    let positions: Vec<[f32; 3]> = reader.read_positions().unwrap().collect();
    assert!(positions.len() >= 256 * 2);
    let (mut at_inner, mut at_outer) = (0, 0);
    for q in &positions {
        let q = q.map(f64::from);
        let r = dot(q, q).sqrt();
        assert!(dot(q, normal).abs() < 1e-3, "{q:?} lies in the ring plane");
        assert!(
            r > inner - 1e-3 && r < outer + 1e-3,
            "{q:?} lies within the radii"
        );
        at_inner += usize::from((r - inner).abs() < 1e-3);
        at_outer += usize::from((r - outer).abs() < 1e-3);
    }
    assert!(
        at_inner >= 256 && at_outer >= 256,
        "both edges have 256 or more segments"
    );
    // u runs across the radius.
    let uv: Vec<[f32; 2]> = reader.read_tex_coords(0).unwrap().into_f32().collect();
    for (q, uv) in positions.iter().zip(&uv) {
        let r = dot(q.map(f64::from), q.map(f64::from)).sqrt();
        assert!((uv[0] as f64 - (r - inner) / (outer - inner)).abs() < 1e-4);
    }
    let m = prim.material();
    assert_eq!(m.alpha_mode(), gltf::material::AlphaMode::Blend);
    assert!(m.double_sided());
    let tex = m.pbr_metallic_roughness().base_color_texture().unwrap();
    let image = &images[tex.texture().source().index()];
    assert_eq!((image.width, image.height), (1024, 1));
    assert_eq!(image.format, gltf::image::Format::R8G8B8A8);
    let texels: Vec<u8> = little_planet::shells::rings::ring_texels(&p)
        .into_iter()
        .flatten()
        .collect();
    assert_eq!(image.pixels, texels, "the texture is the renderer's");
    // OBJ: the material maps colour and opacity, both files beside it.
    let mtl = String::from_utf8(file("rings.mtl")).unwrap();
    assert!(
        mtl.contains("map_Kd rings.png") && mtl.contains("map_d rings_opacity.png"),
        "{mtl}"
    );
    let mut png = png::Decoder::new(std::io::Cursor::new(file("rings_opacity.png")))
        .read_info()
        .unwrap();
    let mut grey = vec![0; png.output_buffer_size().unwrap()];
    let info = png.next_frame(&mut grey).unwrap();
    assert_eq!((info.width, info.height), (1024, 1));
    assert_eq!(info.color_type, png::ColorType::Grayscale);
    let alpha: Vec<u8> = texels.chunks(4).map(|t| t[3]).collect();
    assert_eq!(grey, alpha, "map_d is the texture's opacity");
    let obj = String::from_utf8(file("rings.obj")).unwrap();
    let (models, _) = tobj::load_obj_buf(&mut obj.as_bytes(), &tobj::GPU_LOAD_OPTIONS, |_| {
        tobj::load_mtl_buf(&mut mtl.as_bytes())
    })
    .unwrap();
    assert_eq!(models[0].mesh.positions.len() / 3, positions.len());
    // The Blender scene's rings take the glTF's image and cast shadows.
    let opts = export::BlendOptions {
        blender: Default::default(),
        size: (64, 64),
        samples: 1,
    };
    let scene = export::blend::scene(&p, &opts, None, false);
    let rings = scene.shells.iter().find(|s| s.name == "rings").unwrap();
    assert_eq!(rings.material.texture, Some("rings"));
    assert!(rings.casts_shadow && rings.material.double_sided);
}

#[cfg(feature = "gpu")]
/// A bare sphere (altitude 0: every pixel's point is where its ray meets radius 300, all of
/// it coast in the forest band above a sea at -5), lit from behind and to the right, its
/// night lights at full density (`night_lights` set by the caller).
const NIGHT_PLAIN: [&str; 7] = [
    "altitude=0",
    "sea_level=-5",
    "water=off",
    "clouds=off",
    "atmosphere=off",
    "sun_azimuth=120",
    "night_light_density=1",
];

#[cfg(feature = "gpu")]
/// `command`'s arguments `first`, then `NIGHT_PLAIN` with the night lights at `lights` as
/// `--set`s, 192 pixels square at 128 segments; the render or export into `dir`.
fn night_run(dir: &std::path::Path, first: &[&str], lights: &str) {
    let lights = format!("night_lights={lights}");
    let mut args = first.to_vec();
    for a in NIGHT_PLAIN.iter().chain([&lights.as_str()]) {
        args.extend(["--set", a]);
    }
    args.extend(["--size", "192x192", "--segments", "128"]);
    let o = common::planet(dir, &args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[cfg(feature = "gpu")]
/// Every pixel of two 192-square pictures of `NIGHT_PLAIN` (`on` with the night lights,
/// `off` without) that the lights brighten by more than `threshold` (the sum of its
/// channels) faces away from the sun, `N . L <= 0.13` at its point of the sphere (the gate
/// ends at 0.1; the rest is the pixel's footprint), and there are many of them.
fn assert_lit_on_the_night_side_only(
    who: &str,
    on: &little_planet::render::RgbaImage,
    off: &little_planet::render::RgbaImage,
    threshold: f64,
) {
    let mut p = Params::default();
    for a in NIGHT_PLAIN {
        p.set_assignment(a).unwrap();
    }
    let light = little_planet::scene::light_position(&p).map(f64::from);
    let sum = |c: [u8; 4]| c[..3].iter().map(|&v| v as f64).sum::<f64>();
    let (mut lit, mut planet) = (Vec::new(), 0);
    let size = on.width;
    for y in 0..size {
        for x in 0..size {
            let (o, d) = camera_ray(x, y, size);
            let Some(t) = sphere_hit(o, d, 300.0) else {
                continue;
            };
            planet += 1;
            let q = add(o, d, t);
            if sum(on.get(x, y)) - sum(off.get(x, y)) > threshold {
                lit.push(dot(unit(q), unit(add(light, q, -1.0))));
            }
        }
    }
    let day = lit.iter().filter(|&&nl| nl > 0.13).count();
    eprintln!(
        "{who}: {} of {planet} planet pixels lit by the night lights, {day} on the day side",
        lit.len()
    );
    assert!(
        lit.len() > planet / 50,
        "{who}: only {} of {planet} pixels lit",
        lit.len()
    );
    assert_eq!(day, 0, "{who}: lit pixels on the day side: {lit:?}");
}

/// The night lights show on the night side only, `smoothstep(0.1, -0.1, N . L)`, in
/// `planet render`.
#[cfg(feature = "gpu")]
#[test]
fn night_lights_show_on_the_night_side_only_in_planet_render() {
    let Some(_) = common::gpu() else { return };
    let dir = common::temp_dir("worlds-night");
    let render = |name: &str, lights: &str| {
        night_run(&dir, &["render", "--out", name], lights);
        little_planet::render::RgbaImage::read_png(&dir.join(name)).unwrap()
    };
    let (on, off) = (render("on.png", "4"), render("off.png", "0"));
    assert_lit_on_the_night_side_only("planet render", &on, &off, 6.0);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[cfg(feature = "gpu")]
/// The same in Cycles: `planet export --format blend --texture` carries the lights as an
/// emissive map gated by the sun.
#[test]
fn night_lights_show_on_the_night_side_only_in_cycles() {
    let Some(blender) = common::blender() else {
        return;
    };
    let dir = common::temp_dir("worlds-night-cycles");
    let render = |name: &str, lights: &str| {
        let export = ["export", "--format", "blend", "--texture", "1024"];
        night_run(
            &dir,
            &[&export[..], &["--samples", "16", "--out", name]].concat(),
            lights,
        );
        let png = dir.join(name).join("cycles.png");
        let text = common::run_blender(
            &blender,
            Some(&dir.join(name).join("planet.blend")),
            &format!(
                "import bpy; s = bpy.context.scene; s.render.filepath = {png:?}; \
                 s.render.image_settings.file_format = 'PNG'; \
                 bpy.ops.render.render(write_still=True)"
            ),
        );
        assert!(png.is_file(), "no render:\n{text}");
        little_planet::render::RgbaImage::read_png(&png).unwrap()
    };
    let (on, off) = (render("on", "4"), render("off", "0"));
    assert_lit_on_the_night_side_only("Cycles", &on, &off, 12.0);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A bare gas giant: no clouds, air or storms, waving bands, 128 segments.
const GAS_PLAIN: [&str; 12] = [
    "--set",
    "surface=gas",
    "--set",
    "clouds=off",
    "--set",
    "atmosphere=off",
    "--set",
    "gas_storms=0",
    "--set",
    "gas_turbulence=1",
    "--segments",
    "128",
];

/// Each latitude ring of a ground's vertices (by its height), its colours in the order of
/// longitude: what a gas giant's bands are measured on.
fn rings_of(positions: &[[f32; 3]], colors: &[[f32; 3]]) -> Vec<(f64, Vec<[f32; 3]>)> {
    let mut rings: std::collections::BTreeMap<i64, Vec<(f64, [f32; 3])>> = Default::default();
    for (p, c) in positions.iter().zip(colors) {
        let r = dot(p.map(f64::from), p.map(f64::from)).sqrt();
        let y = p[1] as f64 / r;
        if y.abs() > 0.97 {
            continue; // the pole fans: a few vertices each
        }
        let lon = (p[2] as f64).atan2(p[0] as f64);
        rings
            .entry((y * 1e4).round() as i64)
            .or_default()
            .push((lon, *c));
    }
    rings
        .into_iter()
        .map(|(y, mut v)| {
            v.sort_by(|a, b| a.0.total_cmp(&b.0));
            // The seam's two copies of a vertex: keep one.
            v.dedup_by(|a, b| (a.0 - b.0).abs() < 1e-9);
            (
                (y as f64 / 1e4).asin(),
                v.into_iter().map(|(_, c)| c).collect(),
            )
        })
        .collect()
}

/// The ground's positions and colours of node `name` of the `.glb` at `path`.
fn glb_ground(path: &std::path::Path, name: &str) -> (Vec<[f32; 3]>, Vec<[f32; 3]>) {
    let (doc, buffers, _) = gltf::import(path).unwrap();
    let node = doc
        .nodes()
        .find(|n| n.name() == Some(name))
        .unwrap_or_else(|| panic!("no node {name}"));
    let prim = node.mesh().unwrap().primitives().next().unwrap();
    let r = prim.reader(|b| Some(&buffers[b.index()]));
    let positions = r.read_positions().unwrap().collect();
    let colors = r.read_colors(0).expect("COLOR_0").into_rgb_f32().collect();
    (positions, colors)
}

fn color_distance(a: [f32; 3], b: [f32; 3]) -> f64 {
    (0..3)
        .map(|i| (a[i] - b[i]) as f64 * (a[i] - b[i]) as f64)
        .sum()
}

/// A gas giant's colour varies across latitude far more than along it: the mean squared
/// colour gradient across the rings (between neighbouring rings, per radian) is many times
/// the gradient along them (between neighbours on a ring, per radian of arc).
#[test]
fn a_gas_giants_colour_varies_across_latitude_far_more_than_along_it() {
    let dir = common::temp_dir("worlds-gas");
    let mut args = vec!["export", "--format", "glb", "--out", "."];
    args.extend(GAS_PLAIN);
    let o = common::planet(&dir, &args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (positions, colors) = glb_ground(&dir.join("planet.glb"), "ground");
    assert!(
        positions
            .iter()
            .all(|p| (dot(p.map(f64::from), p.map(f64::from)).sqrt() - 300.0).abs() < 1e-3),
        "a gas giant's ground is the sphere of radius 300"
    );
    let rings = rings_of(&positions, &colors);
    let (mut across, mut along, mut pairs) = (0.0, 0.0, 0);
    for w in rings.windows(2) {
        let ((phi0, a), (phi1, b)) = (&w[0], &w[1]);
        let n = a.len();
        assert_eq!(n, b.len(), "a UV sphere's rings have one vertex count");
        let dlat = phi1 - phi0;
        let dlon = std::f64::consts::TAU / n as f64 * phi0.cos();
        for j in 0..n {
            across += color_distance(a[j], b[j]) / (dlat * dlat);
            along += color_distance(a[j], a[(j + 1) % n]) / (dlon * dlon);
            pairs += 1;
        }
    }
    let (across, along) = (across / pairs as f64, along / pairs as f64);
    eprintln!(
        "{} rings: mean squared gradient across latitude {across:.4}, along it {along:.4}",
        rings.len()
    );
    assert!(rings.len() > 100, "{} rings", rings.len());
    assert!(across > 10.0 * along, "across {across}, along {along}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// With `--animate` a gas giant's bands drift, each at its own speed: every ring of the last
/// frame is the first frame's ring turned by `theta(phi) = gas_drift DRIFT tau cos(2 bands
/// phi)` (MODEL.md), so rings at different latitudes turn by different angles.
#[test]
fn an_animated_gas_giants_bands_drift_at_their_own_speeds() {
    let dir = common::temp_dir("worlds-gas-drift");
    let mut args = vec![
        "export",
        "--format",
        "glb",
        "--animate",
        "10",
        "--fps",
        "1",
        "--out",
        ".",
    ];
    args.extend(GAS_PLAIN);
    let o = common::planet(&dir, &args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let glb = dir.join("planet.glb");
    let first = glb_ground(&glb, "ground_0001");
    let last = glb_ground(&glb, "ground_0011");
    assert_eq!(first.0, last.0, "the ground itself stays");
    let (a, b) = (rings_of(&first.0, &first.1), rings_of(&last.0, &last.1));
    let p = Params {
        surface: little_planet::Surface::Gas,
        ..Params::default()
    };
    let gas = little_planet::shells::gas::GasGiant::of(&p).unwrap();
    let tau = 40.0; // 10 s at 4 per second
    let (mut checked, mut shifts) = (0, std::collections::BTreeSet::new());
    for ((phi, ring0), (_, ring1)) in a.iter().zip(&b) {
        let n = ring0.len();
        let step = std::f64::consts::TAU / n as f64;
        let want = gas.drift_angle(*phi as f32, tau) as f64 / step;
        // The shift s that makes ring1[i] = ring0[i - s] best.
        let cost = |s: i64| -> f64 {
            (0..n)
                .map(|i| {
                    color_distance(
                        ring1[i],
                        ring0[(i as i64 - s).rem_euclid(n as i64) as usize],
                    )
                })
                .sum()
        };
        let best = (-(n as i64) / 2..n as i64 / 2)
            .min_by(|&x, &y| cost(x).total_cmp(&cost(y)))
            .unwrap();
        assert!(
            (best as f64 - want).abs() <= 1.5,
            "the ring at latitude {phi:.3} turned by {best} vertices, not {want:.2}"
        );
        checked += 1;
        shifts.insert(best);
    }
    eprintln!("{checked} rings, turned by {shifts:?} vertices");
    assert!(checked > 100 && shifts.len() > 10, "{shifts:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}
