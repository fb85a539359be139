//! Random planets through every reader: a seeded generator draws parameter sets over the
//! whole table (each number uniform in its range, a bound one time in five, every keyword
//! and the smallest spheres, an animation one time in three, baked maps where they apply),
//! exports each with `--format all`, and every file must pass the tool users read it with:
//! the Khronos glTF-Validator and Pixar's validators with no error, `tobj` with the mesh's
//! counts and positions, and the gltf crate with the positions bit for bit. A failure prints
//! the planet as a `planet export` command.
//!
//! CI runs [`PLANETS`] planets. By hand, many more:
//! `LITTLE_PLANET_PLANETS=3000 cargo test --release --test suite random_planets -- --ignored`
//! (`LITTLE_PLANET_PLANET_SEED` draws another series).

use crate::common::{Tool, need, temp_dir};
use little_planet::animation::{Animation, Frames};
use little_planet::params::{ParamKind, Params};
use little_planet::{Mesh, Planet, Shell};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The planets of every CI run.
const PLANETS: usize = 36;
/// Planets exported before their files go through the validators together.
const BATCH: usize = 40;

/// SplitMix64: a small generator whose series is the same on every machine.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in 0..1.
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len() as u64) as usize]
    }
}

/// One random planet: its `planet export` options after `--format all`.
#[derive(Clone, Debug)]
struct Case {
    args: Vec<String>,
    animation: Option<Animation>,
}

impl Case {
    fn command(&self) -> String {
        format!("planet export --format all {}", self.args.join(" "))
    }
}

/// Draws one planet: every parameter of the table, with the segments kept small.
fn draw(rng: &mut Rng, index: usize) -> Case {
    let mut p = Params::default();
    let mut args = Vec::new();
    for spec in Params::specs() {
        let value = match (spec.kind, spec.range) {
            _ if spec.key == "segments" => {
                // The smallest spheres most, up to a few dozen segments.
                let most = if rng.below(2) == 0 { 6 } else { 30 };
                (3 + rng.below(most)).to_string()
            }
            _ if spec.key == "ring_outer" => {
                // More than ring_inner, as validation asks: within the range above it (with
                // ring_inner drawn at most 4.9, set again after it, the later winning).
                let inner = p.ring_inner.min(4.9);
                p.set("ring_inner", &inner.to_string()).unwrap();
                args.extend(["--set".to_string(), format!("ring_inner={inner}")]);
                let hi = spec.range.unwrap().1 as f32;
                (inner + 0.01 + (hi - inner - 0.01) * rng.unit() as f32).to_string()
            }
            (ParamKind::Keyword(names), _) => rng.pick(names).to_string(),
            (ParamKind::Color, _) => format!("#{:06x}", rng.below(1 << 24)),
            (kind, Some((lo, hi))) => {
                let v = match rng.below(10) {
                    0 => lo,
                    1 => hi,
                    _ => lo + (hi - lo) * rng.unit(),
                };
                match kind {
                    ParamKind::Integer => (v.round() as u32).to_string(),
                    _ => (v as f32).to_string(),
                }
            }
            (_, None) => continue,
        };
        p.set(spec.key, &value).unwrap();
        args.extend(["--set".to_string(), format!("{}={value}", spec.key)]);
    }
    p.validate()
        .unwrap_or_else(|e| panic!("the generator drew outside the table: {e}"));
    let animation = (index % 3 == 2).then(|| {
        let fps = *rng.pick(&[1u32, 4, 8, 24]);
        let frames = 1 + rng.below(3) as u32;
        let looped = rng.below(2) == 0;
        let seconds = frames as f32 / fps as f32;
        args.extend(["--animate".into(), seconds.to_string(), "--fps".into()]);
        args.push(fps.to_string());
        if looped {
            args.push("--loop".into());
        }
        Animation::new(seconds, fps, looped).unwrap()
    });
    // Baked maps need a UV sphere with smooth normals (`--texture`'s rule).
    let smooth = p.normals != little_planet::params::NormalMethod::Flat;
    if p.sphere == little_planet::params::SphereKind::Uv && smooth && rng.below(4) == 0 {
        args.extend([
            "--texture".into(),
            rng.pick(&["16", "32", "64"]).to_string(),
        ]);
    }
    if rng.below(2) == 0 {
        args.extend(["--light".into(), "viewer".into()]);
    }
    Case { args, animation }
}

/// Every mesh the export must hold, by its glTF node name: the still shells by their
/// names, an animation's frames as `water_0001` and so on.
fn expected(dir: &Path, case: &Case) -> BTreeMap<String, (Shell, Mesh)> {
    let mut params = Params::default();
    let toml = std::fs::read_to_string(dir.join("planet.toml")).unwrap();
    params.apply_toml(&toml, "planet.toml").unwrap();
    let planet = Planet::build(&params, |_| {});
    let frames = case.animation.map(|a| Frames::new(&params, a, |_| {}));
    let mut meshes = BTreeMap::new();
    for (shell, mesh) in planet.iter() {
        match frames.as_ref().filter(|f| f.info_of(shell).is_some()) {
            Some(f) => {
                for k in 0..f.animation.frame_count() {
                    let name = little_planet::animation::frame_name(shell, k);
                    meshes.insert(name, (shell, f.mesh(shell, k)));
                }
            }
            None => {
                meshes.insert(shell.name().to_string(), (shell, mesh.clone()));
            }
        }
    }
    meshes
}

/// The gltf crate reads `file`: every node with a mesh is one of `want`, its positions bit
/// for bit and its triangles as many; every mesh of `want` with vertices is there.
fn check_gltf(file: &Path, want: &BTreeMap<String, (Shell, Mesh)>) -> Result<(), String> {
    let (doc, buffers, _) = gltf::import(file).map_err(|e| format!("gltf: {e}"))?;
    let mut seen = 0;
    for node in doc.nodes() {
        let Some(mesh) = node.mesh() else { continue };
        let name = node.name().unwrap_or_default();
        let Some((_, m)) = want.get(name) else {
            return Err(format!("a mesh node `{name}` the planet has no mesh for"));
        };
        let prim = mesh
            .primitives()
            .next()
            .ok_or("a mesh without a primitive")?;
        let reader = prim.reader(|b| Some(&buffers[b.index()]));
        let positions: Vec<[f32; 3]> = reader.read_positions().ok_or("no POSITION")?.collect();
        let bits = |v: &[[f32; 3]]| v.iter().flatten().map(|f| f.to_bits()).collect::<Vec<_>>();
        if bits(&positions) != bits(&m.positions) {
            return Err(format!("`{name}`'s positions are not the planet's"));
        }
        let indices: Vec<u32> = reader
            .read_indices()
            .ok_or("no indices")?
            .into_u32()
            .collect();
        if indices != *m.indices {
            return Err(format!("`{name}`'s triangles are not the planet's"));
        }
        seen += 1;
    }
    let with_vertices = want.values().filter(|(_, m)| m.vertex_count() > 0).count();
    if seen != with_vertices {
        return Err(format!("{seen} meshes, the planet has {with_vertices}"));
    }
    Ok(())
}

/// `tobj` reads every `.obj` of the set with the mesh's counts and positions.
fn check_obj(dir: &Path, want: &BTreeMap<String, (Shell, Mesh)>) -> Result<(), String> {
    for (name, (shell, m)) in want {
        if !shell.in_obj() {
            continue;
        }
        let file = dir.join(format!("{name}.obj"));
        let opts = tobj::LoadOptions {
            triangulate: false,
            single_index: false,
            ..Default::default()
        };
        let (models, _) = tobj::load_obj(&file, &opts).map_err(|e| format!("{name}.obj: {e}"))?;
        // tobj numbers the vertices in the order the faces first use them: the corners, in
        // order, must be the mesh's, and the vertices as many as the mesh's triangles use.
        let mut corners: Vec<u32> = Vec::new();
        let mut vertices = 0;
        for model in &models {
            let p = &model.mesh.positions;
            corners.extend(
                model
                    .mesh
                    .indices
                    .iter()
                    .flat_map(|&i| &p[3 * i as usize..3 * i as usize + 3])
                    .map(|f| f.to_bits()),
            );
            vertices += p.len() / 3;
        }
        let want: Vec<u32> = m
            .indices
            .iter()
            .flat_map(|&i| m.positions[i as usize])
            .map(f32::to_bits)
            .collect();
        let used = m
            .indices
            .iter()
            .collect::<std::collections::BTreeSet<_>>()
            .len();
        if vertices != used || corners.len() != want.len() {
            return Err(format!(
                "{name}.obj: tobj reads {vertices} vertices and {} corners, the mesh's triangles have {used} and {}",
                corners.len() / 3,
                m.indices.len()
            ));
        }
        if corners != want {
            return Err(format!(
                "{name}.obj: the corners' positions are not the planet's"
            ));
        }
    }
    Ok(())
}

/// Pixar's reading of each `.usdc`: its report line by file.
fn usd_reports(files: &[PathBuf]) -> BTreeMap<PathBuf, serde_json::Value> {
    let Some(python) = need(Tool::UsdPython) else {
        return BTreeMap::new();
    };
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/tools/usd_validate.py");
    let out = Command::new(python)
        .arg(script)
        .args(files)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "usd_validate.py failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| serde_json::from_str::<serde_json::Value>(l).unwrap())
        .map(|v| (PathBuf::from(v["file"].as_str().unwrap()), v))
        .collect()
}

/// The USD report holds every shell with the counts of the planet (a still shell's as
/// its default, frame k's at time code k + 1).
fn check_usd(
    report: &serde_json::Value,
    want: &BTreeMap<String, (Shell, Mesh)>,
) -> Result<(), String> {
    let errors = report["errors"].as_array().ok_or("no report")?;
    if !errors.is_empty() || report["validators"].as_u64() < Some(20) {
        return Err(format!("Pixar's validators: {}", report["errors"]));
    }
    for (name, (shell, m)) in want {
        let samples = &report["meshes"][format!("/planet/{shell}")];
        let got = match name.strip_prefix(&format!("{shell}_")) {
            Some(frame) => &samples[frame.parse::<usize>().unwrap().to_string()],
            None => &samples["default"],
        };
        let index_sum: u64 = m.indices.iter().map(|&i| i as u64).sum();
        let want = serde_json::json!([m.vertex_count(), m.triangle_count(), index_sum]);
        if *got != want {
            return Err(format!(
                "USD `{name}`: points, faces and the indices' sum {got}, the mesh has {want}"
            ));
        }
    }
    Ok(())
}

/// Exports `cases` into `root` and runs every reader on their files; the failures, each
/// with its command.
fn check(root: &Path, first: usize, cases: &[Case]) -> Vec<String> {
    let mut failures = Vec::new();
    let mut exported = Vec::new();
    for (i, case) in cases.iter().enumerate() {
        let dir = root.join(format!("planet-{}", first + i));
        let out = Command::new(env!("CARGO_BIN_EXE_planet"))
            .args(["export", "--quiet", "--format", "all", "--out"])
            .arg(&dir)
            .args(&case.args)
            .output()
            .unwrap();
        if !out.status.success() {
            failures.push(format!(
                "{}\n  exit {:?}: {}",
                case.command(),
                out.status.code(),
                String::from_utf8_lossy(&out.stderr).trim()
            ));
            continue;
        }
        exported.push((dir, case));
    }
    let gltfs: Vec<PathBuf> = exported
        .iter()
        .flat_map(|(d, _)| [d.join("planet.glb"), d.join("planet.gltf")])
        .collect();
    let khronos = validator_reports(&gltfs);
    let usdcs: Vec<PathBuf> = exported
        .iter()
        .map(|(d, _)| d.join("planet.usdc"))
        .collect();
    let pixar = usd_reports(&usdcs);
    for (dir, case) in &exported {
        let want = expected(dir, case);
        let mut problems = Vec::new();
        for file in ["planet.glb", "planet.gltf"].map(|f| dir.join(f)) {
            if let Some(r) = khronos.get(&file)
                && r["errors"] != 0
            {
                problems.push(format!(
                    "Khronos validator, {}: {}",
                    file.display(),
                    r["messages"]
                ));
            }
            if let Err(e) = check_gltf(&file, &want) {
                problems.push(format!("{}: {e}", file.display()));
            }
        }
        if let Some(r) = pixar.get(&dir.join("planet.usdc"))
            && let Err(e) = check_usd(r, &want)
        {
            problems.push(format!("planet.usdc: {e}"));
        }
        if let Err(e) = check_obj(dir, &want) {
            problems.push(e);
        }
        if !problems.is_empty() {
            failures.push(format!("{}\n  {}", case.command(), problems.join("\n  ")));
        }
    }
    failures
}

/// The Khronos validator's report line by file (none without the validator, by the tools'
/// policy).
fn validator_reports(files: &[PathBuf]) -> BTreeMap<PathBuf, serde_json::Value> {
    let Some(script) = need(Tool::GltfValidator) else {
        return BTreeMap::new();
    };
    let out = Command::new("node")
        .arg(script)
        .args(files)
        .output()
        .unwrap();
    let reports: BTreeMap<PathBuf, serde_json::Value> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| serde_json::from_str::<serde_json::Value>(l).unwrap())
        .map(|v| (PathBuf::from(v["file"].as_str().unwrap()), v))
        .collect();
    assert_eq!(
        reports.len(),
        files.len(),
        "the validator read {} of {} files: {}",
        reports.len(),
        files.len(),
        String::from_utf8_lossy(&out.stderr)
    );
    reports
}

/// `count` planets of the series `seed`, in batches; panics with every failure's command.
fn random_planets(name: &str, count: usize, seed: u64) {
    let mut rng = Rng(seed);
    let cases: Vec<Case> = (0..count).map(|i| draw(&mut rng, i)).collect();
    let root = temp_dir(name);
    let mut failures = Vec::new();
    for (b, batch) in cases.chunks(BATCH).enumerate() {
        failures.extend(check(&root, b * BATCH, batch));
        // Each batch's files are read; keep the disk to one batch.
        for i in 0..batch.len() {
            let _ = std::fs::remove_dir_all(root.join(format!("planet-{}", b * BATCH + i)));
        }
    }
    let animated = cases.iter().filter(|c| c.animation.is_some()).count();
    eprintln!(
        "random planets: {count} ({animated} animated) x 5 files (glb, gltf, usdc, the OBJ set) \
         through 4 readers: {} failed",
        failures.len()
    );
    assert!(
        failures.is_empty(),
        "{} of {count} random planets failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

fn env_or<T: std::str::FromStr>(key: &str, default: T) -> T {
    std::env::var(key)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

#[test]
fn random_planets_pass_every_reader() {
    random_planets("random-planets", PLANETS, 36);
}

/// The by-hand run: `LITTLE_PLANET_PLANETS` planets (default 3000) of another series.
#[test]
#[ignore = "thousands of planets: run by hand (module doc)"]
fn many_random_planets_pass_every_reader() {
    let count = env_or("LITTLE_PLANET_PLANETS", 3000);
    random_planets(
        "random-planets-many",
        count,
        env_or("LITTLE_PLANET_PLANET_SEED", 1),
    );
}
