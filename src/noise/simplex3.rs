//! 3D simplex noise (webgl-noise `noise3D.glsl`, Ian McEwan, Ashima Arts) and its analytic
//! gradient.
//!
//! The original's corner ordering breaks down where `x0.x == x0.y == x0.z` (every line
//! parallel to (1,1,1) through a lattice point, so every lattice point and the main
//! diagonal; stegu/webgl-noise#13). There all three `>=` comparisons hold and the simplex
//! picked is not one containing the point, so the value jumps (up to about 0.73; on the
//! planet a spike at both poles). [`snoise3`] breaks the tie consistently by making the
//! third comparison strict (`x0.z > x0.x`), so the corner order is a total order with ties
//! going x before y before z, and the noise is continuous. Off the tie set it is
//! bit-identical to [`snoise3_webgl`], the unmodified original, which the reference test
//! uses to show bit-exactness on every row of `noise_snoise3.csv`; on the exact-integer rows
//! of that file the fixed function gives the continuous value 0 instead of the file's.

use super::common::{dot3, floor, mod289, permute, taylor_inv_sqrt};

const C_X: f32 = 1.0 / 6.0;
const C_Y: f32 = 1.0 / 3.0;
#[allow(clippy::excessive_precision)]
const N7: f32 = 0.142857142857;

/// Offsets from the four simplex corners and the corners' normalised gradients.
struct Corners {
    x: [[f32; 3]; 4],
    g: [[f32; 3]; 4],
}

#[inline(always)]
fn corners<const TIE_FIX: bool>(v: [f32; 3]) -> Corners {
    // Skew to the simplex lattice, find the cell and the first corner's offset.
    let s = (v[0] + (v[1] + v[2])) * C_Y;
    let i = [floor(v[0] + s), floor(v[1] + s), floor(v[2] + s)];
    let t = (i[0] + (i[1] + i[2])) * C_X;
    let x0 = [v[0] - i[0] + t, v[1] - i[1] + t, v[2] - i[2] + t];

    // Rank the components: g = step(x0.yzx, x0.xyz), l = 1 - g.
    let gx = if x0[0] >= x0[1] { 1.0f32 } else { 0.0 };
    let gy = if x0[1] >= x0[2] { 1.0f32 } else { 0.0 };
    let gz = if TIE_FIX {
        if x0[2] > x0[0] { 1.0f32 } else { 0.0 }
    } else if x0[2] >= x0[0] {
        1.0f32
    } else {
        0.0
    };
    let (lx, ly, lz) = (1.0 - gx, 1.0 - gy, 1.0 - gz);
    let i1 = [gx.min(lz), gy.min(lx), gz.min(ly)];
    let i2 = [gx.max(lz), gy.max(lx), gz.max(ly)];

    let x1 = [
        x0[0] - i1[0] + C_X,
        x0[1] - i1[1] + C_X,
        x0[2] - i1[2] + C_X,
    ];
    let x2 = [
        x0[0] - i2[0] + C_Y,
        x0[1] - i2[1] + C_Y,
        x0[2] - i2[2] + C_Y,
    ];
    let x3 = [x0[0] - 0.5, x0[1] - 0.5, x0[2] - 0.5];

    // Hash the corners.
    let ii = [mod289(i[0]), mod289(i[1]), mod289(i[2])];
    let offs = [[0.0f32; 3], i1, i2, [1.0; 3]];
    let mut g = [[0.0f32; 3]; 4];
    for c in 0..4 {
        let o = offs[c];
        let h = permute(permute(permute(ii[2] + o[2]) + ii[1] + o[1]) + ii[0] + o[0]);
        g[c] = gradient(h);
    }
    Corners {
        x: [x0, x1, x2, x3],
        g,
    }
}

/// The gradient of hash `h`: a point of a 7x7 grid on the octahedron, normalised.
#[inline(always)]
fn gradient(h: f32) -> [f32; 3] {
    let ns_x = N7 * 2.0;
    let ns_y = N7 * 0.5 - 1.0;
    let j = h - 49.0 * floor(h * N7 * N7);
    let xq = floor(j * N7);
    let yq = floor(j - 7.0 * xq);
    let mut gx = xq * ns_x + ns_y;
    let mut gy = yq * ns_x + ns_y;
    let gz = 1.0 - gx.abs() - gy.abs();
    let sh = if gz <= 0.0 { -1.0f32 } else { -0.0 };
    gx += (floor(gx) * 2.0 + 1.0) * sh;
    gy += (floor(gy) * 2.0 + 1.0) * sh;
    let g = [gx, gy, gz];
    let norm = taylor_inv_sqrt(dot3(g, g));
    [gx * norm, gy * norm, gz * norm]
}

#[inline(always)]
fn value(c: &Corners) -> f32 {
    let mut t = [0.0f32; 4];
    for k in 0..4 {
        let m = (0.6 - dot3(c.x[k], c.x[k])).max(0.0);
        let m2 = m * m;
        t[k] = m2 * m2 * dot3(c.g[k], c.x[k]);
    }
    42.0 * (t[0] + (t[1] + (t[2] + t[3])))
}

#[inline(always)]
fn value_grad(c: &Corners) -> (f32, [f32; 3]) {
    let mut t = [0.0f32; 4];
    let mut d = [0.0f32; 3];
    for k in 0..4 {
        let x = c.x[k];
        let g = c.g[k];
        let m = (0.6 - dot3(x, x)).max(0.0);
        let m2 = m * m;
        let m4 = m2 * m2;
        let gx = dot3(g, x);
        t[k] = m4 * gx;
        // d/dx [m^4 (g.x)] = m^4 g - 8 m^3 (g.x) x
        let w = 8.0 * m2 * m * gx;
        for a in 0..3 {
            d[a] += m4 * g[a] - w * x[a];
        }
    }
    (
        42.0 * (t[0] + (t[1] + (t[2] + t[3]))),
        [42.0 * d[0], 42.0 * d[1], 42.0 * d[2]],
    )
}

/// The simplex of the (tie-fixed) lattice that contains `v`: its skewed cell and the
/// corner order. The noise is smooth inside a simplex and jumps by up to about 3e-3 across
/// its faces (the kernels reach squared distance 0.6, past the simplex), so a finite
/// difference is only meaningful between points with the same simplex.
pub fn snoise3_simplex(v: [f32; 3]) -> ([f32; 3], [f32; 3]) {
    let s = (v[0] + (v[1] + v[2])) * C_Y;
    let i = [floor(v[0] + s), floor(v[1] + s), floor(v[2] + s)];
    let t = (i[0] + (i[1] + i[2])) * C_X;
    let x0 = [v[0] - i[0] + t, v[1] - i[1] + t, v[2] - i[2] + t];
    let order = [
        (x0[0] >= x0[1]) as u8 as f32,
        (x0[1] >= x0[2]) as u8 as f32,
        (x0[2] > x0[0]) as u8 as f32,
    ];
    (i, order)
}

/// 3D simplex noise in about [-1, 1], continuous everywhere (the tie fix described above).
#[inline]
pub fn snoise3(v: [f32; 3]) -> f32 {
    value(&corners::<true>(v))
}

/// 3D simplex noise and its analytic gradient `d snoise3 / dv`, in one evaluation.
#[inline]
pub fn snoise3_grad(v: [f32; 3]) -> (f32, [f32; 3]) {
    value_grad(&corners::<true>(v))
}

/// The unmodified original `snoise(vec3)`, including its tie defect. Only for comparing
/// with the reference data; the planet uses [`snoise3`].
pub fn snoise3_webgl(v: [f32; 3]) -> f32 {
    value(&corners::<false>(v))
}
