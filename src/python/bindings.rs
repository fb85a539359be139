//! The Python module `little_planet` (feature `python`): pyo3 bindings over the library,
//! built by maturin (`pip install .`) as one abi3 wheel for CPython 3.11 and later, which
//! serves Blender 3.4 to 4.5 and plain Python alike.
//!
//! This is the native half, `little_planet._native`; the package beside it
//! (`src/python/little_planet/`) re-exports it and holds the typed stub. Parameters are
//! checked by the same table as the CLI ([`Params::specs`]), and a bad value raises
//! `ValueError` with the CLI's message. Meshes come back as numpy arrays that view the
//! Rust buffers (no copy), and every build releases the GIL.

use super::kept::Kept;
use crate::animation::frame_params;
use crate::calls::{self, ArrayData};
use crate::export::{ExportOptions, Format};
use crate::keyword::Keyword;
use crate::params::{Scalar, Value};
use crate::{Mesh, Params, Planet, Shell, shells, sphere::BaseSphere};
use pyo3::exceptions::{PyOSError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use rayon::prelude::*;
use std::ffi::c_int;
use std::sync::Arc;

fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// The planet's parameters: the paper's defaults, a preset, a TOML file or keywords, each
/// value checked by the CLI's table.
#[pyclass(name = "Params", module = "little_planet", skip_from_py_object)]
#[derive(Clone)]
struct PyParams {
    inner: Params,
}

/// A Python value as the core's [`Value`]: `bool` first (it is an `int` in Python).
fn value_of(value: &Bound<'_, PyAny>) -> PyResult<Value> {
    if let Ok(b) = value.extract::<bool>() {
        return Ok(Value::Other(b.to_string()));
    }
    if let Ok(f) = value.extract::<f64>() {
        return Ok(Value::Number(f));
    }
    if let Ok(s) = value.extract::<String>() {
        return Ok(Value::Text(s));
    }
    Ok(Value::Other(value.str()?.to_cow()?.into_owned()))
}

#[pymethods]
impl PyParams {
    /// `Params(preset=None, **values)`: the paper's default planet (or `preset`), then
    /// each keyword set as `planet export --set key=value` sets it, then validated.
    #[new]
    #[pyo3(signature = (preset = None, **values))]
    fn new(preset: Option<&str>, values: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let inner = match preset {
            Some(name) => Params::preset(name).map_err(value_error)?,
            None => Params::default(),
        };
        PyParams::with_values(inner, values)
    }

    /// The parameters of a TOML file (`planet.toml`, `--config`), over the defaults.
    #[staticmethod]
    fn from_toml(path: std::path::PathBuf) -> PyResult<Self> {
        let mut inner = Params::default();
        inner.apply_toml_file(&path).map_err(value_error)?;
        inner.validate().map_err(value_error)?;
        Ok(PyParams { inner })
    }

    /// A copy with `values` set and validated; this one is unchanged.
    #[pyo3(signature = (**values))]
    fn replace(&self, values: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let inner = self.inner.clone();
        PyParams::with_values(inner, values)
    }

    /// Every parameter as a dict, in the table's order: numbers as float or int,
    /// colours as "#rrggbb", keywords as str.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for spec in Params::specs() {
            d.set_item(spec.key, self.get(py, spec.key)?)?;
        }
        Ok(d)
    }

    /// The parameters as `planet.toml` writes them.
    fn to_toml(&self) -> String {
        self.inner.to_toml_string()
    }

    fn __getattr__(&self, py: Python<'_>, key: &str) -> PyResult<Py<PyAny>> {
        self.get(py, key)
            .map_err(|_| pyo3::exceptions::PyAttributeError::new_err(key.to_string()))
    }

    fn __eq__(&self, other: &Self) -> bool {
        self.inner.to_toml_table() == other.inner.to_toml_table()
    }

    /// `Params(key=value, ...)` with the values that differ from the defaults.
    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let mut items = Vec::new();
        for k in self.inner.changed_keys(&Params::default()) {
            items.push(format!("{k}={}", self.get(py, k)?.bind(py).repr()?));
        }
        Ok(format!("Params({})", items.join(", ")))
    }
}

impl PyParams {
    /// `inner` with each of `values` set as `--set key=value` sets it, then validated.
    fn with_values(inner: Params, values: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut given = Vec::new();
        for (k, v) in values.into_iter().flat_map(|d| d.iter()) {
            given.push((k.extract::<String>()?, value_of(&v)?));
        }
        let inner = inner.with_values(given).map_err(value_error)?;
        Ok(PyParams { inner })
    }

    fn get(&self, py: Python<'_>, key: &str) -> PyResult<Py<PyAny>> {
        Ok(match self.inner.value(key).map_err(value_error)? {
            Scalar::Number(n) => n.into_pyobject(py)?.into_any().unbind(),
            Scalar::Integer(n) => n.into_pyobject(py)?.into_any().unbind(),
            Scalar::Text(t) => t.into_pyobject(py)?.into_any().unbind(),
        })
    }
}

/// `params` as given (a `Params`, a dict of values, or `None` for the defaults), checked
/// against this machine's memory as the CLI checks them before a build.
fn params_of(params: Option<&Bound<'_, PyAny>>) -> PyResult<Params> {
    let p = given_params(params)?;
    crate::memory::check(&p).map_err(value_error)?;
    Ok(p)
}

fn given_params(params: Option<&Bound<'_, PyAny>>) -> PyResult<Params> {
    match params {
        None => Ok(Params::default()),
        Some(p) => {
            if let Ok(p) = p.extract::<PyRef<PyParams>>() {
                return Ok(p.inner.clone());
            }
            let d = p.cast::<PyDict>().map_err(|_| {
                pyo3::exceptions::PyTypeError::new_err("params: a little_planet.Params or a dict")
            })?;
            Ok(PyParams::new(None, Some(d))?.inner)
        }
    }
}

/// The bytes a numpy array views: owned by Rust, read-only, kept alive by the array.
#[pyclass(frozen)]
struct Buffer {
    data: ArrayData,
}

#[pymethods]
impl Buffer {
    unsafe fn __getbuffer__(
        slf: Bound<'_, Self>,
        view: *mut pyo3::ffi::Py_buffer,
        flags: c_int,
    ) -> PyResult<()> {
        if flags & pyo3::ffi::PyBUF_WRITABLE == pyo3::ffi::PyBUF_WRITABLE {
            return Err(pyo3::exceptions::PyBufferError::new_err("read-only"));
        }
        let bytes = slf.get().data.bytes();
        // SAFETY: the buffer lives in this frozen object, which the view holds a reference
        // to (`obj`), so the pointer stays valid as long as the view.
        let r = unsafe {
            pyo3::ffi::PyBuffer_FillInfo(
                view,
                slf.as_ptr(),
                bytes.as_ptr() as *mut _,
                bytes.len() as pyo3::ffi::Py_ssize_t,
                1,
                flags,
            )
        };
        if r == -1 {
            return Err(PyErr::fetch(slf.py()));
        }
        Ok(())
    }
}

/// A numpy array of `shape` and `dtype` over `data`, without a copy.
fn array<'py>(
    py: Python<'py>,
    data: ArrayData,
    dtype: &str,
    width: usize,
) -> PyResult<Bound<'py, PyAny>> {
    let np = py.import("numpy")?;
    let buf = Bound::new(py, Buffer { data })?;
    let a = np.call_method1("frombuffer", (buf, dtype))?;
    if width > 1 {
        a.call_method1("reshape", ((-1i64, width as i64),))
    } else {
        Ok(a)
    }
}

/// One shell's mesh as a dict: its `name`, and each of `calls::MESH_ARRAYS` as a numpy
/// array over Rust's buffer (or None where the shell has none).
fn mesh_dict<'py>(py: Python<'py>, mesh: Mesh) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("name", &mesh.name)?;
    for (a, data) in calls::mesh_arrays(mesh) {
        match data {
            Some(data) => d.set_item(a.key, array(py, data, a.dtype, a.width)?)?,
            None => d.set_item(a.key, py.None())?,
        }
    }
    Ok(d)
}

/// A dict of `meshes`, keyed by shell name in their order.
fn shells_dict<'py>(py: Python<'py>, meshes: Vec<(Shell, Mesh)>) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (s, m) in meshes {
        d.set_item(s.name(), mesh_dict(py, m)?)?;
    }
    Ok(d)
}

/// `build(params=None, shells=None)`: the planet's shells (all, or those named), each a
/// dict of numpy arrays (see `mesh`), keyed by shell name. The GIL is released while
/// Rust builds.
#[pyfunction]
#[pyo3(signature = (params = None, shells = None))]
fn build<'py>(
    py: Python<'py>,
    params: Option<&Bound<'py, PyAny>>,
    shells: Option<Vec<String>>,
) -> PyResult<Bound<'py, PyDict>> {
    let p = params_of(params)?;
    let mut wanted = calls::shells_named(shells.as_deref()).map_err(value_error)?;
    wanted.retain(|&s| p.shells().has(s));
    let meshes: Vec<(Shell, Mesh)> = py.detach(|| {
        let base = base_sphere(&p);
        wanted
            .iter()
            .map(|&s| (s, build_shell(s, &p, &base)))
            .collect()
    });
    shells_dict(py, meshes)
}

/// `edges(indices)`: the edges of triangles `indices` (a uint32 buffer, three per
/// triangle, as a mesh's `indices`), as Blender keeps them: `(edge_verts, corner_edges)`,
/// an (E, 2) int32 array of vertex pairs, each edge once, and a (len(indices),) int32 array,
/// corner `c`'s edge (to the next corner of its triangle). The GIL is released while Rust
/// works.
#[pyfunction]
fn edges<'py>(
    py: Python<'py>,
    indices: pyo3::buffer::PyBuffer<u32>,
) -> PyResult<Bound<'py, PyTuple>> {
    let idx = indices.to_vec(py)?;
    if !idx.len().is_multiple_of(3) {
        return Err(value_error(format!(
            "invalid indices: {} is not three a triangle",
            idx.len()
        )));
    }
    let (e, c) = py.detach(|| {
        // The scratch of the last call (a handler asks every frame), or new where another
        // thread holds it.
        static KEPT: Kept<(), crate::mesh::EdgeScratch, 1> = Kept::new();
        let mut scratch = KEPT.take(&()).unwrap_or_default();
        let found = crate::mesh::triangle_edges(&mut scratch, &idx);
        KEPT.keep((), scratch);
        found
    });
    let e: Vec<u32> = bytemuck::allocation::cast_vec(e);
    PyTuple::new(
        py,
        [
            array(py, ArrayData::U32(Arc::new(e)), "int32", 2)?,
            array(py, ArrayData::U32(Arc::new(c)), "int32", 1)?,
        ],
    )
}

/// The base sphere of `p`'s kind and segment count, kept for the next call with the same
/// ones: a frame handler asks for the same sphere every frame, and need not make it
/// (directions, texture coordinates, triangles) again each time.
fn base_sphere(p: &Params) -> Arc<BaseSphere> {
    static LAST: Kept<(crate::SphereKind, u32), Arc<BaseSphere>, 1> = Kept::new();
    LAST.shared((p.sphere, p.segments), || {
        Arc::new(BaseSphere::new(p.sphere, p.segments))
    })
}

/// `shell` for `p` over `base`, as `shells::build` builds it, with the buffers the last
/// build of `shell` left (the clouds' cut scratch: its edge maps, flags and renumbering,
/// which a fresh build would allocate and grow again every frame). A build that finds
/// them taken by another thread's uses new ones.
fn build_shell(shell: Shell, p: &Params, base: &BaseSphere) -> Mesh {
    static KEPT: Kept<Shell, shells::ShellBuffers, { Shell::COUNT }> = Kept::new();
    let mut buffers = KEPT.take(&shell).unwrap_or_default();
    shells::build_into(shell, p, base, &mut buffers);
    let mesh = buffers.take_mesh();
    KEPT.keep(shell, buffers);
    mesh
}

/// `frame_time(params, frame, fps=DEFAULT_FPS)`: the time tau of animation frame `frame` (from
/// 0 at `params.time`): `time + 4 frame / fps`, as `planet export --animate` computes it.
#[pyfunction(name = "frame_time")]
#[pyo3(signature = (params, frame, fps = crate::animation::DEFAULT_FPS as f64))]
fn frame_time_of(params: Option<&Bound<'_, PyAny>>, frame: f64, fps: f64) -> PyResult<f32> {
    let p = frame_params(&given_params(params)?, frame, fps).map_err(value_error)?;
    Ok(p.time)
}

/// `frame(params, frame, fps=DEFAULT_FPS)`: the moving shells of animation frame `frame` (the
/// water and clouds, and a drifting gas giant's ground),
/// exactly as frame `frame` of `planet export --animate` (same parameters, same fps), as a
/// dict of meshes keyed by name in `ANIMATED` order. The GIL is released while Rust builds
/// them, side by side.
#[pyfunction]
#[pyo3(signature = (params, frame, fps = crate::animation::DEFAULT_FPS as f64))]
fn frame<'py>(
    py: Python<'py>,
    params: Option<&Bound<'py, PyAny>>,
    frame: f64,
    fps: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let p = frame_params(&params_of(params)?, frame, fps).map_err(value_error)?;
    let meshes: Vec<(Shell, Mesh)> = py.detach(|| {
        let base = base_sphere(&p);
        let moving: Vec<Shell> = p.moving_shells().iter().collect();
        moving
            .par_iter()
            .filter(|&&shell| p.shells().has(shell))
            .map(|&shell| (shell, build_shell(shell, &p, &base)))
            .collect()
    });
    shells_dict(py, meshes)
}

/// `export(params=None, out="out", format="glb", texture=None, light="blender")`: writes
/// the planet as `planet export` does (all files or none) and returns the paths written.
#[pyfunction]
#[pyo3(signature = (params = None, out = std::path::PathBuf::from("out"), format = "glb", texture = None, light = "blender"))]
fn export(
    py: Python<'_>,
    params: Option<&Bound<'_, PyAny>>,
    out: std::path::PathBuf,
    format: &str,
    texture: Option<u32>,
    light: &str,
) -> PyResult<Vec<std::path::PathBuf>> {
    let light = crate::export::gltf::Light::parse_arg("light", light).map_err(value_error)?;
    let p = params_of(params)?;
    let fmt = Format::parse_arg("format", format).map_err(value_error)?;
    if fmt == Format::Blend {
        return Err(value_error(crate::ParamError::invalid(
            "format",
            format,
            "glb, gltf, obj, usd or all here: inside Blender, use the add-on; elsewhere, planet export --format blend",
        )));
    }
    if let Some(n) = texture {
        crate::bake::check_width("texture", n, &p).map_err(value_error)?;
    }
    py.detach(|| {
        let planet = Planet::build(&p, |_| {});
        let opts = ExportOptions {
            texture,
            light,
            ..ExportOptions::default()
        };
        crate::export::write_with(&planet, &p, fmt, &out, &opts)
    })
    .map_err(|e| PyOSError::new_err(e.to_string()))
}

/// `bake(params=None, width=1024)`: the ground's colour and normal maps, `width` x
/// `width / 2`, as `(color, normal)` PNG bytes, the maps `--texture` writes.
#[pyfunction]
#[pyo3(signature = (params = None, width = 1024))]
fn bake<'py>(
    py: Python<'py>,
    params: Option<&Bound<'py, PyAny>>,
    width: u32,
) -> PyResult<Bound<'py, PyTuple>> {
    let p = params_of(params)?;
    crate::bake::check_width("width", width, &p).map_err(value_error)?;
    let t = py.detach(|| {
        let base = base_sphere(&p);
        let ground = shells::build(Shell::Ground, &p, &base);
        crate::bake::bake_ground(&p, &ground, width)
    });
    PyTuple::new(
        py,
        [
            pyo3::types::PyBytes::new(py, &t.color_png),
            pyo3::types::PyBytes::new(py, &t.normal_png),
        ],
    )
}

/// `specs()`: the parameter table, one dict per parameter in panel order, in the shape of
/// the core's `SpecRow` (as JavaScript's `specs()`).
#[pyfunction]
fn specs(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    let text = serde_json::to_string(&Params::spec_rows()).expect("the table serialises");
    py.import("json")?.call_method1("loads", (text,))
}

/// `night_texture(params=None, width=1024)`: the night lights' emission map, RGB8, as bytes.
#[pyfunction]
#[pyo3(signature = (params = None, width = 1024))]
fn night_texture<'py>(
    py: Python<'py>,
    params: Option<&Bound<'py, PyAny>>,
    width: u32,
) -> PyResult<Bound<'py, pyo3::types::PyBytes>> {
    let p = params_of(params)?;
    crate::bake::check_width("width", width, &p).map_err(value_error)?;
    let texels = py.detach(|| crate::bake::bake_night(&p, width));
    Ok(pyo3::types::PyBytes::new(py, &texels))
}

/// `maps(params=None, size=1024, layout="equirect", layers=None, float32=False)`: the maps
/// `planet maps` writes, as numpy arrays keyed by file stem (H x W or H x W x 3), and
/// maps.json as a dict.
#[pyfunction]
#[pyo3(signature = (params = None, size = 1024, layout = "equirect", layers = None, float32 = false))]
fn maps<'py>(
    py: Python<'py>,
    params: Option<&Bound<'py, PyAny>>,
    size: u32,
    layout: &str,
    layers: Option<Vec<String>>,
    float32: bool,
) -> PyResult<Bound<'py, PyTuple>> {
    let p = params_of(params)?;
    let layout = layout.to_string();
    let (arrays, side) = py
        .detach(|| calls::maps(&p, size, &layout, layers.as_deref(), float32))
        .map_err(value_error)?;
    let np = py.import("numpy")?;
    let out = PyDict::new(py);
    for m in arrays {
        let dtype = m.data.dtype();
        let buf = Bound::new(py, Buffer { data: m.data })?;
        let a = np.call_method1("frombuffer", (buf, dtype))?;
        let [h, w, c] = m.shape;
        let a = if c > 1 {
            a.call_method1("reshape", ((h, w, c),))?
        } else {
            a.call_method1("reshape", ((h, w),))?
        };
        out.set_item(m.stem, a)?;
    }
    let side = py.import("json")?.call_method1("loads", (side,))?;
    PyTuple::new(py, [out.into_any(), side])
}

/// `ring_texture(params=None)`: the rings' 1024 RGBA8 texels, as bytes.
#[pyfunction]
#[pyo3(signature = (params = None))]
fn ring_texture<'py>(
    py: Python<'py>,
    params: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, pyo3::types::PyBytes>> {
    let p = params_of(params)?;
    let texels = crate::shells::rings::ring_texels(&p);
    Ok(pyo3::types::PyBytes::new(py, texels.as_flattened()))
}

/// `export_glb(params=None, light="blender")`: `planet export`'s `planet.glb`, as bytes.
#[pyfunction]
#[pyo3(signature = (params = None, light = "blender"))]
fn export_glb<'py>(
    py: Python<'py>,
    params: Option<&Bound<'py, PyAny>>,
    light: &str,
) -> PyResult<Bound<'py, pyo3::types::PyBytes>> {
    let light = crate::export::gltf::Light::parse_arg("light", light).map_err(value_error)?;
    file_bytes(py, params, crate::export::FileFormat::Glb, light)
}

/// `export_usd(params=None)`: `planet export --format usd`'s `planet.usdc`, as bytes.
#[pyfunction]
#[pyo3(signature = (params = None))]
fn export_usd<'py>(
    py: Python<'py>,
    params: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, pyo3::types::PyBytes>> {
    let light = crate::export::gltf::Light::default();
    file_bytes(py, params, crate::export::FileFormat::Usd, light)
}

fn file_bytes<'py>(
    py: Python<'py>,
    params: Option<&Bound<'py, PyAny>>,
    format: crate::export::FileFormat,
    light: crate::export::gltf::Light,
) -> PyResult<Bound<'py, pyo3::types::PyBytes>> {
    let p = params_of(params)?;
    let bytes = py
        .detach(|| crate::export::file_bytes(&p, format, light))
        .map_err(value_error)?;
    Ok(pyo3::types::PyBytes::new(py, &bytes))
}

/// `noise(kernel, coords)`: the kernel at the points of `coords` (one array-like per
/// axis), as a float32 array.
#[pyfunction]
fn noise<'py>(
    py: Python<'py>,
    kernel: &str,
    coords: Vec<Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let np = py.import("numpy")?;
    let mut axes = Vec::with_capacity(coords.len());
    for c in coords {
        let a = np.call_method1("ascontiguousarray", (c, "float32"))?;
        axes.push(pyo3::buffer::PyBuffer::<f32>::get(&a.call_method0("ravel")?)?.to_vec(py)?);
    }
    let out = py
        .detach(|| calls::noise(kernel, &axes))
        .map_err(value_error)?;
    array(py, ArrayData::F32(out), "float32", 1)
}

/// `isa()`: the instruction set the kernels run on here.
#[pyfunction]
fn isa() -> &'static str {
    crate::simd::isa().target_name()
}

/// `scene_json(params=None)`: the `scene.json` that `--format blend`'s script reads (the
/// shells' materials, the render settings, the camera and light), as JSON text: the add-on
/// builds its scene from it with the same script.
#[pyfunction]
#[pyo3(signature = (params = None, every_shell = false))]
fn scene_json(params: Option<&Bound<'_, PyAny>>, every_shell: bool) -> PyResult<String> {
    let p = params_of(params)?;
    let shells = if every_shell {
        crate::shell::ShellSet::ALL
    } else {
        p.shells()
    };
    let opts = crate::export::BlendOptions {
        blender: std::path::PathBuf::new(),
        size: crate::export::blend::DEFAULT_SIZE,
        samples: crate::export::blend::DEFAULT_SAMPLES,
    };
    Ok(serde_json::to_string(&crate::export::blend::scene_of(
        &p, &opts, None, false, shells,
    ))
    .expect("plain data serialises"))
}

/// The native module, `little_planet._native`.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyParams>()?;
    m.add_function(wrap_pyfunction!(build, m)?)?;
    m.add_function(wrap_pyfunction!(frame, m)?)?;
    m.add_function(wrap_pyfunction!(edges, m)?)?;
    m.add_function(wrap_pyfunction!(frame_time_of, m)?)?;
    m.add_function(wrap_pyfunction!(export, m)?)?;
    m.add_function(wrap_pyfunction!(bake, m)?)?;
    m.add_function(wrap_pyfunction!(ring_texture, m)?)?;
    m.add_function(wrap_pyfunction!(night_texture, m)?)?;
    m.add_function(wrap_pyfunction!(maps, m)?)?;
    m.add_function(wrap_pyfunction!(specs, m)?)?;
    m.add_function(wrap_pyfunction!(scene_json, m)?)?;
    m.add_function(wrap_pyfunction!(export_glb, m)?)?;
    m.add_function(wrap_pyfunction!(export_usd, m)?)?;
    m.add_function(wrap_pyfunction!(noise, m)?)?;
    m.add_function(wrap_pyfunction!(isa, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("DEFAULT_FPS", crate::animation::DEFAULT_FPS as f64)?;
    m.add(
        "SHELLS",
        Shell::ALL.iter().map(|s| s.name()).collect::<Vec<_>>(),
    )?;
    m.add("ANIMATED", Shell::ANIMATED.map(Shell::name).to_vec())?;
    Ok(())
}
