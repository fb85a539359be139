//! The paper's planet keeps its bytes: the meshes and maps of a few exports (every format,
//! an animation, a texture bake, the ico sphere, flat normals) hashed against
//! `tests/data/export_hashes.txt`, written from 3cd3948's exports (the last landing before
//! the kernels' crate) and unchanged since. What is hashed is what a new parameter must not
//! move: the glTF's buffer (the `.bin`, the `.glb`'s BIN chunk), the OBJ and MTL files, the
//! baked PNGs and the `.usdc`'s arrays (every attribute's values and time samples, read by
//! Pixar's library: `tests/tools/usd_arrays.py`); not `planet.toml`, the glTF JSON or the
//! USD layer's customData, which carry the parameter record. `LITTLE_PLANET_BLESS=1` rewrites the file (only for a change that
//! means to move them).

use crate::common::{Tool, need, temp_dir};
use little_planet::animation::{Animation, Frames};
use little_planet::export::{self, ExportOptions, Format};
use little_planet::{Params, Planet};
use std::path::Path;

/// FNV-1a, 64 bits: stable across Rust versions and platforms, unlike std's hasher.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The `.glb`'s BIN chunk: after the 12-byte header, the JSON chunk, then BIN's own header.
fn glb_bin(glb: &[u8]) -> &[u8] {
    let json_len = u32::from_le_bytes(glb[12..16].try_into().unwrap()) as usize;
    &glb[20 + json_len + 8..]
}

/// `name hash` for each hashed file of one export of `sets` (`--set` pairs) in `format`.
fn hashes(
    case: &str,
    sets: &[&str],
    animate: Option<(f32, u32)>,
    texture: Option<u32>,
) -> Vec<String> {
    let mut params = Params::default();
    for s in sets {
        params.set_assignment(s).unwrap();
    }
    params.validate().unwrap();
    let animation = animate.map(|(s, fps)| Animation::new(s, fps, false).unwrap());
    let export_params = animation.map_or_else(|| params.clone(), |a| a.params(&params));
    let frames = animation.map(|a| Frames::new(&export_params, a, |_| {}));
    let planet = Planet::build(&export_params, |_| {});
    let opts = ExportOptions {
        frames: frames.as_ref(),
        texture,
        ..ExportOptions::default()
    };
    let files = export::encode_with(&planet, &export_params, Format::All, &opts).unwrap();
    let mut out = Vec::new();
    for f in &files {
        let bytes = f.bytes();
        let hashed = match f.name.rsplit('.').next().unwrap() {
            "glb" => glb_bin(&bytes),
            "bin" | "obj" | "mtl" | "png" => &bytes[..],
            "usdc" => {
                out.push(format!(
                    "{case} {} arrays {}",
                    f.name,
                    usd_arrays(case, &bytes)
                ));
                continue;
            }
            _ => continue,
        };
        out.push(format!("{case} {} {:016x}", f.name, fnv1a(hashed)));
    }
    out
}

/// The hash of a `.usdc`'s arrays, as `tests/tools/usd_arrays.py` reads them.
fn usd_arrays(case: &str, usdc: &[u8]) -> String {
    let python = need(Tool::UsdPython).expect("usd-core: checked by the test");
    let file = temp_dir("paper-bytes").join(format!("{case}.usdc"));
    std::fs::write(&file, usdc).unwrap();
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/tools/usd_arrays.py");
    let o = std::process::Command::new(python)
        .arg(script)
        .arg(&file)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let hashes: std::collections::BTreeMap<String, String> =
        serde_json::from_slice(&o.stdout).unwrap();
    hashes.into_values().next().unwrap()
}

#[test]
fn the_papers_meshes_and_maps_keep_their_bytes() {
    if need(Tool::UsdPython).is_none() {
        return;
    }
    let mut have = Vec::new();
    have.extend(hashes("default64", &["segments=64"], None, None));
    have.extend(hashes("anim", &["segments=32"], Some((0.5, 4)), None));
    have.extend(hashes("texture", &["segments=32"], None, Some(128)));
    have.extend(hashes("ico", &["segments=24", "sphere=ico"], None, None));
    have.extend(hashes("flat", &["segments=40", "normals=flat"], None, None));
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/export_hashes.txt");
    let text = have.join("\n") + "\n";
    if std::env::var_os("LITTLE_PLANET_BLESS").is_some() {
        std::fs::write(&path, &text).unwrap();
    }
    let want = std::fs::read_to_string(&path).unwrap();
    let want: Vec<&str> = want.lines().collect();
    assert!(want.len() >= 40, "{} hashes stored", want.len());
    for (h, w) in have.iter().zip(&want) {
        assert_eq!(
            h, w,
            "a mesh or map of the paper's planet changed its bytes"
        );
    }
    assert_eq!(have.len(), want.len(), "the same files");
}
