//! The external programs some tests need, and the one policy for all of them.
//!
//! A test asks for a tool with [`need`] (or [`gpu`] for the adapter). Where the tool is
//! present it gets it. Where it is missing, the test prints `skipped: ...` with what to
//! install and passes, so that `cargo test` works on a bare machine; but where
//! `LITTLE_PLANET_REQUIRE_TOOLS` is set (`tests/run.sh` sets it, after installing every
//! tool), a missing tool fails the test with the same message. No test skips silently, and
//! none skips in CI.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// The programs the tests run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tool {
    /// Blender 3.4 or later (`blender` on PATH): the `.blend` and import tests.
    Blender,
    /// The Khronos glTF-Validator under node (`tests/tools`).
    GltfValidator,
    /// `xvfb-run`: the viewer's window without a display.
    XvfbRun,
    /// The Python package `little_planet` as `src/python/build.sh` assembles it
    /// (`target/python`, or `LITTLE_PLANET_PYTHONPATH`): the folder to put on PYTHONPATH.
    PythonPackage,
    /// Chromium (Debian's `chromium`), headless with software WebGL.
    Chromium,
    /// three.js (npm `three`, `tests/tools`).
    ThreeJs,
    /// The Blender add-on's zip, `out/little_planet_blender.zip` (`src/python/build.sh`).
    AddonZip,
    /// A Python with Pixar's USD library (PyPI `usd-core`): `target/venv`, which
    /// `tests/run.sh` makes, or `LITTLE_PLANET_VENV`.
    UsdPython,
    /// A Python with Blender 4.2 or later as a module (PyPI `bpy`, 4.5.17), whose USD
    /// importer Debian's Blender 3.4 lacks: the same venv.
    BpyPython,
    /// The core for JavaScript, `out/web/little-planet` (`src/web/build.sh`), and node to
    /// run it.
    WebCore,
    /// playwright-core (npm, `tests/tools`), which drives Chromium through the page.
    Playwright,
    /// The site, `out/web/index.html` and its viewer (`src/web/build.sh`), and node.
    WebSite,
    /// check-jsonschema (PyPI, with GitHub's workflow schema vendored) in the same venv.
    WorkflowSchema,
    /// Pillow and numpy (PyPI) in the same venv: a real reader of the texture maps.
    PillowPython,
    /// A Python 3.11 or later with numpy (`python3` on PATH, else Debian's
    /// `/usr/bin/python3`, which Blender uses).
    PythonNumpy,
}

impl Tool {
    /// What to install, as the skip or failure says it.
    pub fn install_hint(self) -> &'static str {
        match self {
            Tool::Blender => "Blender: apt-get install blender python3-numpy",
            Tool::GltfValidator => "the glTF-Validator: npm ci --prefix tests/tools",
            Tool::XvfbRun => "xvfb-run: apt-get install xvfb xauth",
            Tool::PythonPackage => "the Python package: bash src/python/build.sh",
            Tool::PythonNumpy => "Python 3.11+ with numpy: apt-get install python3-numpy",
            Tool::AddonZip => "the add-on: bash src/python/build.sh",
            Tool::Chromium => "Chromium: apt-get install chromium",
            Tool::UsdPython | Tool::BpyPython | Tool::WorkflowSchema | Tool::PillowPython => {
                "the tests' venv, target/venv: tests/run.sh makes it (lp_test_venv in .ci/env.sh, with the pins)"
            }
            Tool::ThreeJs => "three.js: npm ci --prefix tests/tools",
            Tool::WebCore => "the JavaScript module: bash src/web/build.sh (and node)",
            Tool::Playwright => "playwright-core: npm ci --prefix tests/tools",
            Tool::WebSite => "the site: bash src/web/build.sh (and node)",
        }
    }

    fn find(self) -> Option<PathBuf> {
        match self {
            Tool::Blender => little_planet::export::blend::find_blender(None).ok(),
            Tool::GltfValidator => {
                let tools = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/tools");
                (tools.join("node_modules/gltf-validator").is_dir() && which("node").is_some())
                    .then(|| tools.join("validate.mjs"))
            }
            Tool::XvfbRun => which("xvfb-run"),
            Tool::PythonPackage => {
                let dir = std::env::var_os("LITTLE_PLANET_PYTHONPATH")
                    .map_or_else(|| target_dir().join("python"), PathBuf::from);
                dir.join("little_planet/_native.abi3.so")
                    .is_file()
                    .then_some(dir)
            }
            Tool::AddonZip => {
                Some(Path::new(env!("CARGO_MANIFEST_DIR")).join("out/little_planet_blender.zip"))
                    .filter(|p| p.is_file())
            }
            Tool::Chromium => which("chromium"),
            Tool::UsdPython => venv_python("from pxr import Usd, UsdValidation"),
            Tool::BpyPython => venv_python(
                "import bpy; assert bpy.app.version >= (4, 2) and hasattr(bpy.ops.wm, 'usd_import')",
            ),
            Tool::WorkflowSchema => venv_python("import check_jsonschema"),
            Tool::PillowPython => venv_python("import PIL, numpy"),
            Tool::ThreeJs => {
                let three = Path::new(env!("CARGO_MANIFEST_DIR"))
                    .join("tests/tools/node_modules/three/build/three.module.js");
                three.is_file().then_some(three)
            }
            Tool::WebCore => {
                let pkg = Path::new(env!("CARGO_MANIFEST_DIR")).join("out/web/little-planet");
                (pkg.join("index.js").is_file() && which("node").is_some()).then_some(pkg)
            }
            Tool::Playwright => {
                let pw = Path::new(env!("CARGO_MANIFEST_DIR"))
                    .join("tests/tools/node_modules/playwright-core/package.json");
                pw.is_file().then_some(pw)
            }
            Tool::WebSite => {
                let site = Path::new(env!("CARGO_MANIFEST_DIR")).join("out/web");
                (site.join("index.html").is_file()
                    && site.join("viewer/little_planet_viewer_bg.wasm").is_file()
                    && which("node").is_some())
                .then_some(site)
            }
            Tool::PythonNumpy => [which("python3"), Some(PathBuf::from("/usr/bin/python3"))]
                .into_iter()
                .flatten()
                .find(|p| {
                    Command::new(p)
                        .args([
                            "-c",
                            "import sys, numpy; assert sys.version_info >= (3, 11)",
                        ])
                        .output()
                        .is_ok_and(|o| o.status.success())
                }),
        }
    }
}

/// Cargo's target directory, where src/python/build.sh puts the package: the integration
/// tests' `CARGO_TARGET_TMPDIR`'s parent (the lab, an example, has none: `target`).
fn target_dir() -> PathBuf {
    option_env!("CARGO_TARGET_TMPDIR").map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join("target"),
        |tmp| Path::new(tmp).parent().unwrap().to_path_buf(),
    )
}

/// The test venv's Python (`LITTLE_PLANET_VENV`, else the target directory's `venv`, which
/// `tests/run.sh` makes), where `check` runs.
fn venv_python(check: &str) -> Option<PathBuf> {
    let venv = std::env::var_os("LITTLE_PLANET_VENV")
        .map_or_else(|| target_dir().join("venv"), PathBuf::from);
    let python = venv.join("bin/python");
    Command::new(&python)
        .args(["-c", check])
        .output()
        .is_ok_and(|o| o.status.success())
        .then_some(python)
}

/// Whether missing tools fail the tests (`tests/run.sh`) rather than skip them.
pub fn required() -> bool {
    std::env::var_os("LITTLE_PLANET_REQUIRE_TOOLS").is_some()
}

/// The policy of the module doc for a missing `what`: `None` (skip) or a panic.
fn missing<T>(what: &str) -> Option<T> {
    if required() {
        panic!("LITTLE_PLANET_REQUIRE_TOOLS is set, and {what} is missing");
    }
    eprintln!("skipped: needs {what}");
    None
}

/// `tool`'s path, or `None` when it is missing and the test should skip (see the module doc).
pub fn need(tool: Tool) -> Option<PathBuf> {
    tool.find().or_else(|| missing(tool.install_hint()))
}

/// The one headless adapter the renderer's tests share (lavapipe in CI, any GPU
/// elsewhere), or `None` when there is none and the test should skip.
#[cfg(feature = "gpu")]
pub fn gpu() -> Option<&'static little_planet::render::Gpu> {
    use little_planet::render::Gpu;
    static GPU: std::sync::OnceLock<Result<Gpu, String>> = std::sync::OnceLock::new();
    match GPU.get_or_init(|| Gpu::headless().map_err(|e| e.to_string())) {
        Ok(gpu) => Some(gpu),
        Err(e) => missing(&format!(
            "a GPU adapter ({e}; apt-get install mesa-vulkan-drivers gives lavapipe)"
        )),
    }
}

/// `name` on PATH.
pub fn which(name: &str) -> Option<PathBuf> {
    std::env::var_os("PATH")?
        .to_str()?
        .split(':')
        .map(|d| Path::new(d).join(name))
        .find(|p| p.is_file())
}

/// Runs Blender in the background on `file` (or none) with a Python expression; its
/// output, stdout then stderr. Fails the test when Blender fails.
pub fn run_blender(blender: &Path, file: Option<&Path>, expr: &str) -> String {
    let mut cmd = background_blender(blender, file);
    cmd.args(["--python-expr", expr]);
    blender_output(cmd)
}

/// Runs Blender in the background on `file` (or none) with the script tests/tools/`script`
/// and its `args`; its output, stdout then stderr. Fails the test when Blender fails.
pub fn run_blender_script(
    blender: &Path,
    file: Option<&Path>,
    script: &str,
    args: &[&std::ffi::OsStr],
) -> String {
    let mut cmd = background_blender(blender, file);
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/tools")
        .join(script);
    cmd.arg("--python").arg(path).arg("--").args(args);
    blender_output(cmd)
}

/// Blender in the background with its factory settings, on `file` (or none).
fn background_blender(blender: &Path, file: Option<&Path>) -> Command {
    let mut cmd = Command::new(blender);
    cmd.args([
        "--background",
        "--factory-startup",
        "--python-exit-code",
        "1",
    ]);
    cmd.args(file);
    cmd
}

/// `cmd`'s output, stdout then stderr; fails the test when it fails.
fn blender_output(mut cmd: Command) -> String {
    let out = cmd.output().unwrap();
    let text = String::from_utf8_lossy(&[out.stdout, out.stderr].concat()).into_owned();
    assert!(out.status.success(), "Blender failed:\n{text}");
    text
}

/// The Khronos glTF-Validator (`tests/tools`) reports 0 errors and 0 warnings for each
/// of `files`; skipped (by the policy) without it.
pub fn validate(files: &[PathBuf]) {
    let Some(script) = need(Tool::GltfValidator) else {
        return;
    };
    let out = Command::new("node")
        .arg(script)
        .args(files)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(
        lines.len(),
        files.len(),
        "validator output: {stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for line in lines {
        let v: serde_json::Value = serde_json::from_str(line).unwrap();
        assert_eq!(v["errors"], 0, "{line}");
        assert_eq!(v["warnings"], 0, "{line}");
    }
    assert!(out.status.success());
}
