//! Cutting a mesh along an iso-line of a scalar field ("marching triangles").
//!
//! Each triangle is clipped against `value >= limit` (Sutherland-Hodgman against one
//! plane in value space). Where an edge crosses the limit, the cut point is found on the
//! base sphere's great-circle arc by the Illinois variant of regula falsi (Dowell and
//! Jarratt, BIT 11, 1971) on the true field, so the cut lies on the iso-line itself rather
//! than on a linear guess. `ROOT_STEPS` = 8 was tuned on the default clouds at 96
//! segments: 4 steps left level errors up to 5e-3, 6 up to 2e-4, 8 under 3e-6. A cut point is made
//! once per edge and shared by the triangles on both sides, so the cut shell stays welded.
//! Unused vertices are dropped, in order.

use crate::mesh::{Mesh, cross, normalize, sub};
use std::collections::HashMap;

const ROOT_STEPS: usize = 8;

/// The field a mesh is cut by, evaluated at unit directions of the base sphere.
pub trait IsoSurface {
    /// The scalar the limit applies to.
    fn level(&self, dir: [f32; 3]) -> f32;
    /// The displaced position and exact normal at a direction.
    fn point(&self, dir: [f32; 3]) -> ([f32; 3], [f32; 3]);
}

fn lerp3(a: [f32; 3], b: [f32; 3], t: f32) -> [f32; 3] {
    [0, 1, 2].map(|k| a[k] + t * (b[k] - a[k]))
}

/// The parameter `t` in [0, 1] along arc `a -> b` where the field reaches `limit`, given
/// the values `va >= limit > vb` (or the other way round) at the ends.
fn root(field: &impl IsoSurface, a: [f32; 3], b: [f32; 3], va: f32, vb: f32, limit: f32) -> f32 {
    let (mut t0, mut t1) = (0.0f32, 1.0f32);
    let (mut f0, mut f1) = (va - limit, vb - limit);
    let mut side = 0;
    let mut t = f0 / (f0 - f1);
    for _ in 0..ROOT_STEPS {
        let ft = field.level(normalize(lerp3(a, b, t))) - limit;
        if ft.abs() < 1e-7 {
            break;
        }
        if (ft > 0.0) == (f0 > 0.0) {
            t0 = t;
            f0 = ft;
            if side == -1 {
                f1 /= 2.0;
            }
            side = -1;
        } else {
            t1 = t;
            f1 = ft;
            if side == 1 {
                f0 /= 2.0;
            }
            side = 1;
        }
        t = (f1 * t0 - f0 * t1) / (f1 - f0);
    }
    t.clamp(0.0, 1.0)
}

/// The part of `mesh` where `values[i] >= limit`, cut along `value = limit`. `dirs` are the
/// base sphere's directions of `mesh`'s vertices. Cut points get the field's exact normal
/// when `exact_normals`, else the normalised interpolation of the edge's normals.
pub fn clip_above(
    mesh: &Mesh,
    dirs: &[[f32; 3]],
    values: &[f32],
    limit: f32,
    field: &impl IsoSurface,
    exact_normals: bool,
) -> Mesh {
    let inside = |i: u32| values[i as usize] >= limit;
    // Output vertices: `Old(i)` keeps vertex i, `Cut` is a new point.
    let mut out = Mesh {
        name: mesh.name.clone(),
        positions: Vec::new(),
        normals: Vec::new(),
        colors: mesh.colors.as_ref().map(|_| Vec::new()),
        texcoords: mesh.texcoords.as_ref().map(|_| Vec::new()),
        indices: Vec::new(),
        weld: mesh.weld.as_ref().map(|_| Vec::new()),
    };
    // kept[i]: vertex i's new number (NONE until used); origin[new]: its old number.
    const NONE: u32 = u32::MAX;
    let mut kept = vec![NONE; mesh.vertex_count()];
    let mut origin: Vec<u32> = Vec::new();
    let mut cuts: HashMap<(u32, u32), u32> = HashMap::new();
    let weld_of = |i: u32| mesh.weld.as_ref().map_or(i, |w| w[i as usize]);

    let keep = |i: u32, out: &mut Mesh, kept: &mut Vec<u32>, origin: &mut Vec<u32>| -> u32 {
        let k = i as usize;
        if kept[k] == NONE {
            let new = out.positions.len() as u32;
            kept[k] = new;
            origin.push(i);
            out.positions.push(mesh.positions[k]);
            out.normals.push(mesh.normals[k]);
            if let (Some(o), Some(c)) = (out.colors.as_mut(), mesh.colors.as_ref()) {
                o.push(c[k]);
            }
            if let (Some(o), Some(uv)) = (out.texcoords.as_mut(), mesh.texcoords.as_ref()) {
                o.push(uv[k]);
            }
        }
        kept[k]
    };

    let mut polygon: Vec<u32> = Vec::with_capacity(4);
    for tri in mesh.indices.chunks_exact(3) {
        let ins = [inside(tri[0]), inside(tri[1]), inside(tri[2])];
        if !ins.iter().any(|&b| b) {
            continue;
        }
        polygon.clear();
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            if ins[k] {
                polygon.push(keep(a, &mut out, &mut kept, &mut origin));
            }
            if ins[k] != ins[(k + 1) % 3] {
                // One cut per welded edge, whichever triangle reaches it first, computed
                // from the inside end towards the outside end so both sides agree.
                let (wa, wb) = (weld_of(a), weld_of(b));
                let key = (wa.min(wb), wa.max(wb));
                let (i, o) = if ins[k] { (a, b) } else { (b, a) };
                let id = *cuts.entry(key).or_insert_with(|| {
                    let (di, d_o) = (dirs[i as usize], dirs[o as usize]);
                    let (vi, vo) = (values[i as usize], values[o as usize]);
                    let t = root(field, di, d_o, vi, vo, limit);
                    let dir = normalize(lerp3(di, d_o, t));
                    let (q, n_exact) = field.point(dir);
                    let n = if exact_normals {
                        n_exact
                    } else {
                        normalize(lerp3(mesh.normals[i as usize], mesh.normals[o as usize], t))
                    };
                    let new = out.positions.len() as u32;
                    out.positions.push(q);
                    out.normals.push(n);
                    if let (Some(oc), Some(c)) = (out.colors.as_mut(), mesh.colors.as_ref()) {
                        oc.push(lerp3(c[i as usize], c[o as usize], t));
                    }
                    if let (Some(ou), Some(uv)) = (out.texcoords.as_mut(), mesh.texcoords.as_ref())
                    {
                        let (ui, uo) = (uv[i as usize], uv[o as usize]);
                        ou.push([ui[0] + t * (uo[0] - ui[0]), ui[1] + t * (uo[1] - ui[1])]);
                    }
                    origin.push(NONE);
                    new
                });
                polygon.push(id);
            }
        }
        // Fan-triangulate the clipped polygon (3 or 4 corners), skipping slivers of zero
        // area where a cut landed on a corner.
        for j in 1..polygon.len() - 1 {
            let t = [polygon[0], polygon[j], polygon[j + 1]];
            let p = t.map(|v| out.positions[v as usize]);
            let c = cross(sub(p[1], p[0]), sub(p[2], p[0]));
            if c != [0.0; 3] {
                out.indices.extend_from_slice(&t);
            }
        }
    }
    // Weld map: each kept vertex goes to the first kept vertex of its old weld class.
    if let (Some(w), Some(old)) = (out.weld.as_mut(), mesh.weld.as_ref()) {
        let mut first: HashMap<u32, u32> = HashMap::new();
        for (new, &o) in origin.iter().enumerate() {
            let new = new as u32;
            w.push(if o == NONE {
                new
            } else {
                *first.entry(old[o as usize]).or_insert(new)
            });
        }
    }
    out
}
