//! 3D simplex noise (webgl-noise `noise3D.glsl`, Ian McEwan, Ashima Arts) and its analytic
//! gradient.
//!
//! The original's corner ordering breaks down where `x0.x == x0.y == x0.z` (every line
//! parallel to (1,1,1) through a lattice point, so every lattice point and the main
//! diagonal; stegu/webgl-noise#13). There all three `>=` comparisons hold and the simplex
//! picked is not one containing the point, so the value jumps (up to about 0.73; on the
//! planet a spike at both poles). [`snoise3`] breaks that triple tie, and only it: where
//! all three comparisons hold it takes the third as false (`x0.z > x0.x`), so the corner
//! order is x before y before z and the noise is continuous there. Everywhere else,
//! pairwise ties included (two components equal: a point on a simplex face, where this
//! noise jumps, and where a UV sphere puts whole meridians), it is bit-identical to
//! [`snoise3_webgl`], the unmodified original, which the reference test uses to show
//! bit-exactness on every row of `noise_snoise3.csv`; on the file's exact-integer rows
//! (its only rows in the tie set) the fixed function gives the continuous value instead of
//! the file's.

use super::common::{
    HASH_INPUTS, c, dot3, hash_table, mod289, permute, permute_add, taylor_inv_sqrt,
};
use crate::simd::{Real, lanes::arr};
use std::sync::LazyLock;

const C_X: f32 = 1.0 / 6.0;
const C_Y: f32 = 1.0 / 3.0;
#[allow(clippy::excessive_precision)]
const N7: f32 = 0.142857142857;

/// The corner gradients by last hash input (see `common::hash_table`).
static GRADIENTS: LazyLock<[[f32; 4]; HASH_INPUTS]> = LazyLock::new(|| hash_table(gradient::<f32>));

/// Offsets from the four simplex corners and the corners' normalised gradients.
struct Corners<R> {
    x: [[R; 3]; 4],
    g: [[R; 3]; 4],
}

/// The skewed cell of `v` and the offset `x0` from its first corner.
#[inline(always)]
fn cell<R: Real>(v: [R; 3]) -> ([R; 3], [R; 3]) {
    let s = (v[0] + (v[1] + v[2])) * c(C_Y);
    let i = [(v[0] + s).floor(), (v[1] + s).floor(), (v[2] + s).floor()];
    let t = (i[0] + (i[1] + i[2])) * c(C_X);
    let x0 = [v[0] - i[0] + t, v[1] - i[1] + t, v[2] - i[2] + t];
    (i, x0)
}

/// `g = step(x0.yzx, x0.xyz)`; with `TIE_FIX`, the third comparison false on the triple
/// tie. All three hold only there (`x >= y >= z >= x`), so `gz (1 - gx gy)` changes `gz`
/// on the triple tie and nowhere else (the products of 0s and 1s are exact).
#[inline(always)]
fn rank<R: Real, const TIE_FIX: bool>(x0: [R; 3]) -> [R; 3] {
    let (gx, gy, gz) = (x0[0].ge(x0[1]), x0[1].ge(x0[2]), x0[2].ge(x0[0]));
    let gz = if TIE_FIX {
        gz * (c::<R>(1.0) - gx * gy)
    } else {
        gz
    };
    [gx, gy, gz]
}

#[inline(always)]
fn corners<R: Real, const TIE_FIX: bool>(v: [R; 3]) -> Corners<R> {
    let (i, x0) = cell(v);
    let [gx, gy, gz] = rank::<R, TIE_FIX>(x0);
    let one = c::<R>(1.0);
    let (lx, ly, lz) = (one - gx, one - gy, one - gz);
    let i1 = [gx.min(lz), gy.min(lx), gz.min(ly)];
    let i2 = [gx.max(lz), gy.max(lx), gz.max(ly)];

    // Hash the corners: permute(permute(permute(i.z + o.z) + i.y + o.y) + i.x + o.x) for
    // the corner offsets o = 0, i1, i2, 1. The z level has only two distinct inputs, so
    // corners 1 and 2 pick theirs; adding a zero offset (corner 0) is left out, which
    // changes no bit (the sums are never -0).
    let ii = [mod289(i[0]), mod289(i[1]), mod289(i[2])];
    let pz = [permute(ii[2]), permute(ii[2] + one)];
    let hz = [
        pz[0],
        i1[2].select(pz[1], pz[0]),
        i2[2].select(pz[1], pz[0]),
        pz[1],
    ];
    // Each level adds i + o to the last level's hash, as h + (i + o) (the sums are exact
    // integers, so their order changes no bit), and `permute_add` adds the next level's
    // i + o beside the quotient: a single addition between two levels, on the chain every
    // sample waits for.
    let iy = offset_sums(ii[1], [i1[1], i2[1]]);
    // The last level, permute(h + i.x + o.x) and its gradient: a table read at index
    // h + (i.x + 1) + o.x, or, in the computed variant (`simd::variant`), the computation
    // the table holds.
    let ix = offset_sums(
        if R::TABLE_GRADIENTS {
            ii[0] + one
        } else {
            ii[0]
        },
        [i1[0], i2[0]],
    );
    let hx: [R; 4] = arr!(4, |k| permute_add(hz[k] + iy[k], ix[k]));
    let g = if R::TABLE_GRADIENTS {
        let t = &*GRADIENTS;
        [
            hx[0].lookup(t),
            hx[1].lookup(t),
            hx[2].lookup(t),
            hx[3].lookup(t),
        ]
    } else {
        [
            gradient(permute(hx[0])),
            gradient(permute(hx[1])),
            gradient(permute(hx[2])),
            gradient(permute(hx[3])),
        ]
    };
    // The offsets from the other corners, after the hash: fewer vectors live across it
    // (on SSE's 16 registers, 7% fewer instructions a sample, most of them spills).
    let cx = c::<R>(C_X);
    let cy = c::<R>(C_Y);
    let x1 = [x0[0] - i1[0] + cx, x0[1] - i1[1] + cx, x0[2] - i1[2] + cx];
    let x2 = [x0[0] - i2[0] + cy, x0[1] - i2[1] + cy, x0[2] - i2[2] + cy];
    let half = c::<R>(0.5);
    let x3 = [x0[0] - half, x0[1] - half, x0[2] - half];
    Corners {
        x: [x0, x1, x2, x3],
        g,
    }
}

/// `i + o` for the four corners' offsets `0, o[0], o[1], 1` on one axis.
#[inline(always)]
fn offset_sums<R: Real>(i: R, o: [R; 2]) -> [R; 4] {
    [i, i + o[0], i + o[1], i + c(1.0)]
}

/// The gradient of hash `h`: a point of a 7x7 grid on the octahedron, normalised.
#[inline(always)]
fn gradient<R: Real>(h: R) -> [R; 3] {
    let n7 = c::<R>(N7);
    let ns_x = c::<R>(N7 * 2.0);
    let ns_y = c::<R>(N7 * 0.5 - 1.0);
    // h, j, xq and yq are integers below 2^9: the products and differences among them
    // are exact (so fused), and the original's floor of the integer yq is left out.
    let j = (h * n7 * n7).floor().mul_add_exact(c(-49.0), h);
    let xq = (j * n7).floor();
    let yq = xq.mul_add_exact(c(-7.0), j);
    let gx = xq * ns_x + ns_y;
    let gy = yq * ns_x + ns_y;
    let gz = c::<R>(1.0) - gx.abs() - gy.abs();
    // The original adds (2 floor(g) + 1) * sh, sh = -step(gz, 0): it subtracts
    // 2 floor(g) + 1 where gz <= 0 and adds -0 (a no-op: g is never -0) elsewhere.
    let outside = c::<R>(0.0).ge(gz);
    let fold = |g: R| g - g.floor().mul_add_exact(c(2.0), c(1.0));
    let gx = outside.select(fold(gx), gx);
    let gy = outside.select(fold(gy), gy);
    let g = [gx, gy, gz];
    let norm = taylor_inv_sqrt(dot3(g, g));
    [gx * norm, gy * norm, gz * norm]
}

#[inline(always)]
fn value<R: Real>(k: &Corners<R>) -> R {
    let t: [R; 4] = arr!(4, |i| {
        let m = (c::<R>(0.6) - dot3(k.x[i], k.x[i])).max(c(0.0));
        let m2 = m * m;
        m2 * m2 * dot3(k.g[i], k.x[i])
    });
    c::<R>(42.0) * (t[0] + (t[1] + (t[2] + t[3])))
}

#[inline(always)]
fn value_grad<R: Real>(k: &Corners<R>) -> (R, [R; 3]) {
    let zero = c::<R>(0.0);
    let mut t = [zero; 4];
    let mut d = [zero; 3];
    for i in 0..4 {
        let x = k.x[i];
        let g = k.g[i];
        let m = (c::<R>(0.6) - dot3(x, x)).max(zero);
        let m2 = m * m;
        let m4 = m2 * m2;
        let gx = dot3(g, x);
        t[i] = m4 * gx;
        // d/dx [m^4 (g.x)] = m^4 g - 8 m^3 (g.x) x
        let w = c::<R>(8.0) * m2 * m * gx;
        for a in 0..3 {
            d[a] = d[a] + (m4 * g[a] - w * x[a]);
        }
    }
    let k42 = c::<R>(42.0);
    (
        k42 * (t[0] + (t[1] + (t[2] + t[3]))),
        [k42 * d[0], k42 * d[1], k42 * d[2]],
    )
}

/// 3D simplex noise over any [`Real`] (the batch paths use it on lanes).
#[inline(always)]
pub fn snoise3_r<R: Real>(v: [R; 3]) -> R {
    value(&corners::<R, true>(v))
}

/// 3D simplex noise and its gradient over any [`Real`].
#[inline(always)]
pub fn snoise3_grad_r<R: Real>(v: [R; 3]) -> (R, [R; 3]) {
    value_grad(&corners::<R, true>(v))
}

/// 3D simplex noise in about [-1, 1], continuous everywhere (the tie fix described above).
#[inline]
pub fn snoise3(v: [f32; 3]) -> f32 {
    snoise3_r(v)
}

/// 3D simplex noise and its analytic gradient `d snoise3 / dv`, in one evaluation.
#[inline]
pub fn snoise3_grad(v: [f32; 3]) -> (f32, [f32; 3]) {
    snoise3_grad_r(v)
}

/// The unmodified original `snoise(vec3)`, including its tie defect. Only for comparing
/// with the reference data; the planet uses [`snoise3`].
pub fn snoise3_webgl(v: [f32; 3]) -> f32 {
    value(&corners::<f32, false>(v))
}

/// The simplex of the (tie-fixed) lattice that contains `v`: its skewed cell and the
/// corner order. The noise is smooth inside a simplex and jumps by up to about 3e-3 across
/// its faces (the kernels reach squared distance 0.6, past the simplex), so a finite
/// difference is only meaningful between points with the same simplex.
pub fn snoise3_simplex(v: [f32; 3]) -> ([f32; 3], [f32; 3]) {
    let (i, x0) = cell(v);
    (i, rank::<f32, true>(x0))
}
