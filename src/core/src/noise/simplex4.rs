//! 4D simplex noise (webgl-noise `noise4D.glsl`, Ian McEwan, Ashima Arts) and its analytic
//! gradient. The 4D ranking breaks ties with `>=` into distinct ranks, so unlike the 3D
//! function it needs no fix.

use super::common::{
    HASH_INPUTS, c, dot4, fract, hash_table, mod289, permute, permute_add, taylor_inv_sqrt,
};
use crate::simd::{Real, lanes::arr};
use std::sync::LazyLock;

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

/// The corner gradients by last hash input (see `common::hash_table`).
static GRADIENTS: LazyLock<[[f32; 4]; HASH_INPUTS]> = LazyLock::new(|| hash_table(gradient::<f32>));

struct Corners<R> {
    x: [[R; 4]; 5],
    g: [[R; 4]; 5],
}

#[inline(always)]
fn corners<R: Real>(v: [R; 4]) -> Corners<R> {
    let s = (v[0] + (v[1] + (v[2] + v[3]))) * c(F4);
    let i: [R; 4] = arr!(4, |k| (v[k] + s).floor());
    let t = (i[0] + (i[1] + (i[2] + i[3]))) * c(G4[0]);
    let x0 = arr!(4, |k| v[k] - i[k] + t);

    // Rank the components (ties broken by >=, giving distinct ranks 0..3).
    let is_x = [x0[0].ge(x0[1]), x0[0].ge(x0[2]), x0[0].ge(x0[3])];
    let is_yz = [x0[1].ge(x0[2]), x0[1].ge(x0[3]), x0[2].ge(x0[3])];
    let one = c::<R>(1.0);
    let r = [
        is_x[0] + is_x[1] + is_x[2],
        one - is_x[0] + is_yz[0] + is_yz[1],
        one - is_x[1] + (one - is_yz[0]) + is_yz[2],
        one - is_x[2] + (one - is_yz[1]) + (one - is_yz[2]),
    ];
    let i3 = arr!(4, |k| clamp01::<R>(r[k]));
    let i2 = arr!(4, |k| clamp01::<R>(r[k] - one));
    let i1 = arr!(4, |k| clamp01::<R>(r[k] - c(2.0)));

    // Hash the corners: permute(permute(permute(permute(i.w + o.w) + i.z + o.z) + i.y
    // + o.y) + i.x + o.x) for the offsets o = 0, i1, i2, i3, 1. The w level has two
    // distinct inputs, which corners 1 to 3 pick from; a zero offset (corner 0) is left
    // out, which changes no bit (the sums are never -0).
    let ii: [R; 4] = arr!(4, |k| mod289(i[k]));
    let pw = [permute(ii[3]), permute(ii[3] + one)];
    let hw = [
        pw[0],
        i1[3].select(pw[1], pw[0]),
        i2[3].select(pw[1], pw[0]),
        i3[3].select(pw[1], pw[0]),
        pw[1],
    ];
    // Each level adds i + o to the last level's hash as h + (i + o) (the sums are exact
    // integers, so their order changes no bit), and `permute_add` adds the next level's
    // i + o beside the quotient: a single addition between two levels, on the chain every
    // sample waits for. The last level, permute(h + i.x + o.x), and its gradient are a
    // table read at index h + (i.x + 1) + o.x or, in the computed variant
    // (`simd::variant`), the computation the table holds.
    let iz = offset_sums(ii[2], [i1[2], i2[2], i3[2]]);
    let iy = offset_sums(ii[1], [i1[1], i2[1], i3[1]]);
    let ix = offset_sums(
        if R::TABLE_GRADIENTS {
            ii[0] + one
        } else {
            ii[0]
        },
        [i1[0], i2[0], i3[0]],
    );
    let hy = hash_level(arr!(5, |k| hw[k] + iz[k]), iy);
    let hx = hash_level(hy, ix);
    let g = if R::TABLE_GRADIENTS {
        let t = &*GRADIENTS;
        [
            hx[0].lookup(t),
            hx[1].lookup(t),
            hx[2].lookup(t),
            hx[3].lookup(t),
            hx[4].lookup(t),
        ]
    } else {
        // Written out: a closure passed to `map` may be compiled outside the instruction
        // set's function, and then every vector operation in it is a call.
        [
            gradient(permute(hx[0])),
            gradient(permute(hx[1])),
            gradient(permute(hx[2])),
            gradient(permute(hx[3])),
            gradient(permute(hx[4])),
        ]
    };
    // The offsets from the other corners, after the hash: fewer vectors live across it.
    let (g0, g1, g2) = (c::<R>(G4[0]), c::<R>(G4[1]), c::<R>(G4[2]));
    let x1 = arr!(4, |a| x0[a] - i1[a] + g0);
    let x2 = arr!(4, |a| x0[a] - i2[a] + g1);
    let x3 = arr!(4, |a| x0[a] - i3[a] + g2);
    let x4 = arr!(4, |k| x0[k] + c(G4[3]));
    Corners {
        x: [x0, x1, x2, x3, x4],
        g,
    }
}

/// One level of the corner hash and the next level's sums: `permute(h[k]) + s[k]` for the
/// five corners.
#[inline(always)]
fn hash_level<R: Real>(h: [R; 5], s: [R; 5]) -> [R; 5] {
    arr!(5, |k| permute_add(h[k], s[k]))
}

/// `i + o` for the five corners' offsets `0, o[0], o[1], o[2], 1` on one axis.
#[inline(always)]
fn offset_sums<R: Real>(i: R, o: [R; 3]) -> [R; 5] {
    [i, i + o[0], i + o[1], i + o[2], i + c(1.0)]
}

#[inline(always)]
fn clamp01<R: Real>(x: R) -> R {
    x.max(c(0.0)).min(c(1.0))
}

/// webgl-noise `grad4`: a point on the surface of a 4D cross-polytope, normalised.
///
/// `j` is a hash, an integer in 0..=288, which keeps the original's bits with less work:
/// `j / 294 < 1`, so its `fract` is itself; and `p.xyz = floor(..) / 7 - 1` is always
/// negative (the floor is 0..=6), so the original's `p.xyz += (2 s.xyz - 1) s.w` with
/// `s = p < 0` adds 1 where `p.w < 0` and 0 elsewhere.
#[inline(always)]
fn gradient<R: Real>(j: R) -> [R; 4] {
    let one = c::<R>(1.0);
    let seven = c::<R>(7.0);
    let cell = |f: R| (f * seven).floor() * c(IP[2]) - one;
    let p = [
        cell(j * c(IP[0])),
        cell(fract(j * c(IP[1]))),
        cell(fract(j * c(IP[2]))),
    ];
    let pw = c::<R>(1.5) - (p[0].abs() + (p[1].abs() + p[2].abs()));
    let inside = pw.ge(c(0.0));
    let p = [
        inside.select(p[0], p[0] + one),
        inside.select(p[1], p[1] + one),
        inside.select(p[2], p[2] + one),
        pw,
    ];
    let norm = taylor_inv_sqrt(dot4(p, p));
    arr!(4, |k| p[k] * norm)
}

/// `(m, m^4, g.x)` of each corner.
#[inline(always)]
fn contributions<R: Real>(k: &Corners<R>) -> ([R; 5], [R; 5], [R; 5]) {
    let m = arr!(5, |i| (c::<R>(0.6) - dot4(k.x[i], k.x[i])).max(c(0.0)));
    let m4 = arr!(5, |k| {
        let m2 = m[k] * m[k];
        m2 * m2
    });
    let gx = arr!(5, |i| dot4(k.g[i], k.x[i]));
    (m, m4, gx)
}

/// Mesa's association of the final sum: `t3 + (t4 + (t0 + (t1 + t2)))`.
#[inline(always)]
fn sum5<R: Real>(t: [R; 5]) -> R {
    t[3] + (t[4] + (t[0] + (t[1] + t[2])))
}

/// 4D simplex noise over any [`Real`].
#[inline(always)]
pub fn snoise4_r<R: Real>(v: [R; 4]) -> R {
    let k = corners(v);
    let (_, m4, gx) = contributions(&k);
    c::<R>(49.0) * sum5(arr!(5, |i| m4[i] * gx[i]))
}

/// 4D simplex noise and its gradient over any [`Real`].
#[inline(always)]
pub fn snoise4_grad_r<R: Real>(v: [R; 4]) -> (R, [R; 4]) {
    let k = corners(v);
    let (m, m4, gx) = contributions(&k);
    let k49 = c::<R>(49.0);
    let value = k49 * sum5(arr!(5, |i| m4[i] * gx[i]));
    let mut d = [c::<R>(0.0); 4];
    for i in 0..5 {
        let w = c::<R>(8.0) * m[i] * m[i] * m[i] * gx[i];
        for a in 0..4 {
            d[a] = d[a] + (m4[i] * k.g[i][a] - w * k.x[i][a]);
        }
    }
    (value, arr!(4, |k| k49 * d[k]))
}

/// A bound on the remainder of [`snoise4`]'s first-order Taylor expansion in its first
/// three coordinates (the fourth, time, held): for `u = c + d`,
/// `|snoise4(u) - snoise4(c) - grad(c) . d| <= quadratic |d|^2 + linear |d| + constant`,
/// `grad` the first three components of [`snoise4_grad`].
///
/// Derivation: the noise is `49 sum m_i^4 (g_i . x_i)` over the five corners of the
/// simplex holding the point, `m = max(0.6 - |x|^2, 0)`, `|g| <= 1`. The same sum over every
/// lattice point in reach, `F`, is smooth; a term's Hessian has norm at most
/// `r m^2 (24 m + 48 r^2)` (`r = |x|`), and the largest sum of those over the lattice is
/// 3.035, so `F`'s remainder is at most `49 * 3.035 / 2 |d|^2`. The noise differs from `F`
/// by the terms of lattice points in reach but outside the simplex: those are at least
/// `0.5` away squared (`m <= 0.1`), at most 2, summing to at most `49 * 6.97e-5` in value
/// and `49 * 4.06e-3` in gradient, once at each end. The sums are maxima over 4 million
/// random points; the constants below add 2% to them, and `1e-5` for the f32 kernel's
/// rounding. `tests::the_taylor_bound_holds` checks the bound on random pairs; the worst
/// measured remainder is 0.6 of it.
pub const SNOISE4_TAYLOR: [f32; 3] = [
    49.0 * 3.035 / 2.0 * 1.02,
    49.0 * 4.06e-3 * 1.02,
    2.0 * 49.0 * 6.97e-5 * 1.02 + 1e-5,
];

/// 4D simplex noise in about [-1, 1]. The planet passes time as the fourth coordinate.
#[inline]
pub fn snoise4(v: [f32; 4]) -> f32 {
    snoise4_r(v)
}

/// 4D simplex noise and its analytic gradient `d snoise4 / dv` (all four components).
#[inline]
pub fn snoise4_grad(v: [f32; 4]) -> (f32, [f32; 4]) {
    snoise4_grad_r(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn xorshift(s: &mut u64) -> f32 {
        *s ^= *s << 13;
        *s ^= *s >> 7;
        *s ^= *s << 17;
        (*s >> 40) as f32 / (1u64 << 24) as f32
    }

    /// Random pairs `c`, `c + d` with `|d|` up to 0.06 (eight rows of the 1024-segment
    /// clouds): the expansion's remainder stays under [`SNOISE4_TAYLOR`].
    #[test]
    fn the_taylor_bound_holds() {
        let [q, l, k] = SNOISE4_TAYLOR;
        let mut s = 0x9e37_79b9_7f4a_7c15;
        let mut worst = 0.0f32;
        for _ in 0..400_000 {
            let c: [f32; 4] = std::array::from_fn(|_| xorshift(&mut s) * 40.0 - 20.0);
            let len = xorshift(&mut s) * 0.06;
            let u: [f32; 3] = std::array::from_fn(|_| xorshift(&mut s) - 0.5);
            let ul = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt().max(1e-6);
            let d = u.map(|x| x / ul * len);
            let (f0, g) = snoise4_grad(c);
            let f1 = snoise4([c[0] + d[0], c[1] + d[1], c[2] + d[2], c[3]]);
            let pred = f0 + g[0] * d[0] + g[1] * d[1] + g[2] * d[2];
            let bound = q * len * len + l * len + k;
            worst = worst.max((f1 - pred).abs() / bound);
        }
        assert!(worst < 1.0, "remainder reached {worst} of the bound");
        assert!(worst > 0.2, "the bound is loose: {worst}");
    }
}
