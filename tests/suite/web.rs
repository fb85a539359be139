//! The web's glTF viewers, where the original lived: three.js's own `GLTFLoader` renders
//! the `.glb` in headless Chromium (software WebGL), the file's camera and light, no
//! environment (`tests/tools/three_render.html`), and the picture is compared with
//! `planet render` by the Blender tests' measure (`measure::difference`). With
//! `--light viewer` it must match; with the default (`blender`, pi x 683 lux) it is blown
//! out, as README.md says. Chromium and three.js fall under the tools' policy.

#![cfg(feature = "gpu")]

use crate::common::{self, Tool, need};
use crate::measure::{difference, ours};
use little_planet::Params;
use little_planet::render::RgbaImage;
use std::io::{BufRead, BufReader, Write};
use std::net::TcpListener;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Serves `GET /node_modules/...` and `/page.html` from `tests/tools`, and `/planet.glb`
/// from `dir`, on a free local port, until the test ends. Its address.
fn serve(dir: PathBuf) -> String {
    let listener = TcpListener::bind("127.0.0.1:0").unwrap();
    let addr = listener.local_addr().unwrap();
    let tools = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/tools");
    std::thread::spawn(move || {
        for stream in listener.incoming() {
            let Ok(mut stream) = stream else { continue };
            let mut line = String::new();
            if BufReader::new(&stream).read_line(&mut line).is_err() {
                continue;
            }
            let path = line.split_whitespace().nth(1).unwrap_or("/");
            let path = path.split('?').next().unwrap_or(path);
            let file = match path {
                "/page.html" => Some(tools.join("three_render.html")),
                "/cube.html" => Some(tools.join("three_cube.html")),
                "/planet.glb" => Some(dir.join("planet.glb")),
                p if p.starts_with("/maps/") && !p.contains("..") => Some(dir.join(&p[6..])),
                p if p.starts_with("/node_modules/") && !p.contains("..") => {
                    Some(tools.join(&p[1..]))
                }
                _ => None,
            };
            let body = file.and_then(|f| std::fs::read(&f).ok().map(|b| (f, b)));
            let _ = match body {
                Some((f, b)) => {
                    let kind = match f.extension().and_then(|e| e.to_str()) {
                        Some("js") => "text/javascript",
                        Some("html") => "text/html",
                        _ => "application/octet-stream",
                    };
                    write!(
                        stream,
                        "HTTP/1.1 200 OK\r\nContent-Type: {kind}\r\nContent-Length: {}\r\n\
                         Connection: close\r\n\r\n",
                        b.len()
                    )
                    .and_then(|_| stream.write_all(&b))
                }
                None => write!(
                    stream,
                    "HTTP/1.1 404 Not Found\r\nContent-Length: 0\r\n\r\n"
                ),
            };
        }
    });
    format!("http://{addr}")
}

/// three.js's picture of `dir/planet.glb`, `side` square.
fn three(chromium: &Path, dir: &Path, side: u32) -> RgbaImage {
    let url = serve(dir.to_path_buf());
    let png = dir.join("three.png");
    let out = Command::new(chromium)
        .args([
            "--headless=new",
            "--no-sandbox",
            "--use-angle=swiftshader",
            "--enable-unsafe-swiftshader",
            "--hide-scrollbars",
            "--virtual-time-budget=20000",
        ])
        .arg(format!("--window-size={side},{side}"))
        .arg(format!("--screenshot={}", png.display()))
        .arg(format!("{url}/page.html?glb={url}/planet.glb&side={side}"))
        .output()
        .unwrap();
    assert!(
        png.is_file(),
        "no screenshot: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    RgbaImage::read_png(&png).unwrap()
}

#[test]
fn three_js_renders_the_viewer_light_as_planet_render_does() {
    let Some(chromium) = need(Tool::Chromium) else {
        return;
    };
    let Some(_) = need(Tool::ThreeJs) else {
        return;
    };
    let Some(gpu) = common::gpu() else { return };
    let side = 256;
    let params = Params::default();
    let reference = ours(gpu, &params, side);
    let viewer = common::export_into("web-viewer", &["--light", "viewer"]);
    let (all, inner, ring) = difference(&three(&chromium, &viewer, side), &reference, &params);
    eprintln!(
        "three.js, --light viewer, against planet render: disc {all:.4}, inner {inner:.4}, ring {ring:.4}"
    );
    let blender = common::export_into("web-blender", &[]);
    let (bright, _, _) = difference(&three(&chromium, &blender, side), &reference, &params);
    eprintln!("three.js, the default light, against planet render: disc {bright:.4}");
    assert!(
        all < 0.08,
        "--light viewer: disc {all}, inner {inner}, ring {ring}"
    );
    assert!(
        bright > 0.25,
        "the default light is blown out in three.js: disc {bright}"
    );
}

/// The cube map of `planet maps --layout cube` as a real reader assembles it: three.js's
/// `CubeTextureLoader` loads the six faces, and WebGL's cube sampling at the direction of
/// each of 96 texels' centres (the library's `cube_direction`) returns that texel's colour,
/// so the faces' order and orientation are OpenGL's, as maps.json says.
#[test]
fn three_js_samples_the_cube_maps_texels_at_their_directions() {
    let Some(chromium) = need(Tool::Chromium) else {
        return;
    };
    let Some(_) = need(Tool::ThreeJs) else {
        return;
    };
    use little_planet::maps::{Face, cube_direction};
    let size = 32u32;
    let dir = common::maps_into(
        "web-cube",
        &["--layout", "cube", "--size", "32", "--layers", "albedo"],
    );
    // 16 texels a face, spread over it, edges and corners included.
    let mut texels = Vec::new();
    for face in Face::ALL {
        for (i, j) in [
            (0, 0),
            (31, 0),
            (0, 31),
            (31, 31),
            (5, 9),
            (26, 3),
            (17, 17),
            (2, 22),
        ]
        .into_iter()
        .chain((0..8).map(|k| (4 * k + 1, (7 * k + 3) % 32)))
        {
            texels.push((face, i, j));
        }
    }
    let dirs: Vec<[f32; 3]> = texels
        .iter()
        .map(|&(f, x, y)| cube_direction(f, x, y, size).0)
        .collect();
    std::fs::write(dir.join("dirs.json"), serde_json::to_string(&dirs).unwrap()).unwrap();
    let url = serve(dir.clone());
    let o = Command::new(&chromium)
        .args([
            "--headless=new",
            "--no-sandbox",
            "--use-angle=swiftshader",
            "--enable-unsafe-swiftshader",
            "--virtual-time-budget=20000",
            "--dump-dom",
        ])
        .arg(format!("{url}/cube.html"))
        .output()
        .unwrap();
    let dom = String::from_utf8_lossy(&o.stdout);
    let text = dom
        .split("<pre id=\"out\">")
        .nth(1)
        .and_then(|t| t.split("</pre>").next())
        .unwrap_or_default();
    let read: Vec<u8> = serde_json::from_str(text).unwrap_or_else(|e| {
        panic!(
            "the page's texels ({e}): {text}\n{}",
            String::from_utf8_lossy(&o.stderr)
        )
    });
    assert_eq!(read.len(), 4 * texels.len());
    let mut faces = std::collections::HashMap::new();
    for face in Face::ALL {
        let img = RgbaImage::read_png(&dir.join(format!("albedo_{}.png", face.name()))).unwrap();
        faces.insert(face, img);
    }
    let mut wrong = Vec::new();
    for (k, &(f, x, y)) in texels.iter().enumerate() {
        let want = &faces[&f].get(x, y)[..3];
        let got = &read[4 * k..4 * k + 3];
        if want
            .iter()
            .zip(got)
            .any(|(a, b)| (*a as i32 - *b as i32).abs() > 1)
        {
            wrong.push(format!("{f:?} ({x}, {y}): {got:?} for {want:?}"));
        }
    }
    assert!(wrong.is_empty(), "three.js read other texels: {wrong:?}");
}
