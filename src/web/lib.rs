//! The planet's core for JavaScript (wasm-bindgen): the calls of the Python module, for
//! pages that draw the planet themselves (three.js, the original's engine). Parameters come
//! as a plain object of the table's keys, checked by the table: a bad value throws an
//! `Error` with the CLI's message. Shells come as typed arrays ready for a
//! `THREE.BufferGeometry`; exports as the CLI's bytes. `index.js` and `index.d.ts` (written
//! by src/web/build.sh from the table) are the package's typed front.

use js_sys::{Array, Float32Array, Object, Reflect, Uint8Array, Uint32Array};
use little_planet::animation::frame_params;
use little_planet::export::gltf::Light;
use little_planet::export::{self, ExportOptions, FileFormat};
use little_planet::keyword::Keyword;
use little_planet::params::{ParamKind, Value};
use little_planet::{Mesh, ParamError, Params, Planet, Shell};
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

/// A mesh as an object of typed arrays: `positions`, `normals` (`Float32Array`, 3 a
/// vertex), `colors` (linear RGB) and `uvs` where the shell has them, `indices`
/// (`Uint32Array`, 3 a triangle).
fn mesh_object(m: &Mesh) -> Object {
    let obj = Object::new();
    set(
        &obj,
        "positions",
        Float32Array::from(m.positions.as_flattened()),
    );
    set(
        &obj,
        "normals",
        Float32Array::from(m.normals.as_flattened()),
    );
    if let Some(c) = &m.colors {
        set(&obj, "colors", Float32Array::from(c.as_flattened()));
    }
    if let Some(uv) = &m.texcoords {
        set(&obj, "uvs", Float32Array::from(uv.as_flattened()));
    }
    set(&obj, "indices", Uint32Array::from(&m.indices[..]));
    obj
}

/// `specs()`: every parameter's row of the table, in panel order: `key`, `group`, `kind`
/// (`number`, `integer`, `color`, `keyword`), `default`, `min` and `max` (numbers),
/// `names` (keywords), `rebuilds` (the shells a change rebuilds) and `effect`.
#[wasm_bindgen]
pub fn specs() -> Array {
    let defaults = Params::default();
    Params::specs()
        .iter()
        .map(|s| {
            let obj = Object::new();
            set(&obj, "key", s.key);
            set(&obj, "group", s.group.to_string());
            let kind = match s.kind {
                ParamKind::Number => "number",
                ParamKind::Integer => "integer",
                ParamKind::Color => "color",
                ParamKind::Keyword(names) => {
                    let names: Array = names.iter().map(|n| JsValue::from(*n)).collect();
                    set(&obj, "names", names);
                    "keyword"
                }
            };
            set(&obj, "kind", kind);
            set(&obj, "default", value_of(&defaults, s.key, s.kind));
            if let Some((lo, hi)) = s.range {
                set(&obj, "min", lo);
                set(&obj, "max", hi);
            }
            let rebuilds: Array = Shell::ALL
                .iter()
                .filter(|&&sh| s.rebuilt_shells().has(sh))
                .map(|sh| JsValue::from(sh.name()))
                .collect();
            set(&obj, "rebuilds", rebuilds);
            set(&obj, "effect", s.effect);
            JsValue::from(obj)
        })
        .collect()
}

/// Parameter `key` of `p` as JavaScript holds it: a number, or a string.
fn value_of(p: &Params, key: &str, kind: ParamKind) -> JsValue {
    let text = p.value_text(key);
    match kind {
        ParamKind::Number | ParamKind::Integer => {
            JsValue::from(text.parse::<f64>().expect("a number"))
        }
        ParamKind::Color | ParamKind::Keyword(_) => JsValue::from(text),
    }
}

/// `params(values)`: every parameter, `values` set over the defaults and checked.
#[wasm_bindgen]
pub fn params(values: JsValue) -> Result<Object, JsValue> {
    let p = params_of(&values)?;
    let obj = Object::new();
    for s in Params::specs() {
        set(&obj, s.key, value_of(&p, s.key, s.kind));
    }
    Ok(obj)
}

/// `build(values)`: every shell of the planet (ground, water, clouds, atmosphere, sun), as
/// `Planet::build` and `planet export` make them.
#[wasm_bindgen]
pub fn build(values: JsValue) -> Result<Object, JsValue> {
    let p = params_of(&values)?;
    let planet = Planet::build(&p, |_| {});
    let obj = Object::new();
    for (shell, mesh) in planet.iter() {
        set(&obj, shell.name(), mesh_object(mesh));
    }
    Ok(obj)
}

/// `frame(values, k, fps = defaultFps())`: the animated shells (water, clouds) of frame `k` of `planet
/// export --animate` with these parameters at `fps` frames a second.
#[wasm_bindgen]
pub fn frame(values: JsValue, k: f64, fps: Option<f64>) -> Result<Object, JsValue> {
    let fps = fps.unwrap_or(little_planet::animation::DEFAULT_FPS as f64);
    let p = frame_params(&params_of(&values)?, k, fps).map_err(error)?;
    let base = little_planet::sphere::BaseSphere::new(p.sphere, p.segments);
    let obj = Object::new();
    for shell in Shell::ANIMATED {
        let mesh = little_planet::shells::build(shell, &p, &base);
        set(&obj, shell.name(), mesh_object(&mesh));
    }
    Ok(obj)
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
    let name = format.file().expect("a format of one file");
    let p = params_of(values)?;
    let planet = Planet::build(&p, |_| {});
    let opts = ExportOptions {
        light,
        ..ExportOptions::default()
    };
    let files = export::encode_with(&planet, &p, format.choice(), &opts).map_err(error)?;
    let file = files
        .iter()
        .find(|f| f.name == name)
        .expect("the format writes its file");
    Ok(Uint8Array::from(&file.bytes()[..]))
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

/// The kernels behind the shells, on arrays of coordinates (the simd128 batches):
/// `noise("snoise3", [x, y, z])` and likewise `snoise4`, `cnoise3`, `cnoise4`.
#[wasm_bindgen]
pub fn noise(kernel: &str, coords: Vec<Float32Array>) -> Result<Float32Array, JsValue> {
    use little_planet::noise::batch;
    let c: Vec<Vec<f32>> = coords.iter().map(|a| a.to_vec()).collect();
    let n = c.first().map_or(0, Vec::len);
    let dims = match kernel {
        "snoise3" | "cnoise3" => 3,
        "snoise4" | "cnoise4" => 4,
        _ => {
            return Err(error(ParamError::invalid(
                "kernel",
                kernel,
                "one of snoise3, snoise4, cnoise3, cnoise4",
            )));
        }
    };
    if c.len() != dims || c.iter().any(|a| a.len() != n) {
        return Err(error(format!(
            "{kernel}: {dims} arrays of coordinates of one length"
        )));
    }
    let mut out = vec![0.0f32; n];
    match kernel {
        "snoise3" => batch::snoise3_batch(&c[0], &c[1], &c[2], &mut out),
        "cnoise3" => batch::cnoise3_batch(&c[0], &c[1], &c[2], &mut out),
        "snoise4" => batch::snoise4_batch(&c[0], &c[1], &c[2], &c[3], &mut out),
        _ => batch::cnoise4_batch(&c[0], &c[1], &c[2], &c[3], &mut out),
    }
    Ok(Float32Array::from(&out[..]))
}

/// The instruction set the kernels run on here: `simd128`, or `baseline` without it.
#[wasm_bindgen]
pub fn isa() -> String {
    little_planet::simd::isa().target_name().into()
}
