//! 4D simplex noise (webgl-noise `noise4D.glsl`, Ian McEwan, Ashima Arts) and its analytic
//! gradient. The 4D ranking breaks ties with `>=` into distinct ranks, so unlike the 3D
//! function it needs no fix.

use super::common::{dot4, floor, fract, mod289, permute, taylor_inv_sqrt};

#[allow(clippy::excessive_precision)]
const F4: f32 = 0.309016994374947451;
#[allow(clippy::excessive_precision)]
const G4: [f32; 4] = [
    0.138196601125011,
    0.276393202250021,
    0.414589803375032,
    -0.447213595499958,
];
const IP: [f32; 3] = [1.0 / 294.0, 1.0 / 49.0, 1.0 / 7.0];

struct Corners {
    x: [[f32; 4]; 5],
    g: [[f32; 4]; 5],
}

#[inline(always)]
fn ge(a: f32, b: f32) -> f32 {
    if a >= b { 1.0 } else { 0.0 }
}

#[inline(always)]
fn corners(v: [f32; 4]) -> Corners {
    let s = (v[0] + (v[1] + (v[2] + v[3]))) * F4;
    let i = [
        floor(v[0] + s),
        floor(v[1] + s),
        floor(v[2] + s),
        floor(v[3] + s),
    ];
    let t = (i[0] + (i[1] + (i[2] + i[3]))) * G4[0];
    let x0 = [
        v[0] - i[0] + t,
        v[1] - i[1] + t,
        v[2] - i[2] + t,
        v[3] - i[3] + t,
    ];

    // Rank the components (ties broken by >=, giving distinct ranks 0..3).
    let is_x = [ge(x0[0], x0[1]), ge(x0[0], x0[2]), ge(x0[0], x0[3])];
    let is_yz = [ge(x0[1], x0[2]), ge(x0[1], x0[3]), ge(x0[2], x0[3])];
    let r = [
        is_x[0] + is_x[1] + is_x[2],
        1.0 - is_x[0] + is_yz[0] + is_yz[1],
        1.0 - is_x[1] + (1.0 - is_yz[0]) + is_yz[2],
        1.0 - is_x[2] + (1.0 - is_yz[1]) + (1.0 - is_yz[2]),
    ];
    let i3 = r.map(|r| r.clamp(0.0, 1.0));
    let i2 = r.map(|r| (r - 1.0).clamp(0.0, 1.0));
    let i1 = r.map(|r| (r - 2.0).clamp(0.0, 1.0));

    let sub = |o: [f32; 4], c: f32| {
        [
            x0[0] - o[0] + c,
            x0[1] - o[1] + c,
            x0[2] - o[2] + c,
            x0[3] - o[3] + c,
        ]
    };
    let x1 = sub(i1, G4[0]);
    let x2 = sub(i2, G4[1]);
    let x3 = sub(i3, G4[2]);
    let x4 = x0.map(|x| x + G4[3]);

    let ii = i.map(mod289);
    let offs = [[0.0f32; 4], i1, i2, i3, [1.0; 4]];
    let mut g = [[0.0f32; 4]; 5];
    for c in 0..5 {
        let o = offs[c];
        let h = permute(
            permute(permute(permute(ii[3] + o[3]) + ii[2] + o[2]) + ii[1] + o[1]) + ii[0] + o[0],
        );
        g[c] = gradient(h);
    }
    Corners {
        x: [x0, x1, x2, x3, x4],
        g,
    }
}

/// webgl-noise `grad4`: a point on the surface of a 4D cross-polytope, normalised.
#[inline(always)]
fn gradient(j: f32) -> [f32; 4] {
    let mut p = [0.0f32; 4];
    for k in 0..3 {
        p[k] = floor(fract(j * IP[k]) * 7.0) * IP[2] - 1.0;
    }
    p[3] = 1.5 - (p[0].abs() + (p[1].abs() + p[2].abs()));
    if p[3] < 0.0 {
        for pk in p.iter_mut().take(3) {
            let s = if *pk < 0.0 { 1.0f32 } else { 0.0 };
            *pk += s * 2.0 - 1.0;
        }
    }
    let norm = taylor_inv_sqrt(dot4(p, p));
    p.map(|c| c * norm)
}

#[inline(always)]
fn contributions(c: &Corners) -> ([f32; 5], [f32; 5], [f32; 5]) {
    let mut m = [0.0f32; 5];
    let mut m4 = [0.0f32; 5];
    let mut gx = [0.0f32; 5];
    for k in 0..5 {
        m[k] = (0.6 - dot4(c.x[k], c.x[k])).max(0.0);
        let m2 = m[k] * m[k];
        m4[k] = m2 * m2;
        gx[k] = dot4(c.g[k], c.x[k]);
    }
    (m, m4, gx)
}

/// Mesa's association of the final sum: `t3 + (t4 + (t0 + (t1 + t2)))`.
#[inline(always)]
fn sum5(t: [f32; 5]) -> f32 {
    t[3] + (t[4] + (t[0] + (t[1] + t[2])))
}

/// 4D simplex noise in about [-1, 1]. The planet passes time as the fourth coordinate.
#[inline]
pub fn snoise4(v: [f32; 4]) -> f32 {
    let c = corners(v);
    let (_, m4, gx) = contributions(&c);
    49.0 * sum5([0, 1, 2, 3, 4].map(|k| m4[k] * gx[k]))
}

/// 4D simplex noise and its analytic gradient `d snoise4 / dv` (all four components).
#[inline]
pub fn snoise4_grad(v: [f32; 4]) -> (f32, [f32; 4]) {
    let c = corners(v);
    let (m, m4, gx) = contributions(&c);
    let value = 49.0 * sum5([0, 1, 2, 3, 4].map(|k| m4[k] * gx[k]));
    let mut d = [0.0f32; 4];
    for k in 0..5 {
        let w = 8.0 * m[k] * m[k] * m[k] * gx[k];
        for a in 0..4 {
            d[a] += m4[k] * c.g[k][a] - w * c.x[k][a];
        }
    }
    (value, d.map(|d| 49.0 * d))
}
