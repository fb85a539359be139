//! `planet maps` (src/maps): the files it writes are the planet's fields at their texels'
//! directions. The cube's faces follow OpenGL's table (written here again from the
//! specification, independently of the library), its face edges and the equirectangular
//! seam join like any two neighbouring texels, a height texel at a vertex's direction is the
//! vertex's elevation, and the clouds map is the clouds mesh's cut.

use crate::common::{maps_into, planet, temp_dir};
use little_planet::maps::{Face, cube_direction};
use little_planet::{Params, Planet, Shell};
use serde_json::Value;
use std::path::Path;

/// A PNG's size, channels and samples (16-bit ones as they are).
fn read_png(path: &Path) -> (u32, u32, usize, Vec<u16>) {
    let (info, bytes) = decode_png(path);
    let samples = match info.bit_depth {
        png::BitDepth::Sixteen => bytes
            .chunks_exact(2)
            .map(|c| u16::from_be_bytes([c[0], c[1]]))
            .collect(),
        png::BitDepth::Eight => bytes.iter().map(|&b| b as u16).collect(),
        d => panic!("unexpected bit depth {d:?}"),
    };
    (info.width, info.height, info.color_type.samples(), samples)
}

/// A PNG's frame and its bytes (16-bit samples big-endian, as the file holds them).
fn decode_png(path: &Path) -> (png::OutputInfo, Vec<u8>) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    buf.truncate(info.buffer_size());
    (info, buf)
}

/// The floats of a one-strip float TIFF, by its StripOffsets tag.
fn read_tiff(path: &Path) -> Vec<f32> {
    let b = std::fs::read(path).unwrap();
    assert_eq!(&b[..4], b"II\x2a\x00", "a little-endian TIFF");
    let u16_at = |i: usize| u16::from_le_bytes([b[i], b[i + 1]]);
    let u32_at = |i: usize| u32::from_le_bytes(b[i..i + 4].try_into().unwrap());
    let ifd = u32_at(4) as usize;
    let tag = |t: u16| {
        (0..u16_at(ifd) as usize)
            .map(|k| ifd + 2 + 12 * k)
            .find(|&e| u16_at(e) == t)
            .map(|e| u32_at(e + 8))
            .unwrap()
    };
    let (start, len) = (tag(273) as usize, tag(279) as usize);
    b[start..start + len]
        .chunks_exact(4)
        .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
        .collect()
}

/// A map file's samples as little-endian bytes (a typed array's, a numpy array's).
pub fn file_samples_le(path: &Path) -> Vec<u8> {
    if path.extension().is_some_and(|e| e == "tif") {
        return read_tiff(path)
            .iter()
            .flat_map(|v| v.to_le_bytes())
            .collect();
    }
    let (info, mut buf) = decode_png(path);
    if info.bit_depth == png::BitDepth::Sixteen {
        for c in buf.chunks_exact_mut(2) {
            c.swap(0, 1);
        }
    }
    buf
}

fn sidecar(dir: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("maps.json")).unwrap()).unwrap()
}

fn entry<'a>(side: &'a Value, file: &str) -> &'a Value {
    side["files"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["file"] == file)
        .unwrap_or_else(|| panic!("maps.json lists {file}"))
}

/// OpenGL's cube map selection (the OpenGL 4.6 specification, table 8.19): the face and the
/// texel of side `size` that direction `d` samples.
fn gl_texel(d: [f32; 3], size: u32) -> (Face, u32, u32) {
    let [x, y, z] = d.map(|c| c as f64);
    let (ax, ay, az) = (x.abs(), y.abs(), z.abs());
    let (face, sc, tc, ma) = if ax >= ay && ax >= az {
        if x > 0.0 {
            (Face::Px, -z, -y, ax)
        } else {
            (Face::Nx, z, -y, ax)
        }
    } else if ay >= az {
        if y > 0.0 {
            (Face::Py, x, z, ay)
        } else {
            (Face::Ny, x, -z, ay)
        }
    } else if z > 0.0 {
        (Face::Pz, x, -y, az)
    } else {
        (Face::Nz, -x, -y, az)
    };
    let s = (sc / ma + 1.0) / 2.0;
    let t = (tc / ma + 1.0) / 2.0;
    let at = |v: f64| ((v * size as f64).floor() as u32).min(size - 1);
    (face, at(s), at(t))
}

/// The cube's texel centres are OpenGL's: each direction samples its own texel.
#[test]
fn each_cube_texel_is_the_one_opengl_samples_at_its_direction() {
    let size = 24;
    for face in Face::ALL {
        for y in 0..size {
            for x in 0..size {
                let (d, _) = cube_direction(face, x, y, size);
                assert_eq!(gl_texel(d, size), (face, x, y), "{face:?} ({x}, {y})");
            }
        }
    }
}

/// The sample at `(face, x, y)` of a cube of `maps` (face name to samples), `channels` each.
fn cube_at(maps: &[(Face, Vec<u16>)], channels: usize, size: u32, t: (Face, u32, u32)) -> Vec<f64> {
    let samples = &maps.iter().find(|(f, _)| *f == t.0).unwrap().1;
    let i = (t.2 * size + t.1) as usize * channels;
    samples[i..i + channels].iter().map(|&v| v as f64).collect()
}

fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(a, b)| (a - b).abs()).sum()
}

/// Across each of the cube's 12 edges, a texel and the neighbour the direction finds on the
/// next face differ as two neighbours inside a face do; a face turned or flipped would put
/// far apart points side by side. The same holds across the equirectangular seam.
#[test]
fn the_cube_faces_edges_and_the_seam_join_like_neighbours() {
    let size = 128u32;
    let dir = maps_into(
        "maps-cube",
        &[
            "--layout",
            "cube",
            "--size",
            "128",
            "--layers",
            "height,albedo",
        ],
    );
    for layer in ["height", "albedo"] {
        let mut maps = Vec::new();
        let mut channels = 0;
        for face in Face::ALL {
            let (w, h, c, s) = read_png(&dir.join(format!("{layer}_{}.png", face.name())));
            assert_eq!((w, h), (size, size));
            channels = c;
            maps.push((face, s));
        }
        let (mut across, mut inside, mut n) = (0.0, 0.0, 0);
        for face in Face::ALL {
            for k in 0..size {
                // The four edges of the face, each texel with its inward neighbour.
                for (edge, inner) in [
                    ((k, 0), (k, 1)),
                    ((k, size - 1), (k, size - 2)),
                    ((0, k), (1, k)),
                    ((size - 1, k), (size - 2, k)),
                ] {
                    let (d, _) = cube_direction(face, edge.0, edge.1, size);
                    let (di, _) = cube_direction(face, inner.0, inner.1, size);
                    // One texel further out than the edge, past the face.
                    let out: [f32; 3] = std::array::from_fn(|a| 2.0 * d[a] - di[a]);
                    let next = gl_texel(out, size);
                    assert_ne!(next.0, face, "the step leaves the face");
                    let here = cube_at(&maps, channels, size, (face, edge.0, edge.1));
                    across += distance(&here, &cube_at(&maps, channels, size, next));
                    inside += distance(
                        &here,
                        &cube_at(&maps, channels, size, (face, inner.0, inner.1)),
                    );
                    n += 1;
                }
            }
        }
        let (across, inside) = (across / n as f64, inside / n as f64);
        println!("{layer}: across the edges {across:.2}, inside {inside:.2} a texel on average");
        assert!(
            across < 1.5 * inside + 1.0,
            "{layer}: the faces' edges join badly ({across:.2} across, {inside:.2} inside)"
        );
    }

    let dir = maps_into("maps-seam", &["--size", "256", "--layers", "height,albedo"]);
    for layer in ["height", "albedo"] {
        let (w, h, c, s) = read_png(&dir.join(format!("{layer}.png")));
        assert_eq!((w, h), (256, 128));
        let at = |x: u32, y: u32| -> Vec<f64> {
            let i = (y * w + x) as usize * c;
            s[i..i + c].iter().map(|&v| v as f64).collect()
        };
        let (mut seam, mut inside) = (0.0, 0.0);
        for y in 0..h {
            seam += distance(&at(w - 1, y), &at(0, y));
            inside += distance(&at(0, y), &at(1, y)) + distance(&at(w - 2, y), &at(w - 1, y));
        }
        let (seam, inside) = (seam / h as f64, inside / (2 * h) as f64);
        println!("{layer}: across the seam {seam:.2}, inside {inside:.2}");
        assert!(
            seam < 1.5 * inside + 1.0,
            "{layer}: the seam shows ({seam:.2} against {inside:.2})"
        );
    }
}

/// The planet of these tests: the UV sphere of 256 segments, so that the texels of a map
/// 128 wide are at the directions of its vertices of odd column and of row 2 modulo 4.
fn shared_params() -> Params {
    let p = Params {
        segments: 256,
        ..Params::default()
    };
    p.validate().unwrap();
    p
}

/// The vertices of `mesh` (a UV sphere of `segments`) at texel directions of a map of
/// `segments / 2`: `(vertex, x, y)`.
fn shared_vertices(mesh: &little_planet::Mesh, segments: u32) -> Vec<(usize, u32, u32)> {
    let uv = mesh.texcoords.as_ref().unwrap();
    let n = segments as f32;
    uv.iter()
        .enumerate()
        .filter_map(|(i, c)| {
            let (col, row) = ((c[0] * n).round() as u32, ((1.0 - c[1]) * n).round() as u32);
            (col % 2 == 1 && row % 4 == 2 && col < segments).then_some((
                i,
                (col - 1) / 2,
                (row - 2) / 4,
            ))
        })
        .collect()
}

/// A height texel at a vertex's direction decodes to the vertex's elevation `|p| - 300`
/// within one 16-bit step, and the float TIFF holds it exactly; every 16-bit texel is
/// within half a step of the float one (the encoding's round trip).
#[test]
fn height_texels_are_the_vertex_elevations() {
    let params = shared_params();
    let planet = Planet::build(&params, |_| {});
    let ground = &planet[Shell::Ground];
    let dir16 = maps_into(
        "maps-height16",
        &["--segments", "256", "--size", "128", "--layers", "height"],
    );
    let dir32 = maps_into(
        "maps-height32",
        &[
            "--segments",
            "256",
            "--size",
            "128",
            "--layers",
            "height",
            "--float32",
        ],
    );
    let (w, h, _, samples) = read_png(&dir16.join("height.png"));
    assert_eq!((w, h), (128, 64));
    let floats = read_tiff(&dir32.join("height.tif"));
    assert_eq!(floats.len(), 128 * 64);
    let side = sidecar(&dir16);
    let e = entry(&side, "height.png");
    assert_eq!(e["bits"], 16);
    let (scale, offset) = (e["scale"].as_f64().unwrap(), e["offset"].as_f64().unwrap());
    let step = scale / 65535.0;
    let decode = |v: u16| offset + scale * v as f64 / 65535.0;
    let shared = shared_vertices(ground, params.segments);
    assert_eq!(shared.len(), 128 * 64, "every texel has its vertex");
    for &(i, x, y) in &shared {
        let p = ground.positions[i].map(|c| c as f64);
        let elevation = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt() - 300.0;
        let k = (y * w + x) as usize;
        assert_eq!(
            floats[k], elevation as f32,
            "the float texel ({x}, {y}) is the vertex's"
        );
        assert!(
            (decode(samples[k]) - elevation).abs() <= step,
            "texel ({x}, {y}): {} against the vertex's {elevation}",
            decode(samples[k])
        );
    }
    let worst = samples
        .iter()
        .zip(&floats)
        .map(|(&v, &f)| (decode(v) - f as f64).abs())
        .fold(0.0, f64::max);
    println!("16-bit round trip: at most {worst:.2e} off, a step is {step:.2e}");
    assert!(
        worst <= step / 2.0 + 1e-5,
        "{worst} off, more than half of {step}"
    );
    // The range is the map's own: its extremes are texels.
    assert_eq!(samples.iter().min(), Some(&0));
    assert_eq!(samples.iter().max(), Some(&65535));
}

/// The clouds map holds 128 or more exactly where the clouds mesh keeps the vertex of the
/// same direction (where `f >= cloud_limit`), with a loop's cross-fade too.
#[test]
fn the_clouds_map_is_the_clouds_meshs_cut() {
    for extra in [
        &[][..],
        &["--set", "loop_period=3", "--set", "time=1.2"][..],
    ] {
        let mut params = shared_params();
        for pair in extra.chunks(2) {
            let (k, v) = pair[1].split_once('=').unwrap();
            params.set(k, v).unwrap();
        }
        params.validate().unwrap();
        let planet = Planet::build(&params, |_| {});
        let clouds = &planet[Shell::Clouds];
        let mut args = vec!["--segments", "256", "--size", "128", "--layers", "clouds"];
        args.extend_from_slice(extra);
        let dir = maps_into("maps-clouds", &args);
        let (w, _, _, cover) = read_png(&dir.join("clouds.png"));
        // The mesh's vertices at grid directions: a vertex of the UV sphere that the cut kept.
        let n = params.segments as f64;
        let mut kept = std::collections::HashSet::new();
        for p in &clouds.positions {
            let d = glam::Vec3::from(*p).normalize().as_dvec3();
            let u = d.z.atan2(-d.x).rem_euclid(std::f64::consts::TAU) / std::f64::consts::TAU;
            let row = d.y.clamp(-1.0, 1.0).acos() / std::f64::consts::PI * n;
            let col = u * n;
            if (col - col.round()).abs() < 1e-3 && (row - row.round()).abs() < 1e-3 {
                kept.insert((col.round() as u32 % params.segments, row.round() as u32));
            }
        }
        let (mut both, mut differ) = (0, 0);
        for y in 0..64u32 {
            for x in 0..w {
                let in_mesh = kept.contains(&(2 * x + 1, 4 * y + 2));
                let in_map = cover[(y * w + x) as usize] >= 128;
                both += usize::from(in_mesh && in_map);
                differ += usize::from(in_mesh != in_map);
            }
        }
        println!("clouds {extra:?}: {both} texels covered in both, {differ} differ");
        assert!(both > 500, "the clouds cover some of the map: {both}");
        assert_eq!(differ, 0, "the map's coverage is the cut's");
    }
}

/// Every layer of a planet with everything on is listed in maps.json with its file, size
/// and bits, and the files are what it says.
#[test]
fn maps_json_lists_every_file_as_it_is() {
    let dir = maps_into(
        "maps-all",
        &[
            "--preset",
            "night",
            "--size",
            "64",
            "--animate",
            "0.5",
            "--fps",
            "4",
        ],
    );
    let side = sidecar(&dir);
    let files = side["files"].as_array().unwrap();
    let names: Vec<&str> = files.iter().map(|f| f["file"].as_str().unwrap()).collect();
    for want in [
        "height.png",
        "albedo.png",
        "normal.png",
        "normal_tangent.png",
        "roughness.png",
        "water.png",
        "depth.png",
        "emission.png",
        "biome.png",
        "clouds_0001.png",
        "clouds_0003.png",
    ] {
        assert!(names.contains(&want), "{want} in {names:?}");
    }
    for f in files {
        let (w, h, c, _) = read_png(&dir.join(f["file"].as_str().unwrap()));
        assert_eq!(
            (w as u64, h as u64, c as u64),
            (
                f["width"].as_u64().unwrap(),
                f["height"].as_u64().unwrap(),
                f["channels"].as_u64().unwrap()
            ),
            "{f}"
        );
    }
    let toml = std::fs::read_to_string(dir.join("planet.toml")).unwrap();
    assert_eq!(side["params"].as_str().unwrap(), toml);
    assert!(
        side["biomes"]
            .as_array()
            .unwrap()
            .iter()
            .any(|b| b["name"] == "forest")
    );
}

/// A layer the planet has not is refused with exit status 2, naming why, and writes nothing.
#[test]
fn a_layer_the_planet_has_not_is_refused() {
    let dir = temp_dir("maps-refused");
    for (args, says) in [
        (&["--layers", "emission"][..], "a planet with night lights"),
        (
            &["--layout", "cube", "--layers", "normal_tangent"][..],
            "use --layout equirect",
        ),
        (&["--size", "1001"][..], "an even width"),
        (&["--layers", "heights"][..], "possible values"),
    ] {
        let mut all = vec!["maps", "--out", "x"];
        all.extend_from_slice(args);
        let out = planet(&dir, &all);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(!dir.join("x").join("maps.json").exists());
    }
}
