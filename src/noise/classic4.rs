//! Classic 4D Perlin noise (webgl-noise `classicnoise4D.glsl`, Stefan Gustavson).

use super::common::{dot4, fade, floor, fract, mix, mod289, permute, step, taylor_inv_sqrt};

const INV_7: f32 = 1.0 / 7.0;
const INV_6: f32 = 1.0 / 6.0;

#[inline(always)]
fn gradient(h: f32) -> [f32; 4] {
    let u = h * INV_7;
    let v = floor(u) * INV_7;
    let w = floor(v) * INV_6;
    let mut gx = fract(u) - 0.5;
    let mut gy = fract(v) - 0.5;
    let gz = fract(w) - 0.5;
    let gw = 0.75 - gx.abs() - gy.abs() - gz.abs();
    let sw = step(gw, 0.0);
    gx -= sw * (step(0.0, gx) - 0.5);
    gy -= sw * (step(0.0, gy) - 0.5);
    let g = [gx, gy, gz, gw];
    let n = taylor_inv_sqrt(dot4(g, g));
    g.map(|c| c * n)
}

/// Classic 4D Perlin noise in about [-1, 1] (scaled by 2.2 as the original).
#[inline]
pub fn cnoise4(p: [f32; 4]) -> f32 {
    let pi0 = p.map(floor);
    let pi1 = pi0.map(|x| mod289(x + 1.0));
    let pi0 = pi0.map(mod289);
    let pf0 = p.map(fract);
    let pf1 = pf0.map(|x| x - 1.0);

    let ix = [pi0[0], pi1[0], pi0[0], pi1[0]];
    let iy = [pi0[1], pi0[1], pi1[1], pi1[1]];
    let ixy = [0, 1, 2, 3].map(|k| permute(permute(ix[k]) + iy[k]));

    // n[z][w][k]: lane k is corner (x, y) = (k & 1, k >> 1).
    let mut n = [[[0.0f32; 4]; 2]; 2];
    for (z, iz) in [pi0[2], pi1[2]].into_iter().enumerate() {
        let ixyz = ixy.map(|h| permute(h + iz));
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
    let n0w = [0, 1, 2, 3].map(|k| mix(n[0][0][k], n[0][1][k], fw));
    let n1w = [0, 1, 2, 3].map(|k| mix(n[1][0][k], n[1][1][k], fw));
    let fz = fade(pf0[2]);
    let nzw = [0, 1, 2, 3].map(|k| mix(n0w[k], n1w[k], fz));
    let fy = fade(pf0[1]);
    let nyzw = [mix(nzw[0], nzw[2], fy), mix(nzw[1], nzw[3], fy)];
    2.2 * mix(nyzw[0], nyzw[1], fade(pf0[0]))
}
