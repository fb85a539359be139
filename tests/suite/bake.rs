//! The baked ground textures (`src/bake.rs`): each texel is the formula at its surface
//! point, and the normal map, decoded in the frame a renderer rebuilds, gives the exact
//! normal where the mesh's own normals cannot.

use glam::Vec3;
use little_planet::Shell;
use little_planet::bake::{
    GroundTextures, bake_ground, decode_normal, tangent_basis_at, tangents, texel_uv, uv_direction,
};
use little_planet::shells::{GroundField, PLANET_RADIUS, RadialField, build, exact_normal};
use little_planet::sphere::{BaseSphere, uv_cell_triangles, uv_sphere};
use little_planet::{Mesh, Params};

fn ground(segments: u32) -> (Params, Mesh) {
    let params = Params {
        segments,
        ..Params::default()
    };
    let base = BaseSphere::new(params.sphere, segments);
    let mesh = build(Shell::Ground, &params, &base);
    (params, mesh)
}

#[test]
fn the_cell_lookup_names_the_cells_triangles() {
    let (w, h) = (12u32, 7u32);
    let s = uv_sphere(w, h);
    let uv = s.uv.as_ref().unwrap();
    for row in 0..h {
        for column in 0..w {
            for tri in uv_cell_triangles(w, h, row, column).into_iter().flatten() {
                for k in 0..3 {
                    let c = uv[s.indices[(tri * 3 + k) as usize] as usize];
                    let (x, y) = (c[0] * w as f32, (1.0 - c[1]) * h as f32);
                    assert!(
                        x >= column as f32 - 1e-4
                            && x <= column as f32 + 1.0 + 1e-4
                            && y >= row as f32 - 1e-4
                            && y <= row as f32 + 1.0 + 1e-4,
                        "triangle {tri} of cell ({row}, {column}) has a corner at ({x}, {y})"
                    );
                }
            }
        }
    }
    // Every triangle belongs to exactly one cell.
    let mut seen = vec![0; s.indices.len() / 3];
    for row in 0..h {
        for column in 0..w {
            for tri in uv_cell_triangles(w, h, row, column).into_iter().flatten() {
                seen[tri as usize] += 1;
            }
        }
    }
    assert!(seen.iter().all(|&n| n == 1));
}

#[test]
fn tangents_are_unit_orthogonal_and_point_east_with_b_north() {
    let (_, mesh) = ground(32);
    let t = tangents(&mesh);
    for (i, tg) in t.iter().enumerate() {
        let n = Vec3::from(mesh.normals[i]);
        let tv = Vec3::new(tg[0], tg[1], tg[2]);
        let p = Vec3::from(mesh.positions[i]);
        // Away from the poles: the tangent points east (d/du of the sphere), the bitangent
        // north (d/dt), as far as the terrain tilts them.
        if p.y.abs() > 0.9 * p.length() {
            continue;
        }
        assert!(
            (tv.length() - 1.0).abs() < 1e-3 && tv.dot(n).abs() < 1e-3,
            "{i}: {tv}"
        );
        assert_eq!(tg[3].abs(), 1.0);
        let dir = p.normalize();
        let east = Vec3::Y.cross(dir).normalize();
        let north = (Vec3::Y - dir * dir.y).normalize();
        let b = n.cross(tv) * tg[3];
        assert!(tv.dot(east) > 0.0, "{i}: tangent {tv} against east {east}");
        assert!(
            b.dot(north) > 0.0,
            "{i}: bitangent {b} against north {north}"
        );
    }
}

/// The exact normal and displaced point of the ground at texture coordinate (u, t).
fn exact_at(params: &Params, u: f64, t: f64) -> (Vec3, [f32; 3]) {
    let field = GroundField::new(params);
    let n = uv_direction(u, t);
    let p = n.map(|c| c * PLANET_RADIUS);
    let s = field.sample(p);
    let q = [0, 1, 2].map(|k| p[k] + n[k] * s.d);
    (Vec3::from(exact_normal(n, PLANET_RADIUS, s.d, s.grad)), q)
}

fn angle_deg(a: Vec3, b: Vec3) -> f64 {
    (a.normalize().dot(b.normalize()).clamp(-1.0, 1.0) as f64)
        .acos()
        .to_degrees()
}

/// Mean and 95th percentile of the shading error, degrees, over every `step`-th texel:
/// with the normal map, and with the mesh's interpolated normal alone.
fn accuracy(params: &Params, mesh: &Mesh, tex: &GroundTextures, step: u32) -> [(f64, f64); 2] {
    let tg = tangents(mesh);
    let (mut with, mut without) = (Vec::new(), Vec::new());
    for y in (0..tex.height).step_by(step as usize) {
        for x in (0..tex.width).step_by(step as usize) {
            let (u, t) = texel_uv(x, y, tex.width, tex.height);
            if !(0.02..=0.98).contains(&t) {
                continue; // the pole fans: a texel there spans many triangles
            }
            let basis = tangent_basis_at(mesh, &tg, params.segments, u, t);
            let i = (y * tex.width + x) as usize * 3;
            let texel = [tex.normal[i], tex.normal[i + 1], tex.normal[i + 2]];
            let (exact, _) = exact_at(params, u, t);
            with.push(angle_deg(decode_normal(basis, texel), exact));
            without.push(angle_deg(basis.z_axis, exact));
        }
    }
    [with, without].map(|mut v| {
        v.sort_by(f64::total_cmp);
        (
            v.iter().sum::<f64>() / v.len() as f64,
            v[v.len() * 95 / 100],
        )
    })
}

#[test]
fn the_normal_map_gives_the_exact_normal_on_a_coarse_mesh() {
    for (segments, size) in [(32, 2048), (64, 2048), (256, 2048)] {
        let (params, mesh) = ground(segments);
        let tex = bake_ground(&params, &mesh, size);
        let [(mean, p95), (mean0, p950)] = accuracy(&params, &mesh, &tex, 7);
        eprintln!(
            "{segments} segments, {size} map: with the map {mean:.3} mean / {p95:.3} p95 degrees; \
             the mesh's normals alone {mean0:.2} / {p950:.2}"
        );
        // The map sits at its 8-bit floor (a step of 2/255 per component is about 0.2
        // degrees) at every mesh size, below what the mesh's own normals reach.
        assert!(mean < 0.25 && p95 < 0.4, "{mean} / {p95}");
        assert!(mean < mean0, "{mean} against {mean0}");
    }
}

#[test]
fn each_colour_texel_is_the_formula_at_its_surface_point() {
    let (params, mesh) = ground(32);
    let tex = bake_ground(&params, &mesh, 64);
    let field = GroundField::new(&params);
    for (x, y) in [(0, 0), (5, 3), (31, 16), (63, 31), (40, 20)] {
        let (u, t) = texel_uv(x, y, 64, 32);
        let (_, q) = exact_at(&params, u, t);
        let n = uv_direction(u, t);
        let e = field.sample(n.map(|c| c * PLANET_RADIUS)).d;
        let want = field.color_srgb(q, e, t as f32);
        let i = (y * 64 + x) as usize * 3;
        for (c, w) in want.iter().enumerate() {
            let got = tex.color[i + c] as f32 / 255.0;
            assert!(
                (got - w.clamp(0.0, 1.0)).abs() <= 1.0 / 255.0,
                "texel ({x}, {y}) channel {c}: {got} against {w}"
            );
        }
    }
}
