//! The USD binary ("crate", `.usdc`) format, version 0.8.0, as Pixar's
//! `pxr/usd/sdf/crateFile.cpp` writes it and the AOUSD Core Specification 1.0 states it:
//! an 88-byte bootstrap (`PXR-USDC`, the version, the table of contents' offset), the
//! values too large to inline (written as the specs are walked), then the six structural
//! sections `TOKENS`, `STRINGS`, `FIELDS`, `FIELDSETS`, `PATHS`, `SPECS`, then the table
//! of contents.
//!
//! Choices, each a form the reader accepts: the structural sections' integers use the
//! format's delta coding (`integerCoding.cpp`) inside an LZ4 block of literals only (a
//! valid LZ4 block that needs no compressor; the sections are a few kilobytes); value
//! arrays are written uncompressed, so the meshes' bytes go into the file as they are,
//! borrowed, and an animation's frames are built as they are written
//! ([`crate::export::stream::Stream`]). Token 0 is `;-)`, as Pixar's writer has it, so no
//! property's name is token 0 (property path elements are negative token indices).

use super::layer::{Elem, Layer, Prim, Value};
use crate::export::stream::Piece;
use std::borrow::Cow;
use std::collections::HashMap;

/// The bootstrap's size: ident, version, table-of-contents offset, 8 reserved words.
const BOOTSTRAP: usize = 88;

/// The crate format's value types (`crateDataTypes.h`).
#[derive(Clone, Copy)]
#[repr(u8)]
enum Type {
    Bool = 1,
    Int = 3,
    Int64 = 5,
    Float = 8,
    Double = 9,
    String = 10,
    Token = 11,
    AssetPath = 12,
    Matrix4d = 15,
    Vec2f = 20,
    Vec3d = 23,
    Vec3f = 24,
    Vec4f = 28,
    Dictionary = 31,
    TokenListOp = 32,
    PathListOp = 34,
    TokenVector = 41,
    Specifier = 42,
    Variability = 44,
    TimeSamples = 46,
    DoubleVector = 48,
}

/// The spec types (`SdfSpecType`).
#[derive(Clone, Copy)]
enum SpecType {
    Attribute = 1,
    Prim = 6,
    PseudoRoot = 7,
    Relationship = 8,
}

const ARRAY: u64 = 1 << 63;
const INLINED: u64 = 1 << 62;

fn rep(ty: Type, flags: u64, payload: u64) -> u64 {
    flags | ((ty as u64) << 48) | (payload & ((1 << 48) - 1))
}

/// Indices of interned items, in first-use order.
struct Interner<T> {
    items: Vec<T>,
    index: HashMap<T, u32>,
}

impl<T: Clone + Eq + std::hash::Hash> Interner<T> {
    fn new() -> Self {
        Interner {
            items: Vec::new(),
            index: HashMap::new(),
        }
    }

    fn get(&mut self, v: &T) -> u32 {
        if let Some(&i) = self.index.get(v) {
            return i;
        }
        let i = self.items.len() as u32;
        self.items.push(v.clone());
        self.index.insert(v.clone(), i);
        i
    }
}

struct Writer<'a> {
    /// The file so far: pieces, and the bytes being gathered for the next one.
    pieces: Vec<Piece<'a>>,
    pending: Vec<u8>,
    len: usize,
    tokens: Interner<String>,
    strings: Interner<u32>,
    paths: Interner<String>,
    /// Per path: its parent's index and whether it is a property.
    path_parent: Vec<Option<(u32, bool)>>,
    fields: Interner<(u32, u64)>,
    fieldsets: Vec<u32>,
    /// Path, field set, spec type.
    specs: Vec<(u32, u32, u32)>,
}

/// The `.usdc` of `layer`: the bootstrap and the pieces of the file after it (the frames'
/// attributes among them, to be built when written).
pub(crate) fn encode(layer: Layer<'_>) -> (Vec<u8>, Vec<Piece<'_>>) {
    let mut w = Writer {
        pieces: Vec::new(),
        pending: Vec::new(),
        len: BOOTSTRAP,
        tokens: Interner::new(),
        strings: Interner::new(),
        paths: Interner::new(),
        path_parent: Vec::new(),
        fields: Interner::new(),
        fieldsets: Vec::new(),
        specs: Vec::new(),
    };
    w.tokens.get(&";-)".to_string());
    w.path("/", None, false);
    let mut fields = Vec::new();
    for (name, value) in layer.metadata {
        fields.push((name.to_string(), value));
    }
    let names: Vec<String> = layer.prims.iter().map(|p| p.name.clone()).collect();
    fields.push(("primChildren".into(), Value::TokenVector(names)));
    w.spec(0, SpecType::PseudoRoot, fields);
    for prim in layer.prims {
        w.prim(0, "", prim);
    }
    let toc = w.sections();
    let mut head = Vec::with_capacity(BOOTSTRAP);
    head.extend_from_slice(b"PXR-USDC");
    head.extend_from_slice(&[0, 8, 0, 0, 0, 0, 0, 0]);
    head.extend_from_slice(&(toc as u64).to_le_bytes());
    head.resize(BOOTSTRAP, 0);
    w.flush();
    (head, w.pieces)
}

impl<'a> Writer<'a> {
    fn pos(&self) -> usize {
        self.len
    }

    fn bytes(&mut self, b: &[u8]) {
        self.pending.extend_from_slice(b);
        self.len += b.len();
    }

    fn u64(&mut self, v: u64) {
        self.bytes(&v.to_le_bytes());
    }

    fn u32(&mut self, v: u32) {
        self.bytes(&v.to_le_bytes());
    }

    fn flush(&mut self) {
        if !self.pending.is_empty() {
            let b = std::mem::take(&mut self.pending);
            self.pieces.push(Piece::Bytes(Cow::Owned(b)));
        }
    }

    /// A piece of `len` bytes that is not gathered: borrowed mesh data or a frame's.
    fn piece(&mut self, piece: Piece<'a>, len: usize) {
        self.flush();
        self.pieces.push(piece);
        self.len += len;
    }

    fn token(&mut self, t: &str) -> u32 {
        self.tokens.get(&t.to_string())
    }

    fn string(&mut self, s: &str) -> u32 {
        let t = self.token(s);
        self.strings.get(&t)
    }

    /// Interns `path`, whose parent (interned before it) is `parent`.
    fn path(&mut self, path: &str, parent: Option<u32>, property: bool) -> u32 {
        let before = self.paths.items.len();
        let i = self.paths.get(&path.to_string());
        if self.paths.items.len() > before {
            self.path_parent.push(parent.map(|p| (p, property)));
            // The element's token, interned now so tokens come in path order.
            let element = element(path);
            self.token(element);
        }
        i
    }

    /// A path named in a value (a target or connection): an existing spec's.
    fn path_ref(&self, path: &str) -> u32 {
        *self
            .paths
            .index
            .get(path)
            .unwrap_or_else(|| panic!("the scene refers to {path}, which it does not define"))
    }

    fn spec(&mut self, path: u32, ty: SpecType, fields: Vec<(String, Value<'a>)>) {
        let set = self.fieldsets.len() as u32;
        for (name, mut value) in fields {
            let t = self.token(&name);
            let r = self.value(&mut value);
            let f = self.fields.get(&(t, r));
            self.fieldsets.push(f);
        }
        self.fieldsets.push(u32::MAX);
        self.specs.push((path, set, ty as u32));
    }

    fn prim(&mut self, parent: u32, parent_path: &str, prim: Prim<'a>) {
        let path = format!("{parent_path}/{}", prim.name);
        let me = self.path(&path, Some(parent), false);
        // Properties' and children's paths first, so that values can refer to any of them.
        let mut props = Vec::new();
        for p in &prim.properties {
            props.push(self.path(&format!("{path}.{}", p.name), Some(me), true));
        }
        let mut fields: Vec<(String, Value<'a>)> = vec![
            ("specifier".into(), Value::Def),
            ("typeName".into(), Value::Token(prim.type_name.into())),
        ];
        for (name, value) in prim.metadata {
            fields.push((name.into(), value));
        }
        if !prim.properties.is_empty() {
            let names = prim.properties.iter().map(|p| p.name.clone()).collect();
            fields.push(("properties".into(), Value::TokenVector(names)));
        }
        if !prim.children.is_empty() {
            let names = prim.children.iter().map(|c| c.name.clone()).collect();
            fields.push(("primChildren".into(), Value::TokenVector(names)));
        }
        // Children's paths are interned before this prim's values are written, since a
        // property (a material binding) may name a prim defined after it.
        self.intern_tree(me, &path, &prim.children);
        self.spec(me, SpecType::Prim, fields);
        let mut properties = prim.properties;
        self.samples_by_frame(&mut properties);
        for (p, i) in properties.into_iter().zip(props) {
            let (ty, mut fields) = match p.type_name {
                Some(t) => (
                    SpecType::Attribute,
                    vec![("typeName".to_string(), Value::Token(t.into()))],
                ),
                None => (SpecType::Relationship, Vec::new()),
            };
            fields.extend(p.fields.into_iter().map(|(n, v)| (n.to_string(), v)));
            self.spec(i, ty, fields);
        }
        for child in prim.children {
            self.prim(me, &path, child);
        }
    }

    /// Writes the data of the properties' time samples frame by frame (every attribute's
    /// sample k, then sample k + 1), so that each animation frame is built once as the
    /// stream writes it; the samples become [`Value::Written`].
    fn samples_by_frame(&mut self, properties: &mut [super::layer::Property<'a>]) {
        let longest = properties
            .iter()
            .flat_map(|p| &p.fields)
            .filter_map(|(_, v)| match v {
                Value::Samples(s) => Some(s.len()),
                _ => None,
            })
            .max()
            .unwrap_or(0);
        for k in 0..longest {
            for (_, v) in properties.iter_mut().flat_map(|p| p.fields.iter_mut()) {
                if let Value::Samples(s) = v
                    && let Some((_, sample)) = s.get_mut(k)
                {
                    let r = self.value(sample);
                    *sample = Value::Written(r);
                }
            }
        }
    }

    /// Interns the paths of `prims` (under `parent`) and of all their descendants and
    /// properties, in the order [`Writer::prim`] visits them.
    fn intern_tree(&mut self, parent: u32, parent_path: &str, prims: &[Prim<'a>]) {
        for c in prims {
            let path = format!("{parent_path}/{}", c.name);
            let me = self.path(&path, Some(parent), false);
            for p in &c.properties {
                self.path(&format!("{path}.{}", p.name), Some(me), true);
            }
            self.intern_tree(me, &path, &c.children);
        }
    }

    /// Writes what `v` needs outside its value rep; returns the rep. An owned array's
    /// bytes move into the file's pieces (`v` keeps an empty one).
    fn value(&mut self, v: &mut Value<'a>) -> u64 {
        let inline = |ty, payload| rep(ty, INLINED, payload);
        match v {
            Value::Bool(b) => inline(Type::Bool, *b as u64),
            Value::Int(i) => inline(Type::Int, *i as u32 as u64),
            Value::Float(f) => inline(Type::Float, f.to_bits() as u64),
            Value::Token(t) => inline(Type::Token, self.token(t) as u64),
            Value::String(s) => inline(Type::String, self.string(s) as u64),
            Value::Asset(a) => inline(Type::AssetPath, self.token(a) as u64),
            Value::Def => inline(Type::Specifier, 0),
            Value::Written(r) => *r,
            Value::Uniform => inline(Type::Variability, 1),
            Value::Int64(i) => self.scalar(Type::Int64, &i.to_le_bytes()),
            Value::Double(d) => self.scalar(Type::Double, &d.to_le_bytes()),
            Value::Vec2f(v) => self.scalar(Type::Vec2f, &floats(v)),
            Value::Vec3f(v) => self.scalar(Type::Vec3f, &floats(v)),
            Value::Vec3d(v) => self.scalar(Type::Vec3d, &doubles(v)),
            Value::Vec4f(v) => self.scalar(Type::Vec4f, &floats(v)),
            Value::Matrix4d(m) => self.scalar(Type::Matrix4d, &doubles(m)),
            Value::TokenArray(ts) | Value::TokenVector(ts) => {
                let ids: Vec<u32> = ts.iter().map(|t| self.token(t)).collect();
                let at = self.pos();
                self.u64(ids.len() as u64);
                ids.into_iter().for_each(|i| self.u32(i));
                match v {
                    Value::TokenArray(_) => rep(Type::Token, ARRAY, at as u64),
                    _ => rep(Type::TokenVector, 0, at as u64),
                }
            }
            Value::PrependTokens(ts) => {
                let ids: Vec<u32> = ts.iter().map(|t| self.token(t)).collect();
                self.list_op(Type::TokenListOp, 32, &ids)
            }
            Value::Paths(ps) => {
                let ids: Vec<u32> = ps.iter().map(|p| self.path_ref(p)).collect();
                // Explicit (1) with explicit items (2).
                self.list_op(Type::PathListOp, 1 | 2, &ids)
            }
            Value::Array { elem, count, data } => self.array(*elem, *count, data),
            Value::Dictionary(entries) => {
                // The entries' data first; then the count and, per entry, its key and its
                // value as a recursive value: an offset to its rep (the next word), the rep.
                let reps: Vec<u64> = entries.iter_mut().map(|(_, v)| self.value(v)).collect();
                let at = self.pos();
                self.u64(entries.len() as u64);
                for ((key, _), r) in entries.iter().zip(reps) {
                    let k = self.string(key);
                    self.u32(k);
                    self.u64(8);
                    self.u64(r);
                }
                rep(Type::Dictionary, 0, at as u64)
            }
            Value::Samples(samples) => {
                // The samples' own data first; then the times (a recursive value), and
                // the values' reps after an offset to them.
                let reps: Vec<u64> = samples.iter_mut().map(|(_, v)| self.value(v)).collect();
                let at = self.pos();
                let times: Vec<f64> = samples.iter().map(|(t, _)| *t).collect();
                self.u64(8 + 8 + 8 * times.len() as u64);
                let times_at = self.pos();
                self.u64(times.len() as u64);
                times.iter().for_each(|t| self.bytes(&t.to_le_bytes()));
                self.u64(rep(Type::DoubleVector, 0, times_at as u64));
                self.u64(8);
                self.u64(reps.len() as u64);
                reps.into_iter().for_each(|r| self.u64(r));
                rep(Type::TimeSamples, 0, at as u64)
            }
        }
    }

    /// A value that is not inlined: its bytes at the current position.
    fn scalar(&mut self, ty: Type, bytes: &[u8]) -> u64 {
        let at = self.pos();
        self.bytes(bytes);
        rep(ty, 0, at as u64)
    }

    fn list_op(&mut self, ty: Type, header: u8, items: &[u32]) -> u64 {
        let at = self.pos();
        self.bytes(&[header]);
        self.u64(items.len() as u64);
        items.iter().for_each(|&i| self.u32(i));
        rep(ty, 0, at as u64)
    }

    fn array(&mut self, elem: Elem, count: usize, data: &mut Piece<'a>) -> u64 {
        let ty = match elem {
            Elem::Int => Type::Int,
            Elem::Float => Type::Float,
            Elem::Vec2f => Type::Vec2f,
            Elem::Vec3f => Type::Vec3f,
        };
        if count == 0 {
            // As Pixar's writer has it: an empty array is a rep with no data.
            return rep(ty, ARRAY, 0);
        }
        let at = self.pos();
        self.u64(count as u64);
        let len = count * elem.size();
        // An array's bytes, borrowed or owned, or frame `k`'s attribute, made when written.
        match data {
            Piece::Bytes(b) => {
                debug_assert_eq!(b.len(), len);
                self.piece(Piece::Bytes(std::mem::take(b)), len);
            }
            &mut Piece::Frame { shell, k, attr } => {
                self.piece(Piece::Frame { shell, k, attr }, len)
            }
        }
        rep(ty, ARRAY, at as u64)
    }

    /// The structural sections and the table of contents; returns the latter's offset.
    fn sections(&mut self) -> usize {
        let mut toc: Vec<(&str, usize, usize)> = Vec::new();
        // TOKENS: count, then the null-terminated names, compressed.
        let start = self.pos();
        let mut names = Vec::new();
        for t in &self.tokens.items {
            names.extend_from_slice(t.as_bytes());
            names.push(0);
        }
        self.u64(self.tokens.items.len() as u64);
        self.u64(names.len() as u64);
        self.compressed(&names);
        toc.push(("TOKENS", start, self.pos() - start));
        // STRINGS: their tokens.
        let start = self.pos();
        let strings = std::mem::take(&mut self.strings.items);
        self.u64(strings.len() as u64);
        strings.iter().for_each(|&s| self.u32(s));
        toc.push(("STRINGS", start, self.pos() - start));
        // FIELDS: the names' tokens (coded), then the reps (compressed).
        let start = self.pos();
        let fields = std::mem::take(&mut self.fields.items);
        self.u64(fields.len() as u64);
        let names: Vec<i64> = fields.iter().map(|f| f.0 as i64).collect();
        self.ints(&names, 4);
        let reps: Vec<u8> = fields.iter().flat_map(|f| f.1.to_le_bytes()).collect();
        self.compressed(&reps);
        toc.push(("FIELDS", start, self.pos() - start));
        // FIELDSETS: field indices, each set ended by u32::MAX.
        let start = self.pos();
        let sets: Vec<i64> = self.fieldsets.iter().map(|&f| f as i64).collect();
        self.u64(sets.len() as u64);
        self.ints(&sets, 4);
        toc.push(("FIELDSETS", start, self.pos() - start));
        // PATHS: the path tree, depth first.
        let start = self.pos();
        let (indices, elements, jumps) = self.path_tree();
        self.u64(self.paths.items.len() as u64);
        self.u64(indices.len() as u64);
        self.ints(&indices, 4);
        self.ints(&elements, 4);
        self.ints(&jumps, 4);
        toc.push(("PATHS", start, self.pos() - start));
        // SPECS: path, field set and type of each spec.
        let start = self.pos();
        let specs = std::mem::take(&mut self.specs);
        self.u64(specs.len() as u64);
        for column in 0..3 {
            let values: Vec<i64> = specs
                .iter()
                .map(|s| [s.0, s.1, s.2][column] as i64)
                .collect();
            self.ints(&values, 4);
        }
        toc.push(("SPECS", start, self.pos() - start));
        let at = self.pos();
        self.u64(toc.len() as u64);
        for (name, start, size) in toc {
            let mut n = [0u8; 16];
            n[..name.len()].copy_from_slice(name.as_bytes());
            self.bytes(&n);
            self.u64(start as u64);
            self.u64(size as u64);
        }
        at
    }

    /// The path tree in depth-first order: each path's index, its element's token
    /// (negative for a property), and its jump (-2 leaf, -1 child only, 0 sibling only,
    /// else the distance to its next sibling, the child following it).
    fn path_tree(&self) -> (Vec<i64>, Vec<i64>, Vec<i64>) {
        let n = self.paths.items.len();
        let mut children: Vec<Vec<u32>> = vec![Vec::new(); n];
        for (i, p) in self.path_parent.iter().enumerate() {
            if let Some((parent, _)) = p {
                children[*parent as usize].push(i as u32);
            }
        }
        let mut out = (Vec::new(), Vec::new(), Vec::new());
        self.emit(0, &children, false, &mut out);
        out
    }

    fn emit(
        &self,
        i: u32,
        children: &[Vec<u32>],
        sibling: bool,
        out: &mut (Vec<i64>, Vec<i64>, Vec<i64>),
    ) {
        let me = out.0.len();
        out.0.push(i as i64);
        let element = match self.path_parent[i as usize] {
            None => 0,
            Some((_, property)) => {
                let t = self.tokens.index[element(&self.paths.items[i as usize])] as i64;
                if property { -t } else { t }
            }
        };
        out.1.push(element);
        out.2.push(0);
        let kids = &children[i as usize];
        for (j, &k) in kids.iter().enumerate() {
            self.emit(k, children, j + 1 < kids.len(), out);
        }
        let has_child = !kids.is_empty();
        out.2[me] = match (has_child, sibling) {
            (true, true) => (out.0.len() - me) as i64,
            (true, false) => -1,
            (false, true) => 0,
            (false, false) => -2,
        };
    }

    /// Integers in the format's delta coding (`integerCoding.cpp`), compressed.
    fn ints(&mut self, values: &[i64], width: usize) {
        let coded = code_ints(values, width);
        self.compressed(&coded);
    }

    /// `data` as `TfFastCompression` writes it: its size, then one chunk (0) of LZ4.
    fn compressed(&mut self, data: &[u8]) {
        let block = lz4_literals(data);
        self.u64(1 + block.len() as u64);
        self.bytes(&[0]);
        self.bytes(&block);
    }
}

/// The last element of a path: a prim's name or a property's.
fn element(path: &str) -> &str {
    if path == "/" {
        return "";
    }
    let last = path.rsplit('/').next().unwrap_or("");
    last.rsplit_once('.').map_or(last, |(_, p)| p)
}

fn floats(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|f| f.to_le_bytes()).collect()
}

fn doubles(v: &[f64]) -> Vec<u8> {
    v.iter().flat_map(|f| f.to_le_bytes()).collect()
}

/// The crate format's integer coding, for integers `width` bytes wide (4 or 8): the most
/// common delta, two bits per integer (0: the common delta, 1, 2, 3: a delta of a
/// quarter, half or the full width follows), then the deltas.
fn code_ints(values: &[i64], width: usize) -> Vec<u8> {
    if values.is_empty() {
        return Vec::new();
    }
    let mut deltas = Vec::with_capacity(values.len());
    let mut prev = 0i64;
    for &v in values {
        let d = if width == 4 {
            (v as i32).wrapping_sub(prev as i32) as i64
        } else {
            v.wrapping_sub(prev)
        };
        deltas.push(d);
        prev = v;
    }
    let mut counts: HashMap<i64, usize> = HashMap::new();
    for &d in &deltas {
        *counts.entry(d).or_default() += 1;
    }
    let common = counts
        .into_iter()
        .max_by_key(|&(d, c)| (c, std::cmp::Reverse(d)))
        .map_or(0, |(d, _)| d);
    let fits = |d: i64, bytes: usize| {
        let bits = 8 * bytes as u32;
        d >= -(1i64 << (bits - 1)) && d < (1i64 << (bits - 1))
    };
    let mut out = Vec::new();
    out.extend_from_slice(&common.to_le_bytes()[..width]);
    let mut codes = vec![0u8; (values.len() * 2).div_ceil(8)];
    let mut tail = Vec::new();
    for (i, &d) in deltas.iter().enumerate() {
        let code = if d == common {
            0
        } else if fits(d, width / 4) {
            1
        } else if fits(d, width / 2) {
            2
        } else {
            3
        };
        codes[i / 4] |= code << (2 * (i % 4));
        let bytes = [0, width / 4, width / 2, width][code as usize];
        tail.extend_from_slice(&d.to_le_bytes()[..bytes]);
    }
    out.extend_from_slice(&codes);
    out.extend_from_slice(&tail);
    out
}

/// An LZ4 block that holds `data` as literals only: a valid block for any LZ4 decoder.
fn lz4_literals(data: &[u8]) -> Vec<u8> {
    let n = data.len();
    let mut out = Vec::with_capacity(n + n / 255 + 2);
    out.push((n.min(15) as u8) << 4);
    if n >= 15 {
        let mut rest = n - 15;
        while rest >= 255 {
            out.push(255);
            rest -= 255;
        }
        out.push(rest as u8);
    }
    out.extend_from_slice(data);
    out
}

#[cfg(test)]
mod tests {
    use super::{code_ints, lz4_literals};

    /// Pixar's own example of the crate format's integer coding (`integerCoding.cpp`):
    /// [123, 124, 125, 100125, 100125, 100126, 100126] codes as the common delta 1, the codes
    /// 01 00 00 11 01 00 01, then int8(123) int32(100000) int8(0) int8(0).
    #[test]
    fn integers_code_as_pixars_example() {
        let values = [123, 124, 125, 100125, 100125, 100126, 100126];
        let mut want = 1i32.to_le_bytes().to_vec();
        want.extend([0b1100_0001, 0b0001_0001]);
        want.push(123);
        want.extend(100000i32.to_le_bytes());
        want.extend([0, 0]);
        assert_eq!(code_ints(&values, 4), want);
        // An LZ4 block of literals: the token's high nibble and the length's extra bytes.
        assert_eq!(lz4_literals(b"abc"), b"\x30abc");
        let long = vec![7u8; 15 + 255 + 3];
        let block = lz4_literals(&long);
        assert_eq!(&block[..3], &[0xf0, 255, 3]);
        assert_eq!(&block[3..], &long[..]);
    }
}
