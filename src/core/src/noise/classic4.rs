//! Classic 4D Perlin noise (webgl-noise `classicnoise4D.glsl`, Stefan Gustavson).

use super::common::{c, dot4, fade, fract, mix, mod289, permute, step, taylor_inv_sqrt};
use crate::simd::{Real, lanes::arr};

const INV_7: f32 = 1.0 / 7.0;
const INV_6: f32 = 1.0 / 6.0;

#[inline(always)]
fn gradient<R: Real>(h: R) -> [R; 4] {
    let half = c::<R>(0.5);
    let zero = c::<R>(0.0);
    let u = h * c(INV_7);
    let v = u.floor() * c(INV_7);
    let w = v.floor() * c(INV_6);
    let mut gx = fract(u) - half;
    let mut gy = fract(v) - half;
    let gz = fract(w) - half;
    let gw = c::<R>(0.75) - gx.abs() - gy.abs() - gz.abs();
    let sw = step(gw, zero);
    gx = gx - sw * (step(zero, gx) - half);
    gy = gy - sw * (step(zero, gy) - half);
    let g = [gx, gy, gz, gw];
    let n = taylor_inv_sqrt(dot4(g, g));
    arr!(4, |k| g[k] * n)
}

/// Classic 4D Perlin noise over any [`Real`].
#[inline(always)]
pub fn cnoise4_r<R: Real>(p: [R; 4]) -> R {
    let one = c::<R>(1.0);
    let pi0: [R; 4] = arr!(4, |k| p[k].floor());
    let pi1: [R; 4] = arr!(4, |k| mod289(pi0[k] + one));
    let pi0: [R; 4] = arr!(4, |k| mod289(pi0[k]));
    let pf0: [R; 4] = arr!(4, |k| fract(p[k]));
    let pf1: [R; 4] = arr!(4, |k| pf0[k] - one);

    let ix = [pi0[0], pi1[0], pi0[0], pi1[0]];
    let iy = [pi0[1], pi0[1], pi1[1], pi1[1]];
    let ixy: [R; 4] = arr!(4, |k| permute(permute(ix[k]) + iy[k]));

    // n[z][w][k]: lane k is corner (x, y) = (k & 1, k >> 1).
    let zero = c::<R>(0.0);
    let mut n = [[[zero; 4]; 2]; 2];
    for (z, iz) in [pi0[2], pi1[2]].into_iter().enumerate() {
        let ixyz: [R; 4] = arr!(4, |k| permute(ixy[k] + iz));
        for (w, iw) in [pi0[3], pi1[3]].into_iter().enumerate() {
            for k in 0..4 {
                let g = gradient(permute(ixyz[k] + iw));
                let f = [
                    if k & 1 == 1 { pf1[0] } else { pf0[0] },
                    if k & 2 == 2 { pf1[1] } else { pf0[1] },
                    if z == 1 { pf1[2] } else { pf0[2] },
                    if w == 1 { pf1[3] } else { pf0[3] },
                ];
                n[z][w][k] = dot4(g, f);
            }
        }
    }

    let fw = fade(pf0[3]);
    let n0w: [R; 4] = arr!(4, |k| mix(n[0][0][k], n[0][1][k], fw));
    let n1w: [R; 4] = arr!(4, |k| mix(n[1][0][k], n[1][1][k], fw));
    let fz = fade(pf0[2]);
    let nzw: [R; 4] = arr!(4, |k| mix(n0w[k], n1w[k], fz));
    let fy = fade(pf0[1]);
    let nyzw = [mix(nzw[0], nzw[2], fy), mix(nzw[1], nzw[3], fy)];
    c::<R>(2.2) * mix(nyzw[0], nyzw[1], fade(pf0[0]))
}

/// Classic 4D Perlin noise in about [-1, 1] (scaled by 2.2 as the original).
#[inline]
pub fn cnoise4(p: [f32; 4]) -> f32 {
    cnoise4_r(p)
}
