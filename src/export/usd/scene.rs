//! The planet as a USD layer: `/planet` (an Xform, the default prim) holds the shells as
//! Meshes `ground`, `water`, `clouds`, `atmosphere` and `sun`, the light `light` (a UsdLux
//! DistantLight), the original's camera `camera`, and their UsdPreviewSurface materials
//! under `materials`. Y is up and a unit is a metre, as in the glTF export; the parameters
//! are the layer's `customLayerData.little_planet`.
//!
//! With an animation, frame k (from 0) is time code k + 1, as Blender numbers frames: the
//! water's points, normals and extent are time-sampled over one topology, and the clouds'
//! topology is time-sampled too, since the cut changes it.

use super::layer::{Elem, Layer, Prim, Value};
use crate::animation::{Frames, MeshInfo};
use crate::bake::GroundTextures;
use crate::color::srgb_to_linear3;
use crate::export::stream::Attr;
use crate::export::{RING_TEXTURE_NAMES, TEXTURE_NAMES, texture_file};
use crate::material::phong;
use crate::mesh::Mesh;
use crate::params::Params;
use crate::planet::Planet;
use crate::scene::{CAMERA_FAR, CAMERA_FOV_Y_DEG, CAMERA_NEAR, CAMERA_POSITION, light_position};
use crate::shell::Shell;
use glam::{Mat4, Quat, Vec3};

/// The DistantLight's intensity: pi / 4. The planet needs a sun of strength pi, so that a
/// white Lambertian surface renders at `dot(n, l)`, as the original's diffuse term (see
/// `export::gltf::Light`), and Blender's USD importer makes a sun of strength 4 I of a
/// DistantLight of intensity I (measured in Blender 4.5.17, whatever the angle).
pub const LIGHT_INTENSITY: f32 = std::f32::consts::PI / BLENDER_SUN_PER_INTENSITY;

/// Blender's USD importer's sun strength per unit of DistantLight intensity (4.5.17).
pub const BLENDER_SUN_PER_INTENSITY: f32 = 4.0;

/// The camera's aperture (both sides: the `.blend`'s render is square), in USD's tenths of
/// a scene unit; the focal length follows from the original's vertical field of view.
pub const CAMERA_APERTURE: f32 = 24.0;

/// The root prim's name.
pub const ROOT: &str = "planet";

/// The layer of `planet` (with `frames`, its animation; with `textures`, the ground's baked
/// maps, which the caller writes beside the file under [`texture_file`]'s names).
pub fn layer<'a>(
    planet: &'a Planet,
    params: &Params,
    frames: Option<&'a Frames>,
    textures: Option<&GroundTextures>,
) -> Layer<'a> {
    let mut root = Prim::new(ROOT, "Xform");
    root.metadata
        .push(("kind", Value::Token("component".into())));
    for (shell, mesh) in planet.iter() {
        let animated = frames.filter(|f| f.info_of(shell).is_some());
        let mut prim = match animated {
            Some(f) => frames_mesh(shell, f),
            None => still_mesh(shell, mesh),
        };
        mesh_common(&mut prim, shell, params);
        if shell.at_light() {
            let t = light_position(params).map(f64::from);
            prim.attr("xformOp:translate", "double3", Value::Vec3d(t));
            prim.uniform(
                "xformOpOrder",
                "token[]",
                Value::TokenArray(vec!["xformOp:translate".into()]),
            );
        }
        root.children.push(prim);
    }
    root.children.push(light(light_position(params)));
    root.children.push(camera());
    let mut materials = Prim::new("materials", "Scope");
    for (shell, _) in planet.iter() {
        let maps = textures.filter(|_| shell == Shell::Ground).is_some();
        materials.children.push(material(shell, params, maps));
    }
    root.children.push(materials);

    let mut metadata = vec![
        ("defaultPrim", Value::Token(ROOT.into())),
        (
            "documentation",
            Value::String(concat!("little-planet ", env!("CARGO_PKG_VERSION")).into()),
        ),
        ("upAxis", Value::Token("Y".into())),
        ("metersPerUnit", Value::Double(1.0)),
        (
            "customLayerData",
            Value::Dictionary(vec![("little_planet".into(), params_dictionary(params))]),
        ),
    ];
    if let Some(f) = frames {
        let fps = f64::from(f.animation.fps);
        metadata.push(("timeCodesPerSecond", Value::Double(fps)));
        metadata.push(("framesPerSecond", Value::Double(fps)));
        metadata.push(("startTimeCode", Value::Double(time_code(0))));
        let last = f.animation.frame_count() - 1;
        metadata.push(("endTimeCode", Value::Double(time_code(last))));
    }
    Layer {
        metadata,
        prims: vec![root],
    }
}

/// The time code of frame `k` (from 0).
pub fn time_code(k: usize) -> f64 {
    (k + crate::animation::FIRST_FRAME) as f64
}

fn params_dictionary(params: &Params) -> Value<'static> {
    let entries = params
        .to_toml_table()
        .into_iter()
        .map(|(k, v)| {
            let v = match v {
                toml::Value::Float(f) => Value::Double(f),
                toml::Value::Integer(i) => Value::Int64(i),
                toml::Value::Boolean(b) => Value::Bool(b),
                toml::Value::String(s) => Value::String(s),
                other => Value::String(other.to_string()),
            };
            (k, v)
        })
        .collect();
    Value::Dictionary(entries)
}

fn vertex_primvar<'a>(prim: &mut Prim<'a>, name: &str, type_name: &'static str, v: Value<'a>) {
    prim.attr_with(
        name,
        type_name,
        vec![
            ("default", v),
            ("interpolation", Value::Token("vertex".into())),
        ],
    );
}

fn extent(lo: [f32; 3], hi: [f32; 3]) -> Value<'static> {
    Value::array(Elem::Vec3f, vec![lo, hi])
}

fn face_counts(triangles: usize) -> Value<'static> {
    Value::array(Elem::Int, vec![3i32; triangles])
}

/// A shell's mesh as it is.
fn still_mesh(shell: Shell, m: &Mesh) -> Prim<'_> {
    let mut prim = Prim::new(shell.name(), "Mesh");
    let (lo, hi) = if m.vertex_count() > 0 {
        m.bounds()
    } else {
        ([0.0; 3], [0.0; 3])
    };
    prim.attr("extent", "float3[]", extent(lo, hi));
    prim.attr("faceVertexCounts", "int[]", face_counts(m.triangle_count()));
    let indices: &[u32] = &m.indices;
    prim.attr(
        "faceVertexIndices",
        "int[]",
        Value::array(Elem::Int, indices),
    );
    let normals: &[[f32; 3]] = &m.normals;
    vertex_primvar(
        &mut prim,
        "normals",
        "normal3f[]",
        Value::array(Elem::Vec3f, normals),
    );
    let points: &[[f32; 3]] = &m.positions;
    prim.attr("points", "point3f[]", Value::array(Elem::Vec3f, points));
    if let Some(c) = &m.colors {
        let c: &[[f32; 3]] = c;
        vertex_primvar(
            &mut prim,
            "primvars:displayColor",
            "color3f[]",
            Value::array(Elem::Vec3f, c),
        );
    }
    if let Some(uv) = &m.texcoords {
        let uv: &[[f32; 2]] = uv;
        vertex_primvar(
            &mut prim,
            "primvars:st",
            "texCoord2f[]",
            Value::array(Elem::Vec2f, uv),
        );
    }
    prim
}

/// An animated shell: its frames as time samples, built when written.
fn frames_mesh(shell: Shell, f: &Frames) -> Prim<'_> {
    let mut prim = Prim::new(shell.name(), "Mesh");
    let info: Vec<MeshInfo> = f
        .info_of(shell)
        .expect("an animated shell")
        .copied()
        .collect();
    let samples = |attr: Attr, elem: Elem, count: &dyn Fn(&MeshInfo) -> usize| {
        let s = info
            .iter()
            .enumerate()
            .map(|(k, i)| (time_code(k), Value::frame(elem, count(i), shell, k, attr)))
            .collect();
        vec![("timeSamples", Value::Samples(s))]
    };
    let extents = info
        .iter()
        .enumerate()
        .map(|(k, i)| {
            let (lo, hi) = if i.vertices > 0 {
                i.bounds
            } else {
                ([0.0; 3], [0.0; 3])
            };
            (time_code(k), extent(lo, hi))
        })
        .collect();
    prim.attr_with(
        "extent",
        "float3[]",
        vec![("timeSamples", Value::Samples(extents))],
    );
    // A shell whose every frame is on the base sphere's topology (the water, unless flat)
    // writes its triangles and texture coordinates once.
    let shared = info.iter().all(|i| i.base_topology);
    if shared {
        let indices: &[u32] = &f.base.indices;
        prim.attr("faceVertexCounts", "int[]", face_counts(indices.len() / 3));
        prim.attr(
            "faceVertexIndices",
            "int[]",
            Value::array(Elem::Int, indices),
        );
    } else {
        let counts = samples(Attr::FaceCounts, Elem::Int, &|i| i.indices / 3);
        prim.attr_with("faceVertexCounts", "int[]", counts);
        let width = crate::export::gltf::IndexWidth::U32;
        let indices = samples(Attr::Indices(width), Elem::Int, &|i| i.indices);
        prim.attr_with("faceVertexIndices", "int[]", indices);
    }
    let mut normals = samples(Attr::Normals, Elem::Vec3f, &|i| i.vertices);
    normals.push(("interpolation", Value::Token("vertex".into())));
    prim.attr_with("normals", "normal3f[]", normals);
    let points = samples(Attr::Positions, Elem::Vec3f, &|i| i.vertices);
    prim.attr_with("points", "point3f[]", points);
    if info.iter().any(|i| i.colors) {
        let mut c = samples(Attr::Colors, Elem::Vec3f, &|i| i.vertices);
        c.push(("interpolation", Value::Token("vertex".into())));
        prim.attr_with("primvars:displayColor", "color3f[]", c);
    }
    if info.iter().any(|i| i.texcoords) {
        let mut st = match (shared, f.base.uv.as_ref()) {
            (true, Some(uv)) => {
                let uv: &[[f32; 2]] = uv;
                vec![("default", Value::array(Elem::Vec2f, uv))]
            }
            _ => samples(Attr::St, Elem::Vec2f, &|i| i.vertices),
        };
        st.push(("interpolation", Value::Token("vertex".into())));
        prim.attr_with("primvars:st", "texCoord2f[]", st);
    }
    prim
}

/// What every shell's Mesh has besides its geometry: a constant display colour and
/// opacity where it has no vertex colours, no subdivision, its material.
fn mesh_common(prim: &mut Prim<'_>, shell: Shell, params: &Params) {
    let m = phong(shell, params);
    if !m.colored {
        let c = vec![srgb_to_linear3(m.diffuse)];
        prim.attr_with(
            "primvars:displayColor",
            "color3f[]",
            vec![
                ("default", Value::array(Elem::Vec3f, c)),
                ("interpolation", Value::Token("constant".into())),
            ],
        );
    }
    prim.attr_with(
        "primvars:displayOpacity",
        "float[]",
        vec![
            ("default", Value::array(Elem::Float, vec![m.opacity])),
            ("interpolation", Value::Token("constant".into())),
        ],
    );
    if shell.double_sided() {
        prim.uniform("doubleSided", "bool", Value::Bool(true));
    }
    prim.uniform("subdivisionScheme", "token", Value::Token("none".into()));
    prim.metadata.push((
        "apiSchemas",
        Value::PrependTokens(vec!["MaterialBindingAPI".into()]),
    ));
    prim.rel("material:binding", material_path(shell));
}

fn material_path(shell: Shell) -> String {
    format!("/{ROOT}/materials/{shell}")
}

/// The light: a DistantLight shining from `L` towards the origin (its local -Z).
fn light(at: [f32; 3]) -> Prim<'static> {
    let mut prim = Prim::new("light", "DistantLight");
    let l = Vec3::from(at);
    let rot = Quat::from_rotation_arc(Vec3::NEG_Z, (-l).normalize());
    let m = Mat4::from_rotation_translation(rot, l);
    prim.attr("inputs:angle", "float", Value::Float(0.53));
    prim.attr("inputs:color", "color3f", Value::Vec3f([1.0; 3]));
    prim.attr("inputs:intensity", "float", Value::Float(LIGHT_INTENSITY));
    transform(&mut prim, m);
    prim
}

/// `m` as the prim's one transform op. USD's matrices act on row vectors, so its rows are
/// glam's columns.
fn transform(prim: &mut Prim<'_>, m: Mat4) {
    let rows = m.to_cols_array().map(f64::from);
    prim.attr("xformOp:transform", "matrix4d", Value::Matrix4d(rows));
    prim.uniform(
        "xformOpOrder",
        "token[]",
        Value::TokenArray(vec!["xformOp:transform".into()]),
    );
}

/// The original's camera at `CAMERA_POSITION`, looking along -Z at the origin.
fn camera() -> Prim<'static> {
    let mut prim = Prim::new("camera", "Camera");
    let focal = CAMERA_APERTURE / 2.0 / (CAMERA_FOV_Y_DEG.to_radians() / 2.0).tan();
    prim.attr(
        "clippingRange",
        "float2",
        Value::Vec2f([CAMERA_NEAR, CAMERA_FAR]),
    );
    prim.attr("focalLength", "float", Value::Float(focal));
    prim.attr("horizontalAperture", "float", Value::Float(CAMERA_APERTURE));
    prim.attr("projection", "token", Value::Token("perspective".into()));
    prim.attr("verticalAperture", "float", Value::Float(CAMERA_APERTURE));
    transform(
        &mut prim,
        Mat4::from_translation(Vec3::from(CAMERA_POSITION)),
    );
    prim
}

/// A shell's UsdPreviewSurface: the Phong look of `crate::material` as far as the preview
/// surface goes, as the glTF material has it. The ground takes its colour from its vertex
/// colours (`displayColor`) or, with `maps`, from the baked colour and normal maps. The
/// ground has no specular lobe (the specular workflow with a black specular colour); the
/// others have the default dielectric one, their roughness from the Phong shininess (the
/// atmosphere's yellow specular tint is not kept: the preview surface's specular colour is
/// the lobe's reflectance, not a tint). The sun is emissive.
fn material(shell: Shell, params: &Params, maps: bool) -> Prim<'static> {
    let m = phong(shell, params);
    let path = material_path(shell);
    let mut mat = Prim::new(shell.name(), "Material");
    mat.connect(
        "outputs:surface",
        "token",
        format!("{path}/surface.outputs:surface"),
    );
    let mut surface = Prim::new("surface", "Shader");
    surface.uniform("info:id", "token", Value::Token("UsdPreviewSurface".into()));
    let base = srgb_to_linear3(m.diffuse);
    let ring = shell == Shell::Rings;
    if ring {
        surface.connect(
            "inputs:diffuseColor",
            "color3f",
            format!("{path}/ring_map.outputs:rgb"),
        );
    } else if maps {
        surface.connect(
            "inputs:diffuseColor",
            "color3f",
            format!("{path}/color_map.outputs:rgb"),
        );
        surface.connect(
            "inputs:normal",
            "normal3f",
            format!("{path}/normal_map.outputs:rgb"),
        );
    } else if m.colored {
        surface.connect(
            "inputs:diffuseColor",
            "color3f",
            format!("{path}/vertex_color.outputs:result"),
        );
    } else {
        surface.attr("inputs:diffuseColor", "color3f", Value::Vec3f(base));
    }
    let glow = maps && shell == Shell::Ground && params.has_night_lights();
    if m.unlit {
        surface.attr("inputs:emissiveColor", "color3f", Value::Vec3f(base));
    } else if glow {
        surface.connect(
            "inputs:emissiveColor",
            "color3f",
            format!("{path}/emissive_map.outputs:rgb"),
        );
    }
    surface.attr("inputs:metallic", "float", Value::Float(0.0));
    if ring {
        surface.connect(
            "inputs:opacity",
            "float",
            format!("{path}/ring_map.outputs:a"),
        );
    } else {
        surface.attr("inputs:opacity", "float", Value::Float(m.opacity));
    }
    surface.attr("inputs:roughness", "float", Value::Float(m.roughness()));
    if m.shininess.is_none() && !m.unlit {
        surface.attr("inputs:specularColor", "color3f", Value::Vec3f([0.0; 3]));
        surface.attr("inputs:useSpecularWorkflow", "int", Value::Int(1));
    }
    surface.declare("outputs:surface", "token");
    mat.children.push(surface);
    if ring {
        mat.children
            .push(primvar_reader("st_reader", "float2", "st"));
        let mut map = texture(
            "ring_map",
            &texture_file(RING_TEXTURE_NAMES[0]),
            "sRGB",
            None,
            &path,
            "clamp",
        );
        map.declare("outputs:a", "float");
        mat.children.push(map);
    } else if maps {
        mat.children
            .push(primvar_reader("st_reader", "float2", "st"));
        let [color, normal] = TEXTURE_NAMES.map(texture_file);
        mat.children
            .push(texture("color_map", &color, "sRGB", None, &path, "repeat"));
        mat.children.push(texture(
            "normal_map",
            &normal,
            "raw",
            Some(([2.0, 2.0, 2.0, 1.0], [-1.0, -1.0, -1.0, 0.0])),
            &path,
            "repeat",
        ));
        if glow {
            // The night lights' baked emission at their intensity.
            let k = params.night_lights;
            mat.children.push(texture(
                "emissive_map",
                &texture_file(crate::export::EMISSIVE_TEXTURE_NAME),
                "sRGB",
                Some(([k, k, k, 1.0], [0.0; 4])),
                &path,
                "repeat",
            ));
        }
    } else if m.colored {
        mat.children
            .push(primvar_reader("vertex_color", "float3", "displayColor"));
    }
    mat
}

/// A `UsdPrimvarReader_<kind>` of primvar `varname`.
fn primvar_reader(name: &str, kind: &'static str, varname: &str) -> Prim<'static> {
    let mut reader = Prim::new(name, "Shader");
    let id = match kind {
        "float2" => "UsdPrimvarReader_float2",
        _ => "UsdPrimvarReader_float3",
    };
    reader.uniform("info:id", "token", Value::Token(id.into()));
    reader.attr("inputs:varname", "string", Value::String(varname.into()));
    reader.declare("outputs:result", kind);
    reader
}

/// A `UsdUVTexture` of `file`, read at the material's `st_reader`; `scale_bias` maps a
/// normal map's 0..1 to -1..1; `wrap_s`: around the UV sphere, `repeat`.
fn texture(
    name: &str,
    file: &str,
    color_space: &str,
    scale_bias: Option<([f32; 4], [f32; 4])>,
    material: &str,
    wrap_s: &str,
) -> Prim<'static> {
    let mut t = Prim::new(name, "Shader");
    t.uniform("info:id", "token", Value::Token("UsdUVTexture".into()));
    if let Some((_, bias)) = scale_bias {
        t.attr("inputs:bias", "float4", Value::Vec4f(bias));
    }
    t.attr("inputs:file", "asset", Value::Asset(file.into()));
    if let Some((scale, _)) = scale_bias {
        t.attr("inputs:scale", "float4", Value::Vec4f(scale));
    }
    t.attr(
        "inputs:sourceColorSpace",
        "token",
        Value::Token(color_space.into()),
    );
    t.connect(
        "inputs:st",
        "float2",
        format!("{material}/st_reader.outputs:result"),
    );
    t.attr("inputs:wrapS", "token", Value::Token(wrap_s.into()));
    t.attr("inputs:wrapT", "token", Value::Token("clamp".into()));
    t.declare("outputs:rgb", "float3");
    t
}
