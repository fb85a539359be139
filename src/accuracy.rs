//! How far each normal method is from the true normal of the continuous ground surface.
//!
//! The true normal at a base direction `n` is taken from central differences of the
//! surface `X(n) = (R + e(R n)) n` along two tangent directions, in f64 positions from the
//! f32 elevation, with a step of `FD_STEP` = 0.05 world units: small against the finest
//! octave's features (wavelength about 1 / (9 s) = 11 units at the default s = 0.01, so
//! the truncation error is about (0.05/11)^2, 2e-5 relative), large against the f32
//! rounding of the elevation (about 1e-5 units, 2e-4 rad in slope).
//! The noise jumps slightly across the faces of its simplices (up to about 3e-3 A / k at
//! octave k: the kernels reach past their simplex), which no normal can follow; a sample
//! whose difference stencil crosses a face of any octave is therefore left out, and the
//! share left out is reported. Smooth methods are measured at every vertex, flat normals
//! at every triangle's centroid.

use crate::mesh::{Mesh, normalize};
use crate::normals;
use crate::params::{NormalMethod, Params};
use crate::shells::{GroundField, PLANET_RADIUS, displace_ground};
use crate::sphere::BaseSphere;
use glam::DVec3;
use rayon::prelude::*;

const FD_STEP: f64 = 0.05;

/// The error statistics of one method at one resolution, in degrees.
#[derive(Clone, Debug)]
pub struct Accuracy {
    pub method: NormalMethod,
    pub segments: u32,
    /// Samples measured.
    pub samples: usize,
    /// Samples left out because their stencil crosses a simplex face.
    pub left_out: usize,
    pub mean_deg: f64,
    pub p95_deg: f64,
    pub max_deg: f64,
}

fn surface(field: &GroundField, n: [f64; 3]) -> [f64; 3] {
    let r = PLANET_RADIUS as f64;
    let p = n.map(|c| (c * r) as f32);
    let e = field.elevation(p) as f64;
    n.map(|c| c * (r + e))
}

/// The true unit normal of the ground at unit direction `n`, or `None` where the
/// difference stencil crosses a simplex face of some octave.
pub(crate) fn true_normal(field: &GroundField, n: [f64; 3]) -> Option<[f64; 3]> {
    let n = DVec3::from(n).normalize();
    let helper = if n.y.abs() < 0.9 { DVec3::Y } else { DVec3::X };
    let t1 = helper.cross(n).normalize();
    let t2 = n.cross(t1);
    let h = FD_STEP / PLANET_RADIUS as f64;
    let dir = |t: DVec3, s: f64| (n + s * h * t).normalize().to_array();
    let stencil = [dir(t1, 1.0), dir(t1, -1.0), dir(t2, 1.0), dir(t2, -1.0)];
    let r = PLANET_RADIUS as f64;
    let base = |d: [f64; 3]| d.map(|c| (c * r) as f32);
    let centre = field.simplices(base(n.to_array()));
    if stencil.iter().any(|&d| field.simplices(base(d)) != centre) {
        return None;
    }
    let s = stencil.map(|d| DVec3::from(surface(field, d)));
    Some((s[0] - s[1]).cross(s[2] - s[3]).normalize().to_array())
}

fn angle_deg(a: [f32; 3], b: Option<[f64; 3]>) -> Option<f64> {
    let b = b?;
    let a = normalize(a);
    let d = a[0] as f64 * b[0] + a[1] as f64 * b[1] + a[2] as f64 * b[2];
    Some(d.clamp(-1.0, 1.0).acos().to_degrees())
}

/// Measures `method` on the ground of `params` at `segments`.
pub fn measure(params: &Params, segments: u32, method: NormalMethod) -> Accuracy {
    let base = BaseSphere::new(params.sphere, segments);
    let field = GroundField::new(params);
    let mut mesh: Mesh = displace_ground(&base, &field);
    let errors: Vec<Option<f64>> = match method {
        NormalMethod::Analytic | NormalMethod::Average => {
            if method == NormalMethod::Average {
                mesh.normals = normals::angle_weighted(&mesh);
            }
            (0..mesh.vertex_count())
                .into_par_iter()
                .map(|i| {
                    angle_deg(
                        mesh.normals[i],
                        true_normal(&field, base.dirs[i].map(|c| c as f64)),
                    )
                })
                .collect()
        }
        NormalMethod::Flat => {
            let faces = normals::face_normals(&mesh);
            mesh.indices
                .par_chunks_exact(3)
                .zip(faces.par_iter())
                .map(|(t, &f)| {
                    let mut c = [0.0f64; 3];
                    for &v in t {
                        for k in 0..3 {
                            c[k] += base.dirs[v as usize][k] as f64;
                        }
                    }
                    angle_deg(f, true_normal(&field, c))
                })
                .collect()
        }
    };
    let total = errors.len();
    let mut errors: Vec<f64> = errors.into_iter().flatten().collect();
    let n = errors.len();
    Accuracy {
        method,
        segments,
        samples: n,
        left_out: total - n,
        mean_deg: errors.iter().sum::<f64>() / n as f64,
        max_deg: errors.iter().copied().fold(0.0, f64::max),
        p95_deg: percentile(&mut errors, 0.95),
    }
}

/// The Markdown table `planet accuracy` prints.
pub fn table(rows: &[Accuracy]) -> String {
    let mut s = String::from(
        "| normals | segments | samples (left out) | mean error (deg) | 95th percentile (deg) | max (deg) |\n| --- | --- | --- | --- | --- | --- |\n",
    );
    for r in rows {
        s.push_str(&format!(
            "| {} | {} | {} ({:.1}%) | {:.4} | {:.4} | {:.3} |\n",
            r.method,
            r.segments,
            r.samples,
            100.0 * r.left_out as f64 / (r.samples + r.left_out) as f64,
            r.mean_deg,
            r.p95_deg,
            r.max_deg
        ));
    }
    s
}

/// The `q`-quantile of `values` by the nearest-rank rule: the smallest value with at least
/// `q` of them at or below it (0 for no values). Reorders `values`.
pub fn percentile(values: &mut [f64], q: f64) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    let k = ((values.len() as f64 * q).ceil() as usize).clamp(1, values.len()) - 1;
    *values.select_nth_unstable_by(k, |a, b| a.total_cmp(b)).1
}
