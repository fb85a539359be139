//! The viewer in the browser (out/web, built by src/web/build.sh) as a user opens it: in
//! headless Chromium with software WebGL2, driven by playwright-core
//! (tests/tools/web_viewer.mjs). The page draws the planet as `planet render` does (the
//! three.js test's measure), a link shows its planet and is rewritten to what is shown,
//! the wireframe key changes the picture, every download is `planet export`'s bytes, and
//! a value the link's table refuses shows the table's message on the page, with no
//! console error, while the page goes on drawing.

#![cfg(feature = "gpu")]

use crate::common::{self, Tool, need, temp_dir};
use crate::measure::{difference, ours};
use little_planet::Params;
use little_planet::render::RgbaImage;
use std::path::Path;
use std::process::Command;

/// The page's cases: name, link, the downloads to make.
const CASES: [(&str, &str, &[&str]); 4] = [
    (
        "default",
        "play=off",
        &["glb", "glb:viewer", "usd", "obj", "maps:equirect"],
    ),
    (
        "other",
        "seed=7&sea_level=10&cloud_color=%23ddccbb&normals=average&play=off",
        &["glb", "usd", "maps:cube"],
    ),
    ("refused", "seed=7&sea_level=1e9&play=off", &[]),
    ("playing", "", &[]),
];

/// The `--set` arguments of a link's table keys.
fn sets(link: &str) -> Vec<String> {
    link.split('&')
        .filter(|kv| !kv.starts_with("play=") && !kv.starts_with("shading="))
        .map(|kv| kv.replace("%23", "#"))
        .collect()
}

fn params_of(link: &str) -> Params {
    let mut p = Params::default();
    for kv in sets(link) {
        p.set_assignment(&kv).unwrap();
    }
    p
}

/// `planet export` of `link`'s parameters as `format` (`glb:viewer`: with that light), or
/// `planet maps` at 64 (`maps:cube`: in that layout), as the page's download asks.
fn cli_export(name: &str, link: &str, format: &str) -> std::path::PathBuf {
    if let Some(layout) = format.strip_prefix("maps:") {
        let sets = sets(link);
        let mut args = vec!["--layout", layout, "--size", "64"];
        for kv in &sets {
            args.extend(["--set", kv]);
        }
        return common::maps_into(&format!("web-viewer-cli-{name}-maps-{layout}"), &args);
    }
    let (format, light) = format.split_once(':').unwrap_or((format, "blender"));
    let mut args = vec![
        "--format".to_string(),
        format.into(),
        "--light".into(),
        light.into(),
    ];
    for kv in sets(link) {
        args.extend(["--set".into(), kv]);
    }
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    common::export_into(&format!("web-viewer-cli-{name}-{format}-{light}"), &args)
}

/// The files of a zip of stored entries (the page's maps download), by its central
/// directory.
fn unzip(z: &[u8]) -> Vec<(String, Vec<u8>)> {
    let u16_at = |i: usize| u16::from_le_bytes([z[i], z[i + 1]]) as usize;
    let u32_at = |i: usize| u32::from_le_bytes(z[i..i + 4].try_into().unwrap()) as usize;
    let end = z.len() - 22;
    assert_eq!(u32_at(end), 0x0605_4b50, "a zip's end record");
    let mut at = u32_at(end + 16);
    (0..u16_at(end + 10))
        .map(|_| {
            assert_eq!(u32_at(at), 0x0201_4b50, "a central directory entry");
            assert_eq!(u16_at(at + 10), 0, "stored");
            let (size, n) = (u32_at(at + 24), u16_at(at + 28));
            let name = String::from_utf8(z[at + 46..at + 46 + n].to_vec()).unwrap();
            let local = u32_at(at + 42);
            let data = local + 30 + u16_at(local + 26) + u16_at(local + 28);
            let bytes = z[data..data + size].to_vec();
            assert_eq!(
                u32_at(at + 16) as u32,
                crc32fast::hash(&bytes),
                "{name}'s CRC"
            );
            at += 46 + n + u16_at(at + 30) + u16_at(at + 32);
            (name, bytes)
        })
        .collect()
}

fn changed_pixels(a: &RgbaImage, b: &RgbaImage) -> usize {
    (0..a.width)
        .flat_map(|x| (0..a.height).map(move |y| (x, y)))
        .filter(|&(x, y)| {
            let (p, q) = (a.get(x, y), b.get(x, y));
            (0..3).any(|k| (p[k] as i32 - q[k] as i32).abs() > 8)
        })
        .count()
}

#[test]
fn the_page_draws_links_and_downloads_as_the_cli_does() {
    let (Some(_), Some(_), Some(site)) = (
        need(Tool::Chromium),
        need(Tool::Playwright),
        need(Tool::WebSite),
    ) else {
        return;
    };
    let Some(gpu) = common::gpu() else { return };
    let dir = temp_dir("web-viewer");
    let mut cases: Vec<_> = CASES
        .iter()
        .map(|(name, link, formats)| {
            serde_json::json!({ "name": name, "link": link, "formats": formats })
        })
        .collect();
    cases.push(serde_json::json!({ "name": "three", "page": "three_module.html?side=320" }));
    let out = Command::new("node")
        .arg(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/tools/web_viewer.mjs"))
        .arg(&site)
        .arg(&dir)
        .arg(serde_json::Value::from(cases).to_string())
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "web_viewer.mjs: {text}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let results: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(results.len(), CASES.len() + 1, "{text}");
    three_page_draws_the_modules_planet(&dir, &results[CASES.len()]);
    for ((name, link, formats), r) in CASES.iter().zip(&results) {
        eprintln!("{name}: {r}");
        assert_eq!(r["errors"], serde_json::json!([]), "{name}: console errors");
        assert_eq!(r["alive"], true, "{name}: the page stopped drawing");
        if *name == "playing" {
            // Water and clouds built in the page every frame: the picture moves.
            let (a, b) = (
                RgbaImage::read_png(&dir.join("playing.png")).unwrap(),
                RgbaImage::read_png(&dir.join("playing-later.png")).unwrap(),
            );
            let moved = changed_pixels(&a, &b);
            assert!(moved > 500, "playing: {moved} pixels changed");
            assert!(r["updateMs"].as_f64().unwrap() > 0.0, "{r}");
            continue;
        }
        let params = params_of(if *name == "refused" { "seed=7" } else { link });
        // The picture: planet render's, by the three.js test's measure.
        let img = RgbaImage::read_png(&dir.join(format!("{name}.png"))).unwrap();
        assert_eq!(img.width, img.height, "{name}: the view is square");
        let (all, inner, ring) = difference(&img, &ours(gpu, &params, img.width), &params);
        eprintln!("{name}: against planet render: disc {all:.4}, inner {inner:.4}, ring {ring:.4}");
        assert!(all < 0.08, "{name}: disc {all}, inner {inner}, ring {ring}");
        // Each download is the command line's file, byte for byte.
        for format in *formats {
            let cli = cli_export(name, link, format);
            let mut want: Vec<String> = std::fs::read_dir(&cli)
                .unwrap()
                .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect();
            want.sort();
            let got: Vec<String> = r["downloads"][format]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_str().unwrap().to_string())
                .collect();
            let sub = dir.join(name).join(format.replace(':', "-"));
            if format.starts_with("maps:") {
                // One zip of the files `planet maps` writes, each byte for byte.
                assert_eq!(got, ["planet-maps.zip"], "{name} {format}: {r}");
                let zip = std::fs::read(sub.join("planet-maps.zip")).unwrap();
                let entries = unzip(&zip);
                let names: Vec<&str> = entries.iter().map(|(n, _)| n.as_str()).collect();
                let mut sorted = names.clone();
                sorted.sort();
                assert_eq!(sorted, want, "{name} {format}: the zip's files");
                for (file, bytes) in &entries {
                    assert!(
                        *bytes == std::fs::read(cli.join(file)).unwrap(),
                        "{name} {format}: {file} differs from planet maps'"
                    );
                }
                continue;
            }
            assert_eq!(got, want, "{name} {format}: the files");
            for file in &want {
                let (a, b) = (
                    std::fs::read(sub.join(file)).unwrap(),
                    std::fs::read(cli.join(file)).unwrap(),
                );
                assert!(
                    a == b,
                    "{name} {format}: {file} differs from planet export's"
                );
            }
        }
    }
    // The link the page keeps is what it shows: the refused value dropped, with the
    // table's message on the page.
    let refused = &results[2];
    let mut p = Params::default();
    let want = p.set_assignment("sea_level=1e9").and_then(|_| p.validate());
    let want = want.unwrap_err().to_string();
    assert_eq!(refused["status"], want.as_str());
    assert_eq!(refused["hash"], "#seed=7&play=off");
    if !refused["lost"].is_null() {
        assert!(
            refused["lost"]
                .as_str()
                .unwrap()
                .starts_with("the GPU context was lost"),
            "{refused}"
        );
    }
    let parts = |h: &str| {
        let mut v: Vec<String> = h
            .trim_start_matches('#')
            .split('&')
            .map(String::from)
            .collect();
        v.sort();
        v
    };
    assert_eq!(
        parts(results[1]["hash"].as_str().unwrap()),
        parts(CASES[1].1)
    );
    // The wireframe key changes the picture; a new seed is rebuilt and drawn.
    let (plain, wire) = (
        RgbaImage::read_png(&dir.join("default.png")).unwrap(),
        RgbaImage::read_png(&dir.join("default-wire.png")).unwrap(),
    );
    let moved = changed_pixels(&plain, &wire);
    assert!(moved > 500, "the wireframe changed {moved} pixels");
    assert_eq!(results[0]["editHash"], "#seed=8&play=off");
    assert!(
        results[0]["editMs"].as_f64().unwrap() > 0.0,
        "{}",
        results[0]
    );
    // A planet.toml from the file picker: its planet, in the link, and said so.
    let loaded = &results[1]["loaded"];
    assert_eq!(
        parts(loaded["hash"].as_str().unwrap()),
        parts("seed=11&sea_level=5&play=off")
    );
    assert_eq!(loaded["status"], "loaded planet.toml");
    eprintln!(
        "the page: first planet {} ms, an edit (new seed) {:.0} ms, water and clouds {} ms, \
         the ground {} ms; screenshot {}",
        results[0]["firstMs"],
        results[0]["editMs"].as_f64().unwrap_or(f64::NAN),
        results[3]["updateMs"],
        results[0]["groundMs"],
        dir.join("default-page.png").display()
    );
}

/// The three.js page (tests/tools/three_module.html) drew the module's ground and water
/// where the planet is: lit inside its projected disc, black well outside it.
fn three_page_draws_the_modules_planet(dir: &Path, r: &serde_json::Value) {
    use little_planet::render::figures::{atmosphere_radius, projected_disc};
    eprintln!("three.js page: {r}");
    assert_eq!(r["title"], "rendered", "{r}");
    assert_eq!(r["errors"], serde_json::json!([]), "{r}");
    let img = RgbaImage::read_png(&dir.join("three.png")).unwrap();
    let disc = projected_disc(
        &little_planet::scene::OrbitCamera::default(),
        atmosphere_radius(0.0),
        img.width,
        img.height,
    );
    let (mut inside, mut lit, mut outside, mut stray) = (0, 0, 0, 0);
    for y in 0..img.height {
        for x in 0..img.width {
            let d = ((x as f32 - disc.cx).powi(2) + (y as f32 - disc.cy).powi(2)).sqrt();
            let bright = img.get(x, y).iter().take(3).any(|&c| c > 8);
            if d < 0.9 * disc.r {
                inside += 1;
                lit += bright as usize;
            } else if d > 1.15 * disc.r {
                outside += 1;
                stray += bright as usize;
            }
        }
    }
    let (lit, stray) = (lit as f64 / inside as f64, stray as f64 / outside as f64);
    assert!(
        lit > 0.98 && stray < 0.01,
        "lit {lit:.3} inside, {stray:.3} outside"
    );
}
