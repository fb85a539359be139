//! Classic 3D Perlin noise (webgl-noise `classicnoise3D.glsl`, Stefan Gustavson). The
//! ground's colour detail uses it.

use super::common::{
    HASH_INPUTS, c, dot3, fade, fract, hash_table, mix, mod289, permute, step, taylor_inv_sqrt,
};
use crate::simd::{Real, lanes::arr};
use std::sync::LazyLock;

const INV_7: f32 = 1.0 / 7.0;

/// The corner gradients by last hash input (see `common::hash_table`).
static GRADIENTS: LazyLock<[[f32; 4]; HASH_INPUTS]> = LazyLock::new(|| hash_table(gradient::<f32>));

/// Gradient of hash `h`, webgl-noise's 7x7 mapping, normalised.
#[inline(always)]
fn gradient<R: Real>(h: R) -> [R; 3] {
    let half = c::<R>(0.5);
    let zero = c::<R>(0.0);
    let u = h * c(INV_7);
    let mut gy = fract(u.floor() * c(INV_7)) - half;
    let mut gx = fract(u);
    let gz = half - gx.abs() - gy.abs();
    let sz = step(gz, zero);
    gx = gx - sz * (step(zero, gx) - half);
    gy = gy - sz * (step(zero, gy) - half);
    let g = [gx, gy, gz];
    let n = taylor_inv_sqrt(dot3(g, g));
    [gx * n, gy * n, gz * n]
}

/// Classic 3D Perlin noise over any [`Real`].
#[inline(always)]
pub fn cnoise3_r<R: Real>(p: [R; 3]) -> R {
    let one = c::<R>(1.0);
    let pi0: [R; 3] = arr!(3, |k| p[k].floor());
    let pi1: [R; 3] = arr!(3, |k| mod289(pi0[k] + one));
    let pi0: [R; 3] = arr!(3, |k| mod289(pi0[k]));
    let pf0: [R; 3] = arr!(3, |k| fract(p[k]));
    let pf1: [R; 3] = arr!(3, |k| pf0[k] - one);

    let ix = [pi0[0], pi1[0], pi0[0], pi1[0]];
    let iy = [pi0[1], pi0[1], pi1[1], pi1[1]];
    let ixy: [R; 4] = arr!(4, |k| permute(permute(ix[k]) + iy[k]));

    // n[z][k]: lane k is corner (x, y) = (k & 1, k >> 1), z = 0 / 1.
    // The last level, permute(ixy + iz) and its gradient: a table read at index
    // ixy + (iz + 1) (exact integers: the order of the sums changes nothing), or, in the
    // computed variant (`simd::variant`), the computation the table holds.
    let t = &*GRADIENTS;
    let iz = [pi0[2], pi1[2]];
    let iz1 = [pi0[2] + one, pi1[2] + one];
    let n: [[R; 4]; 2] = arr!(2, |z| {
        arr!(4, |k| {
            let g: [R; 3] = if R::TABLE_GRADIENTS {
                (ixy[k] + iz1[z]).lookup(t)
            } else {
                gradient(permute(ixy[k] + iz[z]))
            };
            let f = [
                if k & 1 == 1 { pf1[0] } else { pf0[0] },
                if k & 2 == 2 { pf1[1] } else { pf0[1] },
                if z == 1 { pf1[2] } else { pf0[2] },
            ];
            dot3(g, f)
        })
    });

    let fz = fade(pf0[2]);
    let nz: [R; 4] = arr!(4, |k| mix(n[0][k], n[1][k], fz));
    let fy = fade(pf0[1]);
    let nyz = [mix(nz[0], nz[2], fy), mix(nz[1], nz[3], fy)];
    c::<R>(2.2) * mix(nyz[0], nyz[1], fade(pf0[0]))
}

/// Classic 3D Perlin noise in about [-1, 1] (scaled by 2.2 as the original).
#[inline]
pub fn cnoise3(p: [f32; 3]) -> f32 {
    cnoise3_r(p)
}
