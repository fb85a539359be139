//! The calls of the Python module (`src/python`) and the JavaScript module (`src/web`),
//! described once: their names, arguments, defaults, results and documentation, and which
//! binding leaves a call out and why. The Python stub (`__init__.pyi`), the npm package's
//! `index.d.ts` and `index.js` are written from [`CALLS`], [`MESH_ARRAYS`] and the parameter
//! table; unit tests keep the files in step (`LITTLE_PLANET_BLESS=1` rewrites them), and the
//! suite checks the built modules against [`CALLS`] and README against both.
//!
//! The bindings are thin: each argument rule (a frame, an fps, a light, a shell, a kernel)
//! and each value they hand out comes from the core, so both refuse the same calls with the
//! same message.

use crate::export::Format;
use crate::export::gltf::Light;
use crate::maps::{Image, Layer, Layout, MapSpec, Texels};
use crate::params::{ParamKind, Params, Preset};
use crate::{Mesh, ParamError, Shell};
use std::sync::Arc;

/// A value a call takes or gives, written in each language's types.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ty {
    /// The planet's parameters: a `Params` or a dict in Python, an object in JavaScript.
    Params,
    Float,
    Int,
    Bool,
    Text,
    /// A file system path (Python only: the browser has none).
    Path,
    /// One of these names.
    Choice(&'static [&'static str]),
    /// The export formats that need no Blender.
    Formats,
    /// The light's keyword (`--light`).
    Light,
    /// A list of shell names.
    ShellNames,
    /// Shells by name, each a mesh (see [`MESH_ARRAYS`]).
    Shells,
    /// The animated shells by name.
    Frame,
    Bytes,
    /// The baked colour and normal maps, as PNG bytes.
    Maps,
    /// A list of map layers (`planet maps --layers`).
    Layers,
    /// The texture maps by file stem, and their sidecar (`maps.json`).
    MapArrays,
    /// The paths written.
    Paths,
    /// Triangle indices (three a triangle).
    Indices,
    /// Edges and corner edges, as Blender keeps them.
    Edges,
    /// The parameter table's rows.
    Specs,
    /// Every parameter's value.
    Values,
    /// Arrays of coordinates, one per axis.
    Coords,
    /// An array of floats.
    Floats,
    /// Where the JavaScript module's WebAssembly comes from.
    Source,
    /// A promise that the module is loaded.
    Loaded,
}

impl Ty {
    /// The type in Python's stub, where Python has it.
    fn python(self) -> Option<String> {
        Some(match self {
            Ty::Params => "Params | dict[str, float | int | str] | None".into(),
            Ty::Float => "float".into(),
            Ty::Int => "int".into(),
            Ty::Bool => "bool".into(),
            Ty::Text => "str".into(),
            Ty::Path => "str | os.PathLike[str]".into(),
            Ty::Choice(names) => py_literal(names),
            Ty::Formats => py_literal(&format_names()),
            Ty::Light => py_literal(Light::NAMES),
            Ty::ShellNames => "list[str]".into(),
            Ty::Shells | Ty::Frame => "dict[str, Mesh]".into(),
            Ty::Bytes => "bytes".into(),
            Ty::Maps => "tuple[bytes, bytes]".into(),
            Ty::Layers => format!("list[{}] | None", py_literal(Layer::NAMES)),
            Ty::MapArrays => "tuple[dict[str, npt.NDArray[Any]], dict[str, Any]]".into(),
            Ty::Paths => "list[str]".into(),
            Ty::Indices => "npt.NDArray[np.uint32]".into(),
            Ty::Edges => "tuple[npt.NDArray[np.int32], npt.NDArray[np.int32]]".into(),
            Ty::Specs => "list[Spec]".into(),
            Ty::Coords => "Sequence[npt.ArrayLike]".into(),
            Ty::Floats => "npt.NDArray[np.float32]".into(),
            Ty::Values | Ty::Source | Ty::Loaded => return None,
        })
    }

    /// The type in `index.d.ts`, where JavaScript has it.
    fn typescript(self) -> Option<String> {
        Some(match self {
            Ty::Params => "Partial<Params> | undefined".into(),
            Ty::Float | Ty::Int => "number".into(),
            Ty::Bool => "boolean".into(),
            Ty::Text => "string".into(),
            Ty::Choice(names) => ts_union(names),
            Ty::Formats => ts_union(&format_names()),
            Ty::Light => ts_union(Light::NAMES),
            Ty::ShellNames => "ShellName[]".into(),
            Ty::Shells => "Planet".into(),
            Ty::Frame => format!(
                "{{ {} }}",
                Shell::ALL
                    .iter()
                    .filter(|s| s.is_animated() || **s == Shell::Ground)
                    .map(|s| format!("{}?: Shell;", s.name()))
                    .collect::<Vec<_>>()
                    .join(" ")
            ),
            Ty::Bytes => "Uint8Array".into(),
            Ty::Maps => "[Uint8Array, Uint8Array]".into(),
            Ty::Layers => format!("({})[] | undefined", ts_union(Layer::NAMES)),
            Ty::MapArrays => {
                "[Record<string, Uint8Array | Uint16Array | Float32Array>, Record<string, unknown>]"
                    .into()
            }
            Ty::Specs => "ParamSpec[]".into(),
            Ty::Values => "Params".into(),
            Ty::Coords => "Float32Array[]".into(),
            Ty::Floats => "Float32Array".into(),
            Ty::Source => "BufferSource | WebAssembly.Module | URL | string | Response".into(),
            Ty::Loaded => "Promise<void>".into(),
            Ty::Path | Ty::Paths | Ty::Indices | Ty::Edges => return None,
        })
    }
}

/// One argument of a call.
#[derive(Clone, Copy, Debug)]
pub struct Arg {
    pub name: &'static str,
    pub ty: Ty,
    /// The default as Python writes it; JavaScript's argument is then optional. `None`:
    /// required (a `Params` argument may still be `None` / `undefined`).
    pub default: Option<&'static str>,
}

const fn arg(name: &'static str, ty: Ty) -> Arg {
    Arg {
        name,
        ty,
        default: None,
    }
}

const fn opt(name: &'static str, ty: Ty, default: &'static str) -> Arg {
    Arg {
        name,
        ty,
        default: Some(default),
    }
}

/// Which bindings have a call.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Has {
    Both,
    /// Python alone; why JavaScript has none.
    Python(&'static str),
    /// JavaScript alone; why Python has none.
    JavaScript(&'static str),
}

/// A call of the bindings: a function, or (`constant`) a value Python holds as a module
/// constant, `NAME`, and JavaScript gives by a call of no arguments, `name()`.
#[derive(Clone, Copy, Debug)]
pub struct Call {
    /// Python's name; JavaScript's is its camelCase.
    pub name: &'static str,
    pub args: &'static [Arg],
    pub returns: Ty,
    pub doc: &'static str,
    pub has: Has,
    pub constant: bool,
}

impl Call {
    /// The name in Python: `NAME` for a constant.
    pub fn python_name(&self) -> String {
        if self.constant {
            self.name.to_uppercase()
        } else {
            self.name.into()
        }
    }

    /// The name in JavaScript: the camelCase of Python's.
    pub fn javascript_name(&self) -> String {
        let mut out = String::new();
        let mut up = false;
        for c in self.name.chars() {
            if c == '_' {
                up = true;
            } else if up {
                out.extend(c.to_uppercase());
                up = false;
            } else {
                out.push(c);
            }
        }
        out
    }

    pub fn in_python(&self) -> bool {
        !matches!(self.has, Has::JavaScript(_))
    }

    pub fn in_javascript(&self) -> bool {
        !matches!(self.has, Has::Python(_))
    }
}

const FPS: &str = "DEFAULT_FPS";

const fn both(name: &'static str, args: &'static [Arg], returns: Ty, doc: &'static str) -> Call {
    Call {
        name,
        args,
        returns,
        doc,
        has: Has::Both,
        constant: false,
    }
}

/// The noise kernels `noise` runs.
pub const NOISE_KERNELS: [&str; 4] = ["snoise3", "snoise4", "cnoise3", "cnoise4"];

/// Every call of the two bindings, in the order the stubs list them.
pub const CALLS: &[Call] = &[
    Call {
        name: "shells",
        args: &[],
        returns: Ty::ShellNames,
        doc: "The shells in export order: {ALL_SHELLS}.",
        has: Has::Both,
        constant: true,
    },
    Call {
        name: "animated",
        args: &[],
        returns: Ty::ShellNames,
        doc: "The shells that move with time, which `frame` builds: {ANIMATED_SHELLS}.",
        has: Has::Both,
        constant: true,
    },
    Call {
        name: "default_fps",
        args: &[],
        returns: Ty::Float,
        doc: "The frames a second of `frame` and `frame_time` where `fps` is not given: \
              `planet export --fps`'s default.",
        has: Has::Both,
        constant: true,
    },
    Call {
        name: "load",
        args: &[opt("source", Ty::Source, "None")],
        returns: Ty::Loaded,
        doc: "Loads the module once: from `source` (the .wasm's bytes, a URL, a Response), \
              or beside this file. Call it before the rest.",
        has: Has::JavaScript("Python loads its native module on import."),
        constant: false,
    },
    both(
        "specs",
        &[],
        Ty::Specs,
        "The parameter table, one row per parameter in panel order.",
    ),
    Call {
        name: "params",
        args: &[opt("params", Ty::Params, "None")],
        returns: Ty::Values,
        doc: "Every parameter: `params` over the defaults, checked (an Error with the CLI's \
              message).",
        has: Has::JavaScript("in Python, `Params(**values)` checks and `.to_dict()` lists."),
        constant: false,
    },
    Call {
        name: "toml",
        args: &[opt("params", Ty::Params, "None")],
        returns: Ty::Text,
        doc: "The planet.toml every export writes beside its files.",
        has: Has::JavaScript("in Python, `Params.to_toml()`."),
        constant: false,
    },
    both(
        "build",
        &[
            opt("params", Ty::Params, "None"),
            opt("shells", Ty::ShellNames, "None"),
        ],
        Ty::Shells,
        "The planet's shells (all, or those named), keyed by name, as `planet export` \
         builds them; a shell switched off (`water`, `clouds`, `atmosphere`) is left out.",
    ),
    both(
        "frame",
        &[
            arg("params", Ty::Params),
            arg("frame", Ty::Float),
            opt("fps", Ty::Float, FPS),
        ],
        Ty::Frame,
        "The moving shells ({ANIMATED_SHELLS}, those switched on, and a gas giant's ground \
         while its bands drift) of frame `frame` of `planet export --animate` at `fps`, keyed \
         by name, bit for bit.",
    ),
    both(
        "frame_time",
        &[
            arg("params", Ty::Params),
            arg("frame", Ty::Float),
            opt("fps", Ty::Float, FPS),
        ],
        Ty::Float,
        "The time tau of frame `frame` of `planet export --animate` at `fps`: \
         time + 4 frame / fps.",
    ),
    Call {
        name: "edges",
        args: &[arg("indices", Ty::Indices)],
        returns: Ty::Edges,
        doc: "The edges of triangles `indices` as Blender keeps them: (E, 2) vertex pairs, \
              each edge once, and each corner's edge (to the next corner).",
        has: Has::Python(
            "Blender's mesh layout, for the add-on; three.js takes the triangles as they are.",
        ),
        constant: false,
    },
    Call {
        name: "export",
        args: &[
            opt("params", Ty::Params, "None"),
            opt("out", Ty::Path, "\"out\""),
            opt("format", Ty::Formats, "\"glb\""),
            opt("texture", Ty::Int, "None"),
            opt("light", Ty::Light, "\"blender\""),
        ],
        returns: Ty::Paths,
        doc: "Writes the planet as `planet export` does, all files or none; the paths \
              written.",
        has: Has::Python(
            "a page has no folder to write: `exportGlb` and `exportUsd` give the bytes.",
        ),
        constant: false,
    },
    both(
        "export_glb",
        &[
            opt("params", Ty::Params, "None"),
            opt("light", Ty::Light, "\"blender\""),
        ],
        Ty::Bytes,
        "`planet export`'s planet.glb, byte for byte (`light` as `--light`: `viewer` for \
         three.js and the web's viewers).",
    ),
    both(
        "export_usd",
        &[opt("params", Ty::Params, "None")],
        Ty::Bytes,
        "`planet export --format usd`'s planet.usdc, byte for byte.",
    ),
    both(
        "bake",
        &[
            opt("params", Ty::Params, "None"),
            opt("width", Ty::Int, "1024"),
        ],
        Ty::Maps,
        "The ground's colour and normal maps, width x width / 2, as PNG bytes: the maps \
         `--texture` writes.",
    ),
    both(
        "night_texture",
        &[
            opt("params", Ty::Params, "None"),
            opt("width", Ty::Int, "1024"),
        ],
        Ty::Bytes,
        "The night lights' emission map, width x width / 2 RGB8 texels, row 0 north (sRGB \
         display values; black where night_lights is 0): the pixels of the exports' \
         ground_emissive.png.",
    ),
    both(
        "maps",
        &[
            opt("params", Ty::Params, "None"),
            opt("size", Ty::Int, "1024"),
            opt("layout", Ty::Choice(Layout::NAMES), "\"equirect\""),
            opt("layers", Ty::Layers, "None"),
            opt("float32", Ty::Bool, "False"),
        ],
        Ty::MapArrays,
        "The texture maps `planet maps` writes (`layers`: all the planet has), in memory: \
         each file's samples keyed by its stem (`height`, `albedo_px`), rows from the top \
         (H x W, or H x W x 3; 8- or 16-bit, or float heights and depths with `float32`), \
         and maps.json's contents (sizes, scales, offsets, biome ids, the parameters).",
    ),
    both(
        "ring_texture",
        &[opt("params", Ty::Params, "None")],
        Ty::Bytes,
        "The rings' texture: 1024 RGBA8 texels from the inner edge out (colour as sRGB \
         display values, straight opacity), the pixels of the exports' rings.png.",
    ),
    Call {
        name: "scene_json",
        args: &[
            opt("params", Ty::Params, "None"),
            opt("every_shell", Ty::Bool, "False"),
        ],
        returns: Ty::Text,
        doc: "The scene description `--format blend` builds from (materials, render, \
              camera, light), as JSON text; with `every_shell`, of the shells switched off \
              too (the add-on's planet hides them).",
        has: Has::Python("the add-on's Blender scene; a page builds its own."),
        constant: false,
    },
    both(
        "noise",
        &[
            arg("kernel", Ty::Choice(&NOISE_KERNELS)),
            arg("coords", Ty::Coords),
        ],
        Ty::Floats,
        "The paper's noise at points given as arrays of coordinates, one per axis \
         ([x, y, z], or [x, y, z, w] for the 4D kernels), through the shells' kernels.",
    ),
    both(
        "isa",
        &[],
        Ty::Text,
        "The instruction set the kernels run on here (for example avx2, neon, simd128).",
    ),
];

/// The calls Python has (functions and constants).
pub fn python_calls() -> impl Iterator<Item = &'static Call> {
    CALLS.iter().filter(|c| c.in_python())
}

/// The calls JavaScript has.
pub fn javascript_calls() -> impl Iterator<Item = &'static Call> {
    CALLS.iter().filter(|c| c.in_javascript())
}

/// One array of a shell's mesh, as both bindings key it.
#[derive(Clone, Copy, Debug)]
pub struct MeshArray {
    pub key: &'static str,
    /// `float32` or `uint32`.
    pub dtype: &'static str,
    /// Components a vertex (1: a flat list, as the indices).
    pub width: usize,
    /// Whether a shell may have none (Python's `None`, JavaScript's absent key).
    pub optional: bool,
    pub doc: &'static str,
}

/// The arrays of a mesh, in order; every mesh also has its `name`.
pub const MESH_ARRAYS: [MeshArray; 5] = [
    MeshArray {
        key: "positions",
        dtype: "float32",
        width: 3,
        optional: false,
        doc: "Vertex positions, 3 a vertex.",
    },
    MeshArray {
        key: "normals",
        dtype: "float32",
        width: 3,
        optional: false,
        doc: "Unit vertex normals, 3 a vertex.",
    },
    MeshArray {
        key: "colors",
        dtype: "float32",
        width: 3,
        optional: true,
        doc: "Linear RGB vertex colours, 3 a vertex, where the shell has them (the ground).",
    },
    MeshArray {
        key: "texcoords",
        dtype: "float32",
        width: 2,
        optional: true,
        doc: "(u, t), 2 a vertex, on the UV sphere: u around from 0 to 1, t from the north \
              pole (0) to the south (1).",
    },
    MeshArray {
        key: "indices",
        dtype: "uint32",
        width: 1,
        optional: false,
        doc: "Counter-clockwise triangles seen from outside, 3 a triangle.",
    },
];

/// A mesh array's or a map's data, owned (the Python module hands it to numpy without a
/// copy).
pub enum ArrayData {
    F32(Vec<f32>),
    F32x2(Arc<Vec<[f32; 2]>>),
    U32(Arc<Vec<u32>>),
    U8(Vec<u8>),
    U16(Vec<u16>),
}

impl ArrayData {
    pub fn bytes(&self) -> &[u8] {
        match self {
            ArrayData::F32(v) => bytemuck::cast_slice(v),
            ArrayData::F32x2(v) => bytemuck::cast_slice(v),
            ArrayData::U32(v) => bytemuck::cast_slice(v),
            ArrayData::U8(v) => v,
            ArrayData::U16(v) => bytemuck::cast_slice(v),
        }
    }

    /// numpy's name of the element type.
    pub fn dtype(&self) -> &'static str {
        match self {
            ArrayData::F32(_) | ArrayData::F32x2(_) => "float32",
            ArrayData::U32(_) => "uint32",
            ArrayData::U8(_) => "uint8",
            ArrayData::U16(_) => "uint16",
        }
    }
}

/// One map of [`maps`]: its file's stem, its shape (rows, columns, channels) and samples.
pub struct MapArray {
    pub stem: String,
    pub shape: [usize; 3],
    pub data: ArrayData,
}

/// The `maps` call of both bindings: the spec checked as `planet maps` checks it (and
/// against the memory, since the maps are held whole), then every image in memory, and
/// `maps.json`'s text.
pub fn maps(
    params: &Params,
    size: u32,
    layout: &str,
    layers: Option<&[String]>,
    float: bool,
) -> Result<(Vec<MapArray>, String), ParamError> {
    use crate::keyword::Keyword;
    let layout = Layout::parse_arg("layout", layout)?;
    let layers = layers
        .map(|names| {
            names
                .iter()
                .map(|n| Layer::parse_arg("layers", n))
                .collect::<Result<Vec<_>, _>>()
        })
        .transpose()?;
    let spec = MapSpec::new(params, layout, size, layers.as_deref(), float)?;
    crate::maps::check_memory(&spec, true)?;
    let (w, h) = spec.image_size();
    let (images, side) = crate::maps::bake_all(params, &spec);
    let arrays = images
        .into_iter()
        .map(|(img, texels): (Image, Texels)| {
            let name = img.file_name();
            let stem = name
                .rsplit_once('.')
                .map_or(name.clone(), |(s, _)| s.to_string());
            let data = match texels {
                Texels::U8(v) => ArrayData::U8(v),
                Texels::U16(v) => ArrayData::U16(v),
                Texels::F32(v) => ArrayData::F32(v),
            };
            MapArray {
                stem,
                shape: [h as usize, w as usize, img.layer.channels() as usize],
                data,
            }
        })
        .collect();
    Ok((arrays, side.json()))
}

fn flat3(v: Vec<[f32; 3]>) -> Vec<f32> {
    // [f32; 3] and f32 share alignment: the same allocation, no copy.
    bytemuck::allocation::cast_vec(v)
}

/// `mesh`'s arrays in [`MESH_ARRAYS`]' order, `None` where the shell has none.
pub fn mesh_arrays(mesh: Mesh) -> [(MeshArray, Option<ArrayData>); 5] {
    let [p, n, c, t, i] = MESH_ARRAYS;
    [
        (p, Some(ArrayData::F32(flat3(mesh.positions)))),
        (n, Some(ArrayData::F32(flat3(mesh.normals)))),
        (c, mesh.colors.map(|c| ArrayData::F32(flat3(c)))),
        (t, mesh.texcoords.map(ArrayData::F32x2)),
        (i, Some(ArrayData::U32(mesh.indices))),
    ]
}

/// The shells named by `names` (all when `None`), in the order named; an unknown name is
/// refused with the names allowed.
pub fn shells_named(names: Option<&[String]>) -> Result<Vec<Shell>, ParamError> {
    let Some(names) = names else {
        return Ok(Shell::ALL.to_vec());
    };
    names
        .iter()
        .map(|n| {
            Shell::ALL
                .iter()
                .copied()
                .find(|s| s.name() == n)
                .ok_or_else(|| {
                    let all: Vec<&str> = Shell::ALL.iter().map(|s| s.name()).collect();
                    ParamError::invalid("shells", n, format!("one of {}", all.join(", ")))
                })
        })
        .collect()
}

/// `noise(kernel, coords)`: the kernel at each point of `coords` (one array per axis, of
/// one length), through the batches the shells use.
pub fn noise(kernel: &str, coords: &[Vec<f32>]) -> Result<Vec<f32>, ParamError> {
    use crate::noise::batch;
    let dims = match kernel {
        "snoise3" | "cnoise3" => 3,
        "snoise4" | "cnoise4" => 4,
        _ => {
            return Err(ParamError::invalid(
                "kernel",
                kernel,
                format!("one of {}", NOISE_KERNELS.join(", ")),
            ));
        }
    };
    let n = coords.first().map_or(0, Vec::len);
    if coords.len() != dims || coords.iter().any(|a| a.len() != n) {
        return Err(ParamError::invalid(
            "coords",
            format!("{} arrays", coords.len()),
            format!("{dims} arrays of coordinates of one length, for {kernel}"),
        ));
    }
    let c = coords;
    let mut out = vec![0.0f32; n];
    match kernel {
        "snoise3" => batch::snoise3_batch(&c[0], &c[1], &c[2], &mut out),
        "cnoise3" => batch::cnoise3_batch(&c[0], &c[1], &c[2], &mut out),
        "snoise4" => batch::snoise4_batch(&c[0], &c[1], &c[2], &c[3], &mut out),
        _ => batch::cnoise4_batch(&c[0], &c[1], &c[2], &c[3], &mut out),
    }
    Ok(out)
}

fn format_names() -> Vec<&'static str> {
    Format::standalone().iter().map(|f| f.name()).collect()
}

fn py_literal(names: &[&str]) -> String {
    let quoted: Vec<String> = names.iter().map(|n| format!("{n:?}")).collect();
    format!("Literal[{}]", quoted.join(", "))
}

fn ts_union(names: &[&str]) -> String {
    let quoted: Vec<String> = names.iter().map(|n| format!("{n:?}")).collect();
    quoted.join(" | ")
}

/// A call's documentation with the shells' names filled in.
fn doc(call: &Call) -> String {
    let names = |shells: &[Shell]| {
        shells
            .iter()
            .map(|s| s.name())
            .collect::<Vec<_>>()
            .join(", ")
    };
    call.doc
        .replace("{ALL_SHELLS}", &names(&Shell::ALL))
        .replace("{ANIMATED_SHELLS}", &names(&Shell::ANIMATED))
}

/// Python's type of a parameter of `kind`.
fn py_param_type(kind: ParamKind) -> String {
    match kind {
        ParamKind::Number => "float".into(),
        ParamKind::Integer => "int".into(),
        ParamKind::Color => "str".into(),
        ParamKind::Keyword(names) => py_literal(names),
    }
}

/// JavaScript's type of a parameter of `kind`.
fn ts_param_type(kind: ParamKind) -> String {
    match kind {
        ParamKind::Number | ParamKind::Integer => "number".into(),
        ParamKind::Color => "string".into(),
        ParamKind::Keyword(names) => ts_union(names),
    }
}

/// Python's and JavaScript's lists of what the other binding has and this one leaves out.
fn left_out(comment: &str, python: bool) -> String {
    let mut s = String::new();
    for c in CALLS {
        let (why, name) = match (c.has, python) {
            (Has::JavaScript(why), true) => (why, c.javascript_name()),
            (Has::Python(why), false) => (why, c.python_name()),
            _ => continue,
        };
        s.push_str(&format!("{comment} No `{name}`: {why}\n"));
    }
    s
}

/// The text of the Python module's stub, `src/python/little_planet/__init__.pyi`.
pub fn python_stub() -> String {
    let mut s = String::from(
        "# Written from src/calls.rs and the parameter table; a unit test keeps it in step.\n\
         # Do not edit by hand.\n\
         import os\n\
         from collections.abc import Sequence\n\
         from typing import Any, Literal, TypedDict\n\n\
         import numpy as np\n\
         import numpy.typing as npt\n\n",
    );
    s.push_str("# The JavaScript module's calls that this one leaves out, and why:\n");
    s.push_str(&left_out("#", true));
    s.push_str("\n__version__: str\n");
    for c in python_calls().filter(|c| c.constant) {
        s.push_str(&format!(
            "{}: {}\n\"\"\"{}\"\"\"\n",
            c.python_name(),
            c.returns.python().expect("a Python type"),
            doc(c)
        ));
    }
    s.push_str(
        "\nclass Mesh(TypedDict):\n    \"\"\"One shell's mesh; the arrays view Rust's buffers \
         (read-only, no copy).\"\"\"\n\n    name: str\n",
    );
    for a in MESH_ARRAYS {
        let np = if a.dtype == "uint32" {
            "uint32"
        } else {
            "float32"
        };
        let shape = if a.width > 1 {
            format!("(N, {})", a.width)
        } else {
            "(3 M,)".into()
        };
        s.push_str(&format!(
            "    {}: npt.NDArray[np.{np}]{}\n    \"\"\"{} Shape {shape}.\"\"\"\n",
            a.key,
            if a.optional { " | None" } else { "" },
            a.doc
        ));
    }
    s.push_str(
        "\nclass Spec(TypedDict):\n    \"\"\"One row of the parameter table.\"\"\"\n\n    \
         key: str\n    group: str\n    kind: Literal[\"number\", \"integer\", \"color\", \"keyword\"]\n    \
         default: float | int | str\n    min: float | None\n    max: float | None\n    \
         names: list[str] | None\n    rebuilds: list[str]\n    shell: str | None\n    \
         \"\"\"The one shell the parameter shapes or colours, where there is one.\"\"\"\n    \
         switch: bool\n    \"\"\"Whether it is that shell's on/off switch.\"\"\"\n    effect: str\n\n",
    );
    s.push_str("class Params:\n");
    s.push_str(
        "    \"\"\"The planet's parameters, checked by the CLI's table: a bad value raises\n    \
         ValueError with the CLI's message (key, value, what is allowed).\"\"\"\n\n",
    );
    s.push_str(&format!(
        "    def __init__(\n        self,\n        preset: {} | None = None,\n        *,\n",
        py_literal(Preset::NAMES)
    ));
    for spec in Params::specs() {
        s.push_str(&format!(
            "        {}: {} = ...,\n",
            spec.key,
            py_param_type(spec.kind)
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
            py_param_type(spec.kind),
            effect.replace('"', "'"),
            spec.range_text(),
            spec.default,
            spec.group.name(),
        ));
    }
    for c in python_calls().filter(|c| !c.constant) {
        let args: Vec<String> = c
            .args
            .iter()
            .map(|a| {
                let ty = a.ty.python().expect("a Python type");
                match a.default {
                    Some("None") if ty.ends_with("None") => format!("{}: {ty} = None", a.name),
                    Some("None") => format!("{}: {ty} | None = None", a.name),
                    Some(d) => format!("{}: {ty} = {d}", a.name),
                    None => format!("{}: {ty}", a.name),
                }
            })
            .collect();
        s.push_str(&format!(
            "\ndef {}({}) -> {}:\n    \"\"\"{}\"\"\"\n",
            c.python_name(),
            args.join(", "),
            c.returns.python().expect("a Python type"),
            doc(c)
        ));
    }
    s
}

/// The text of the npm package's `index.d.ts`.
pub fn typescript_stub() -> String {
    let mut s = String::from(
        "// Written from src/calls.rs and the parameter table; a unit test keeps it in step.\n\
         // Do not edit by hand.\n\n// The Python module's calls that this one leaves out, and why:\n",
    );
    s.push_str(&left_out("//", false));
    s.push_str("\n/** Every parameter of the planet, as the CLI's table defines it. */\nexport interface Params {\n");
    for spec in Params::specs() {
        s.push_str(&format!(
            "  /** {} ({}; {}; default {}) */\n  {}: {};\n",
            spec.effect.split_whitespace().collect::<Vec<_>>().join(" "),
            spec.group.name(),
            spec.range_text(),
            spec.default,
            spec.key,
            ts_param_type(spec.kind)
        ));
    }
    s.push_str(
        "}\n\n/** One row of the parameter table. */\nexport interface ParamSpec {\n  \
         key: keyof Params;\n  group: string;\n  kind: \"number\" | \"integer\" | \"color\" | \"keyword\";\n  \
         default: number | string;\n  min: number | null;\n  max: number | null;\n  \
         names: string[] | null;\n  /** The shells a change rebuilds. */\n  rebuilds: ShellName[];\n  \
         /** The one shell the parameter shapes or colours, where there is one. */\n  \
         shell: ShellName | null;\n  /** Whether it is that shell's on/off switch. */\n  \
         switch: boolean;\n  effect: string;\n}\n\n",
    );
    let names: Vec<String> = Shell::ALL
        .iter()
        .map(|s| format!("{:?}", s.name()))
        .collect();
    s.push_str(&format!(
        "export type ShellName = {};\n\n",
        names.join(" | ")
    ));
    s.push_str("/** A shell's mesh as typed arrays, ready for a THREE.BufferGeometry. */\nexport interface Shell {\n  name: ShellName;\n");
    for a in MESH_ARRAYS {
        let ty = if a.dtype == "uint32" {
            "Uint32Array"
        } else {
            "Float32Array"
        };
        s.push_str(&format!(
            "  /** {} */\n  {}{}: {ty};\n",
            a.doc,
            a.key,
            if a.optional { "?" } else { "" }
        ));
    }
    s.push_str("}\n\n/** The shells built, by name. */\nexport type Planet = { [name in ShellName]?: Shell };\n");
    for c in javascript_calls() {
        let args: Vec<String> = c
            .args
            .iter()
            .map(|a| {
                let ty = a.ty.typescript().expect("a JavaScript type");
                match (a.default, a.ty) {
                    (Some(_), Ty::Params) => format!("{}?: Partial<Params>", a.name),
                    (Some(_), _) => format!("{}?: {ty}", a.name),
                    (None, _) => format!("{}: {ty}", a.name),
                }
            })
            .collect();
        let defaults: Vec<String> = c
            .args
            .iter()
            .filter_map(|a| match a.default {
                Some(d) if d != "None" && a.ty != Ty::Params => {
                    let d = match d {
                        FPS => "`defaultFps()`",
                        "False" => "false",
                        "True" => "true",
                        d => d,
                    };
                    Some(format!("`{}` omitted: {d}", a.name))
                }
                _ => None,
            })
            .collect();
        let doc = doc(c).replace("`frame_time`", "`frameTime`");
        let doc = if defaults.is_empty() {
            doc
        } else {
            format!("{doc} ({})", defaults.join("; "))
        };
        s.push_str(&format!(
            "\n/** {doc} */\nexport function {}({}): {};\n",
            c.javascript_name(),
            args.join(", "),
            c.returns.typescript().expect("a JavaScript type")
        ));
    }
    s
}

/// The text of the npm package's `index.js`: the wasm-bindgen module's calls, re-exported,
/// and `load`.
pub fn javascript_index() -> String {
    let mut s = String::from(
        "// Written from src/calls.rs; a unit test keeps it in step. Do not edit by hand.\n\
         // little-planet for JavaScript: the planet of \"My Little Planet\" as typed arrays and\n\
         // the CLI's export bytes, from the same Rust core, compiled to WebAssembly. Call\n\
         // `await load()` once (in Node, `await load(bytes)` with the .wasm file's bytes), then\n\
         // the rest.\nimport init from \"./little_planet_core.js\";\n\nexport {\n",
    );
    for c in javascript_calls().filter(|c| c.name != "load") {
        s.push_str(&format!("  {},\n", c.javascript_name()));
    }
    s.push_str(
        "} from \"./little_planet_core.js\";\n\nlet ready;\n\n\
         /** Loads the module once: from `source` (bytes, a URL, a Response), or beside this file. */\n\
         export function load(source) {\n  \
         ready ??= init(source === undefined ? undefined : { module_or_path: source });\n  \
         return ready.then(() => undefined);\n}\n",
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    /// `file` holds `want` (`LITTLE_PLANET_BLESS=1` rewrites it).
    fn in_step(file: &str, want: &str) {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
        if std::env::var_os("LITTLE_PLANET_BLESS").is_some() {
            std::fs::write(&path, want).unwrap();
        }
        let have = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            have == want,
            "{} is stale: run LITTLE_PLANET_BLESS=1 cargo test --release --lib calls",
            path.display()
        );
    }

    #[test]
    fn the_stubs_and_the_index_are_the_models() {
        in_step("src/python/little_planet/__init__.pyi", &python_stub());
        in_step("src/web/index.d.ts", &typescript_stub());
        in_step("src/web/index.js", &javascript_index());
    }

    /// Every parameter is typed in both stubs, and every call of a binding has its types.
    #[test]
    fn each_binding_types_its_calls_and_parameters() {
        let (py, ts) = (python_stub(), typescript_stub());
        for spec in Params::specs() {
            assert!(
                py.contains(&format!("        {}: ", spec.key)),
                "{}",
                spec.key
            );
            assert!(ts.contains(&format!("\n  {}: ", spec.key)), "{}", spec.key);
        }
        for c in CALLS {
            if c.in_python() {
                assert!(c.args.iter().all(|a| a.ty.python().is_some()), "{}", c.name);
                assert!(c.returns.python().is_some(), "{}", c.name);
            }
            if c.in_javascript() {
                assert!(
                    c.args.iter().all(|a| a.ty.typescript().is_some()),
                    "{}",
                    c.name
                );
                assert!(c.returns.typescript().is_some(), "{}", c.name);
            }
        }
        assert_eq!(
            CALLS[2].javascript_name(),
            "defaultFps",
            "the camelCase of default_fps"
        );
    }
}
