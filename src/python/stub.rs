//! The Python module's type stub, `src/python/little_planet/__init__.pyi`, written from the
//! parameter table: every parameter as a typed keyword of `Params` and a typed attribute
//! with its effect, range and default as its docstring. A test keeps the file equal to
//! [`python_stub`] (`LITTLE_PLANET_BLESS=1` rewrites it).

use crate::Shell;
use crate::export::Format;
use crate::export::gltf::Light;
use crate::params::{ParamKind, Params, Preset};

/// The Python type of a parameter of `kind`.
fn py_type(kind: ParamKind) -> String {
    match kind {
        ParamKind::Number => "float".into(),
        ParamKind::Integer => "int".into(),
        ParamKind::Color => "str".into(),
        ParamKind::Keyword(names) => literal(names),
    }
}

/// `Literal["a", "b"]` of `names`.
fn literal(names: &[&str]) -> String {
    let quoted: Vec<String> = names.iter().map(|n| format!("{n:?}")).collect();
    format!("Literal[{}]", quoted.join(", "))
}

/// The text of `__init__.pyi`.
pub(crate) fn python_stub() -> String {
    let names = |shells: &[Shell]| {
        shells
            .iter()
            .map(|s| s.name())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut s = STUB_HEAD
        .replace("ALL_SHELLS", &names(&Shell::ALL))
        .replace("ANIMATED_SHELLS", &names(&Shell::ANIMATED));
    s.push_str("class Params:\n");
    s.push_str(
        "    \"\"\"The planet's parameters, checked by the CLI's table: a bad value raises\n    \
         ValueError with the CLI's message (key, value, what is allowed).\"\"\"\n\n",
    );
    s.push_str(&format!(
        "    def __init__(\n        self,\n        preset: {} | None = None,\n        *,\n",
        literal(Preset::NAMES)
    ));
    for spec in Params::specs() {
        s.push_str(&format!(
            "        {}: {} = ...,\n",
            spec.key,
            py_type(spec.kind)
        ));
    }
    s.push_str("    ) -> None: ...\n");
    s.push_str(
        "    @staticmethod\n    def from_toml(path: str | os.PathLike[str]) -> Params: ...\n",
    );
    s.push_str("    def replace(self, **values: float | int | str) -> Params: ...\n");
    s.push_str("    def to_dict(self) -> dict[str, float | int | str]: ...\n");
    s.push_str("    def to_toml(self) -> str: ...\n");
    for spec in Params::specs() {
        let effect = spec.effect.replace('\n', " ").replace("  ", " ");
        s.push_str(&format!(
            "    {}: {}\n    \"\"\"{} ({}; default {}; group {}.)\"\"\"\n",
            spec.key,
            py_type(spec.kind),
            effect.replace('"', "'"),
            spec.range_text(),
            spec.default,
            spec.group.name(),
        ));
    }
    let formats: Vec<&str> = Format::standalone().iter().map(|f| f.name()).collect();
    s.push_str(
        &STUB_TAIL
            .replace("FORMATS", &literal(&formats))
            .replace("LIGHTS", &literal(Light::NAMES))
            .replace("FRAME_MESHES", &["Mesh"; Shell::ANIMATED_COUNT].join(", "))
            .replace("ANIMATED_SHELLS", &names(&Shell::ANIMATED))
            .replace(
                "DEFAULT_FPS",
                &format!("{:.1}", crate::animation::DEFAULT_FPS as f64),
            ),
    );
    s
}

const STUB_HEAD: &str = r#"# Generated from the parameter table by src/python/stub.rs; a unit test keeps it in step.
# Do not edit by hand.
import os
from typing import Literal, TypedDict

import numpy as np
import numpy.typing as npt

__version__: str
SHELLS: list[str]
"""The shells in export order: ALL_SHELLS."""
ANIMATED: list[str]
"""The shells that move with time, which `frame` builds: ANIMATED_SHELLS."""
DEFAULT_FPS: float
"""The frames a second of `frame` and `frame_time` where `fps` is not given: `planet export --fps`'s default."""

class Mesh(TypedDict):
    """One shell's mesh; the arrays view Rust's buffers (read-only, no copy)."""

    name: str
    positions: npt.NDArray[np.float32]
    """(N, 3) vertex positions."""
    normals: npt.NDArray[np.float32]
    """(N, 3) unit vertex normals."""
    colors: npt.NDArray[np.float32] | None
    """(N, 3) linear vertex colours, where the shell has them (the ground)."""
    texcoords: npt.NDArray[np.float32] | None
    """(N, 2) (u, t): u around from 0 to 1, t from the north pole (0) to the south (1)."""
    indices: npt.NDArray[np.uint32]
    """(3 M,) three per triangle, counter-clockwise seen from outside."""

class Spec(TypedDict):
    """One row of the parameter table."""

    key: str
    group: str
    kind: Literal["number", "integer", "color", "keyword"]
    default: float | int | str
    min: float | None
    max: float | None
    names: list[str] | None
    rebuilds: list[str]
    effect: str

"#;

const STUB_TAIL: &str = r#"
def build(params: Params | dict[str, float | int | str] | None = None, shells: list[str] | None = None) -> dict[str, Mesh]:
    """The planet's shells (all, or those named), keyed by name. Releases the GIL."""

def frame(params: Params | dict[str, float | int | str] | None, frame: float, fps: float = DEFAULT_FPS) -> tuple[FRAME_MESHES]:
    """The animated shells (ANIMATED_SHELLS, as `ANIMATED`) of animation frame `frame`: frame `frame` of
    `planet export --animate` at `fps`, bit for bit. Releases the GIL."""

def edges(indices: npt.NDArray[np.uint32]) -> tuple[npt.NDArray[np.int32], npt.NDArray[np.int32]]:
    """The edges of triangles `indices` as Blender keeps them: (E, 2) vertex pairs, each
    edge once, and each corner's edge (to the next corner). Releases the GIL."""

def frame_time(params: Params | dict[str, float | int | str] | None, frame: float, fps: float = DEFAULT_FPS) -> float:
    """The time tau of animation frame `frame`: time + 4 frame / fps."""

def export(params: Params | dict[str, float | int | str] | None = None, out: str | os.PathLike[str] = "out", format: FORMATS = "glb", texture: int | None = None, light: LIGHTS = "blender") -> list[str]:
    """Writes the planet as `planet export` does, all files or none; the paths written."""

def bake(params: Params | dict[str, float | int | str] | None = None, width: int = 1024) -> tuple[bytes, bytes]:
    """The ground's colour and normal maps, width x width / 2, as PNG bytes."""

def scene_json(params: Params | dict[str, float | int | str] | None = None) -> str:
    """The scene description `--format blend` builds from (materials, render, camera, light)."""

def specs() -> list[Spec]:
    """The parameter table, in panel order."""
"#;

#[cfg(test)]
mod tests {
    use super::python_stub;
    use crate::params::Params;
    use std::path::Path;

    /// The stub file is what the parameter table writes (`LITTLE_PLANET_BLESS=1` rewrites it).
    #[test]
    fn the_stub_is_the_parameter_tables() {
        let path =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("src/python/little_planet/__init__.pyi");
        let want = python_stub();
        if std::env::var_os("LITTLE_PLANET_BLESS").is_some() {
            std::fs::write(&path, &want).unwrap();
        }
        let have = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            have == want,
            "{} is stale: run LITTLE_PLANET_BLESS=1 cargo test --release --lib python",
            path.display()
        );
        for spec in Params::specs() {
            assert!(
                have.contains(&format!("        {}: ", spec.key)),
                "{}",
                spec.key
            );
        }
    }
}
