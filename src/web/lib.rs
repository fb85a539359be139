//! The planet's core for JavaScript (wasm-bindgen): the calls `little_planet::calls`
//! describes, for pages that draw the planet themselves (three.js, the original's engine).
//! Parameters come as a plain object of the table's keys, checked by the table: a bad value
//! throws an `Error` with the CLI's message. Shells come as typed arrays ready for a
//! `THREE.BufferGeometry`; exports as the CLI's bytes. `index.js` and `index.d.ts` (written
//! from the same description, kept in step by a unit test) are the package's typed front.

use js_sys::{Array, Float32Array, Object, Reflect, Uint8Array, Uint16Array, Uint32Array};
use little_planet::animation::frame_params;
use little_planet::calls::{self, ArrayData};
use little_planet::export::gltf::Light;
use little_planet::export::{self, FileFormat};
use little_planet::keyword::Keyword;
use little_planet::params::{Scalar, Value};
use little_planet::{Mesh, Params, Shell};
use wasm_bindgen::prelude::*;

/// A JavaScript `Error` with `e`'s message.
fn error(e: impl std::fmt::Display) -> JsValue {
    js_sys::Error::new(&e.to_string()).into()
}

/// `key` of a plain object.
fn set(obj: &Object, key: &str, value: impl Into<JsValue>) {
    Reflect::set(obj, &key.into(), &value.into()).expect("an object takes any key");
}

/// A JavaScript value as the core's [`Value`].
fn given(value: &JsValue) -> Value {
    if let Some(n) = value.as_f64() {
        return Value::Number(n);
    }
    if let Some(s) = value.as_string() {
        return Value::Text(s);
    }
    let shown = js_sys::JSON::stringify(value)
        .ok()
        .and_then(|s| s.as_string())
        .unwrap_or_else(|| "?".into());
    Value::Other(shown)
}

/// The parameters `values` gives (an object of the table's keys; `undefined` or `null` for
/// the defaults), checked by the table and against the module's memory.
fn params_of(values: &JsValue) -> Result<Params, JsValue> {
    let mut pairs = Vec::new();
    if !values.is_undefined() && !values.is_null() {
        let obj: &Object = values
            .dyn_ref()
            .filter(|_| !Array::is_array(values))
            .ok_or_else(|| error("params: an object of parameters, e.g. { seed: 7 }"))?;
        for entry in Object::entries(obj) {
            let pair: Array = entry.into();
            pairs.push((
                pair.get(0).as_string().unwrap_or_default(),
                given(&pair.get(1)),
            ));
        }
    }
    let p = Params::default().with_values(pairs).map_err(error)?;
    little_planet::memory::check(&p).map_err(error)?;
    Ok(p)
}

/// A typed array of `data`'s samples.
fn typed(data: ArrayData) -> JsValue {
    match data {
        ArrayData::U32(v) => Uint32Array::from(&v[..]).into(),
        ArrayData::F32(v) => Float32Array::from(&v[..]).into(),
        ArrayData::F32x2(v) => Float32Array::from(v.as_flattened()).into(),
        ArrayData::U8(v) => Uint8Array::from(&v[..]).into(),
        ArrayData::U16(v) => Uint16Array::from(&v[..]).into(),
    }
}

/// A mesh as an object: its `name`, and each of `calls::MESH_ARRAYS` as a typed array
/// (`Float32Array`, `Uint32Array`), absent where the shell has none.
fn mesh_object(m: Mesh) -> Object {
    let obj = Object::new();
    set(&obj, "name", m.name.as_str());
    for (a, data) in calls::mesh_arrays(m) {
        if let Some(d) = data {
            set(&obj, a.key, typed(d));
        }
    }
    obj
}

/// An object of `meshes`, keyed by shell name in their order.
fn shells_object(meshes: impl IntoIterator<Item = (Shell, Mesh)>) -> Object {
    let obj = Object::new();
    for (shell, mesh) in meshes {
        set(&obj, shell.name(), mesh_object(mesh));
    }
    obj
}

/// `specs()`: every parameter's row of the table, in panel order, in the shape of the
/// core's `SpecRow` (as Python's `specs()`).
#[wasm_bindgen]
pub fn specs() -> JsValue {
    let text = serde_json::to_string(&Params::spec_rows()).expect("the table serialises");
    js_sys::JSON::parse(&text).expect("JSON")
}

/// A parameter's value as JavaScript holds it: a number, or a string.
fn scalar(v: Scalar) -> JsValue {
    match v {
        Scalar::Number(n) => JsValue::from(n),
        Scalar::Integer(n) => JsValue::from(n as f64),
        Scalar::Text(t) => JsValue::from(t),
    }
}

/// `params(values)`: every parameter, `values` set over the defaults and checked.
#[wasm_bindgen]
pub fn params(values: JsValue) -> Result<Object, JsValue> {
    let p = params_of(&values)?;
    let obj = Object::new();
    for (key, value) in p.values() {
        set(&obj, key, scalar(value));
    }
    Ok(obj)
}

/// `build(values, shells)`: the planet's shells (all, or those named in `shells`), as
/// `planet export` makes them, keyed by name.
#[wasm_bindgen]
pub fn build(values: JsValue, shells: Option<Vec<String>>) -> Result<Object, JsValue> {
    let p = params_of(&values)?;
    let mut wanted = calls::shells_named(shells.as_deref()).map_err(error)?;
    wanted.retain(|&s| p.shells().has(s));
    let base = little_planet::sphere::BaseSphere::new(p.sphere, p.segments);
    Ok(shells_object(
        wanted
            .into_iter()
            .map(|s| (s, little_planet::shells::build(s, &p, &base))),
    ))
}

/// `frame(values, k, fps = defaultFps())`: the moving shells (water, clouds, a drifting gas
/// giant's ground) of frame `k` of `planet
/// export --animate` with these parameters at `fps` frames a second.
#[wasm_bindgen]
pub fn frame(values: JsValue, k: f64, fps: Option<f64>) -> Result<Object, JsValue> {
    let fps = fps.unwrap_or(little_planet::animation::DEFAULT_FPS as f64);
    let p = frame_params(&params_of(&values)?, k, fps).map_err(error)?;
    let base = little_planet::sphere::BaseSphere::new(p.sphere, p.segments);
    Ok(shells_object(
        p.moving_shells()
            .iter()
            .filter(|&s| p.shells().has(s))
            .map(|s| (s, little_planet::shells::build(s, &p, &base))),
    ))
}

/// `frameTime(values, k, fps = defaultFps())`: the time tau of frame `k` of `planet export
/// --animate` at `fps` frames a second, `time + 4 k / fps` (Python's `frame_time`).
#[wasm_bindgen(js_name = frameTime)]
pub fn frame_time(values: JsValue, k: f64, fps: Option<f64>) -> Result<f32, JsValue> {
    let fps = fps.unwrap_or(little_planet::animation::DEFAULT_FPS as f64);
    Ok(frame_params(&params_of(&values)?, k, fps)
        .map_err(error)?
        .time)
}

/// `defaultFps()`: the frames a second of `frame` where `fps` is omitted, `planet export
/// --fps`'s default.
#[wasm_bindgen(js_name = defaultFps)]
pub fn default_fps() -> f64 {
    little_planet::animation::DEFAULT_FPS as f64
}

/// The bytes of the one file of `format`, as `planet export` encodes it.
fn encoded(values: &JsValue, format: FileFormat, light: Light) -> Result<Uint8Array, JsValue> {
    let p = params_of(values)?;
    let bytes = export::file_bytes(&p, format, light).map_err(error)?;
    Ok(Uint8Array::from(&bytes[..]))
}

/// `exportGlb(values, light = "blender")`: `planet export`'s `planet.glb`, byte for byte;
/// `light` as `--light` (`viewer` for three.js and the web's viewers).
#[wasm_bindgen(js_name = exportGlb)]
pub fn export_glb(values: JsValue, light: Option<String>) -> Result<Uint8Array, JsValue> {
    let light = match light.as_deref() {
        None => Light::default(),
        Some(l) => Light::parse_arg("light", l).map_err(error)?,
    };
    encoded(&values, FileFormat::Glb, light)
}

/// `exportUsd(values)`: `planet export --format usd`'s `planet.usdc`, byte for byte.
#[wasm_bindgen(js_name = exportUsd)]
pub fn export_usd(values: JsValue) -> Result<Uint8Array, JsValue> {
    encoded(&values, FileFormat::Usd, Light::default())
}

/// `toml(values)`: the `planet.toml` every export writes beside its files.
#[wasm_bindgen]
pub fn toml(values: JsValue) -> Result<String, JsValue> {
    Ok(params_of(&values)?.to_toml_string())
}

/// `noise(kernel, coords)`: the kernels behind the shells on arrays of coordinates (the
/// simd128 batches), `noise("snoise3", [x, y, z])` and likewise `snoise4`, `cnoise3`,
/// `cnoise4`.
#[wasm_bindgen]
pub fn noise(kernel: &str, coords: Vec<Float32Array>) -> Result<Float32Array, JsValue> {
    let c: Vec<Vec<f32>> = coords.iter().map(|a| a.to_vec()).collect();
    let out = calls::noise(kernel, &c).map_err(error)?;
    Ok(Float32Array::from(&out[..]))
}

/// `bake(values, width = 1024)`: the ground's colour and normal maps, `width` x
/// `width / 2`, as `[color, normal]` PNG bytes: the maps `--texture` writes.
#[wasm_bindgen]
pub fn bake(values: JsValue, width: Option<u32>) -> Result<Array, JsValue> {
    let width = width.unwrap_or(1024);
    let p = params_of(&values)?;
    little_planet::bake::check_width("width", width, &p).map_err(error)?;
    let base = little_planet::sphere::BaseSphere::new(p.sphere, p.segments);
    let ground = little_planet::shells::build(Shell::Ground, &p, &base);
    let t = little_planet::bake::bake_ground(&p, &ground, width);
    Ok([t.color_png, t.normal_png]
        .iter()
        .map(|png| JsValue::from(Uint8Array::from(&png[..])))
        .collect())
}

/// `nightTexture(values, width = 1024)`: the night lights' emission map, RGB8 texels, row
/// 0 north: the pixels of the exports' `ground_emissive.png`.
#[wasm_bindgen(js_name = nightTexture)]
pub fn night_texture(values: JsValue, width: Option<u32>) -> Result<Uint8Array, JsValue> {
    let width = width.unwrap_or(1024);
    let p = params_of(&values)?;
    little_planet::bake::check_width("width", width, &p).map_err(error)?;
    Ok(Uint8Array::from(
        &little_planet::bake::bake_night(&p, width)[..],
    ))
}

/// `maps(values, size = 1024, layout = "equirect", layers, float32 = false)`: the maps
/// `planet maps` writes, as typed arrays keyed by file stem (rows from the top, RGB
/// interleaved), and maps.json's contents.
#[wasm_bindgen]
pub fn maps(
    values: JsValue,
    size: Option<u32>,
    layout: Option<String>,
    layers: Option<Vec<String>>,
    float32: Option<bool>,
) -> Result<Array, JsValue> {
    let p = params_of(&values)?;
    let (arrays, side) = calls::maps(
        &p,
        size.unwrap_or(1024),
        layout.as_deref().unwrap_or("equirect"),
        layers.as_deref(),
        float32.unwrap_or(false),
    )
    .map_err(error)?;
    let obj = Object::new();
    for m in arrays {
        set(&obj, &m.stem, typed(m.data));
    }
    let side = js_sys::JSON::parse(&side).map_err(|_| error("maps.json did not parse"))?;
    Ok([JsValue::from(obj), side].into_iter().collect())
}

/// `ringTexture(values)`: the rings' 1024 RGBA8 texels, the pixels of the exports'
/// `rings.png`.
#[wasm_bindgen(js_name = ringTexture)]
pub fn ring_texture(values: JsValue) -> Result<Uint8Array, JsValue> {
    let p = params_of(&values)?;
    let texels = little_planet::shells::rings::ring_texels(&p);
    Ok(Uint8Array::from(texels.as_flattened()))
}

/// `shells()`: the shells in export order.
#[wasm_bindgen]
pub fn shells() -> Vec<String> {
    Shell::ALL.iter().map(|s| s.name().to_string()).collect()
}

/// `animated()`: the shells that move with time, which `frame` builds.
#[wasm_bindgen]
pub fn animated() -> Vec<String> {
    Shell::ANIMATED
        .iter()
        .map(|s| s.name().to_string())
        .collect()
}

/// The instruction set the kernels run on here: `simd128`, or `baseline` without it.
#[wasm_bindgen]
pub fn isa() -> String {
    little_planet::simd::isa().target_name().into()
}
