//! Classic 3D Perlin noise (webgl-noise `classicnoise3D.glsl`, Stefan Gustavson). The
//! ground's colour detail uses it.

use super::common::{dot3, fade, floor, fract, mix, mod289, permute, step, taylor_inv_sqrt};

const INV_7: f32 = 1.0 / 7.0;

/// Gradient of hash `h` (before normalisation), webgl-noise's 7x7 mapping.
#[inline(always)]
fn gradient(h: f32) -> [f32; 3] {
    let u = h * INV_7;
    let mut gy = fract(floor(u) * INV_7) - 0.5;
    let mut gx = fract(u);
    let gz = 0.5 - gx.abs() - gy.abs();
    let sz = step(gz, 0.0);
    gx -= sz * (step(0.0, gx) - 0.5);
    gy -= sz * (step(0.0, gy) - 0.5);
    let g = [gx, gy, gz];
    let n = taylor_inv_sqrt(dot3(g, g));
    [gx * n, gy * n, gz * n]
}

/// Classic 3D Perlin noise in about [-1, 1] (scaled by 2.2 as the original).
#[inline]
pub fn cnoise3(p: [f32; 3]) -> f32 {
    let pi0 = p.map(floor);
    let pi1 = pi0.map(|x| mod289(x + 1.0));
    let pi0 = pi0.map(mod289);
    let pf0 = p.map(fract);
    let pf1 = pf0.map(|x| x - 1.0);

    let ix = [pi0[0], pi1[0], pi0[0], pi1[0]];
    let iy = [pi0[1], pi0[1], pi1[1], pi1[1]];
    let ixy = [0, 1, 2, 3].map(|k| permute(permute(ix[k]) + iy[k]));
    let h0 = ixy.map(|h| permute(h + pi0[2]));
    let h1 = ixy.map(|h| permute(h + pi1[2]));

    // Lane k of h0/h1 is corner (x, y) = (k & 1, k >> 1), z = 0 / 1.
    let mut n = [[0.0f32; 4]; 2];
    for (z, hz) in [h0, h1].iter().enumerate() {
        for k in 0..4 {
            let g = gradient(hz[k]);
            let f = [
                if k & 1 == 1 { pf1[0] } else { pf0[0] },
                if k & 2 == 2 { pf1[1] } else { pf0[1] },
                if z == 1 { pf1[2] } else { pf0[2] },
            ];
            n[z][k] = dot3(g, f);
        }
    }

    let fz = fade(pf0[2]);
    let nz = [0, 1, 2, 3].map(|k| mix(n[0][k], n[1][k], fz));
    let fy = fade(pf0[1]);
    let nyz = [mix(nz[0], nz[2], fy), mix(nz[1], nz[3], fy)];
    2.2 * mix(nyz[0], nyz[1], fade(pf0[0]))
}
