//! A USD layer as plain data: prims with their properties and metadata, the small set of
//! value types the planet's scene needs, and array values that stay borrowed from the
//! meshes, or are an animation frame's attribute built when the file is written. The
//! crate writer (`super::crate_file`) walks it; [`super::scene`] builds it.

use crate::export::stream::{Attr, Piece};
use crate::shell::Shell;
use std::borrow::Cow;

/// An array's element type: its USD type name's base and its bytes per element.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Elem {
    Int,
    Float,
    Vec2f,
    Vec3f,
}

impl Elem {
    pub fn size(self) -> usize {
        match self {
            Elem::Int | Elem::Float => 4,
            Elem::Vec2f => 8,
            Elem::Vec3f => 12,
        }
    }
}

/// The values the scene writes. Strings are tokens, strings or asset paths by their
/// variant; paths are absolute prim or property paths (`/planet/ground.points`).
pub enum Value<'a> {
    Bool(bool),
    Int(i32),
    Int64(i64),
    Float(f32),
    Double(f64),
    Token(String),
    String(String),
    Asset(String),
    /// `def` (the only specifier the scene uses).
    Def,
    /// `uniform` variability.
    Uniform,
    Vec2f([f32; 2]),
    Vec3f([f32; 3]),
    Vec3d([f64; 3]),
    Vec4f([f32; 4]),
    /// Row-major, USD's row-vector convention (translation in the last row).
    Matrix4d([f64; 16]),
    /// `token[]`.
    TokenArray(Vec<String>),
    /// An array of `count` elements.
    Array {
        elem: Elem,
        count: usize,
        data: Piece<'a>,
    },
    /// `primChildren` and `properties`: names in order.
    TokenVector(Vec<String>),
    /// `apiSchemas = prepend [...]`.
    PrependTokens(Vec<String>),
    /// Relationship targets and attribute connections: an explicit list of paths.
    Paths(Vec<String>),
    /// Custom layer data and the like.
    Dictionary(Vec<(String, Value<'a>)>),
    /// Time code, value.
    Samples(Vec<(f64, Value<'a>)>),
    /// A value already in the file: its crate value rep (the crate writer's own, for the
    /// samples it writes frame by frame).
    Written(u64),
}

impl<'a> Value<'a> {
    /// A borrowed or owned array of `elem`s given as typed values.
    pub fn array<T: bytemuck::Pod>(elem: Elem, values: impl Into<Cow<'a, [T]>>) -> Value<'a> {
        let values: Cow<'a, [T]> = values.into();
        let count = values.len() * std::mem::size_of::<T>() / elem.size();
        let data = match values {
            Cow::Borrowed(b) if cfg!(target_endian = "little") => {
                Piece::Bytes(Cow::Borrowed(bytemuck::cast_slice(b)))
            }
            v => Piece::Bytes(Cow::Owned(little_endian(bytemuck::cast_slice(&v)))),
        };
        Value::Array { elem, count, data }
    }

    /// Frame `k`'s `attr` of `shell`, `count` elements of `elem`.
    pub fn frame(elem: Elem, count: usize, shell: Shell, k: usize, attr: Attr) -> Value<'a> {
        Value::Array {
            elem,
            count,
            data: Piece::Frame { shell, k, attr },
        }
    }
}

/// 4-byte words to little-endian bytes (all the arrays' components are 4 bytes wide).
fn little_endian(words: &[u32]) -> Vec<u8> {
    words.iter().flat_map(|w| w.to_le_bytes()).collect()
}

/// A property: an attribute (a default value, time samples, or a connection) or a
/// relationship.
pub struct Property<'a> {
    pub name: String,
    /// The attribute's type name (`point3f[]`); `None` for a relationship.
    pub type_name: Option<&'static str>,
    /// Fields besides the type name: `default`, `timeSamples`, `connectionPaths`,
    /// `targetPaths`, `variability`, `interpolation`.
    pub fields: Vec<(&'static str, Value<'a>)>,
}

/// A prim (`def <type_name> "<name>"`), its metadata, properties and children.
pub struct Prim<'a> {
    pub name: String,
    pub type_name: &'static str,
    /// Metadata such as `kind` and `apiSchemas`.
    pub metadata: Vec<(&'static str, Value<'a>)>,
    pub properties: Vec<Property<'a>>,
    pub children: Vec<Prim<'a>>,
}

impl<'a> Prim<'a> {
    pub fn new(name: impl Into<String>, type_name: &'static str) -> Prim<'a> {
        Prim {
            name: name.into(),
            type_name,
            metadata: Vec::new(),
            properties: Vec::new(),
            children: Vec::new(),
        }
    }

    /// Adds an attribute with a default value.
    pub fn attr(&mut self, name: &str, type_name: &'static str, value: Value<'a>) -> &mut Self {
        self.attr_with(name, type_name, vec![("default", value)])
    }

    /// Declares an attribute without a value (a shader's output).
    pub fn declare(&mut self, name: &str, type_name: &'static str) -> &mut Self {
        self.attr_with(name, type_name, Vec::new())
    }

    /// Adds a `uniform` attribute with a default value.
    pub fn uniform(&mut self, name: &str, type_name: &'static str, value: Value<'a>) -> &mut Self {
        self.attr_with(
            name,
            type_name,
            vec![("default", value), ("variability", Value::Uniform)],
        )
    }

    /// Adds an attribute with the given fields.
    pub fn attr_with(
        &mut self,
        name: &str,
        type_name: &'static str,
        fields: Vec<(&'static str, Value<'a>)>,
    ) -> &mut Self {
        self.properties.push(Property {
            name: name.into(),
            type_name: Some(type_name),
            fields,
        });
        self
    }

    /// Adds an attribute connected to `source` (a property path).
    pub fn connect(&mut self, name: &str, type_name: &'static str, source: String) -> &mut Self {
        self.attr_with(
            name,
            type_name,
            vec![("connectionPaths", Value::Paths(vec![source]))],
        )
    }

    /// Adds a relationship targeting `target`.
    pub fn rel(&mut self, name: &str, target: String) -> &mut Self {
        self.properties.push(Property {
            name: name.into(),
            type_name: None,
            fields: vec![
                ("targetPaths", Value::Paths(vec![target])),
                ("variability", Value::Uniform),
            ],
        });
        self
    }
}

/// A layer: its metadata (on the pseudo-root) and its root prims.
pub struct Layer<'a> {
    pub metadata: Vec<(&'static str, Value<'a>)>,
    pub prims: Vec<Prim<'a>>,
}
