//! The numbers behind `planet compare`, from a probe pass ([`super::probe`]):
//!
//! - **Normal error**: per visible pixel of the ground, water and clouds, the angle between
//!   the shading normal and the exact normal of the displaced surface at that point (the
//!   field's analytic gradient at the radially projected base point); mean and 95th
//!   percentile in degrees.
//! - **Faceting**: how much of the lighting's variation sits on triangle edges. For every
//!   pair of neighbouring pixels on the same shell, `dI = |I(a) - I(b)|` with
//!   `I = dot(n', l)` the diffuse term. `edge_share` is the part of the total `dI` carried
//!   by pairs whose pixels lie on different triangles; `edge_pair_share` is the part of
//!   the pairs that do. Faceting is `(edge_share - edge_pair_share) / (1 - edge_pair_share)`:
//!   0 when edges carry no more variation than their share of pairs (smooth shading),
//!   1 when all of it jumps at edges and triangles are flat inside (the paper's facets).

use super::probe::ProbeBuffers;
use crate::params::Params;
use crate::shell::Shell;
use crate::shells::exact_normal;
use crate::shells::{CloudField, GroundField, RadialField, Tilt, WaterField};
use glam::Vec3;
use rayon::prelude::*;
use serde::Serialize;

/// The normals' error and faceting over one view.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct NormalStats {
    /// Pixels measured (ground, water and clouds hit by the view).
    pub pixels: usize,
    pub mean_error_deg: f64,
    pub p95_error_deg: f64,
    /// 0: no faceting, 1: all lighting variation on triangle edges.
    pub faceting: f64,
    pub edge_share: f64,
    pub edge_pair_share: f64,
}

/// The exact surface normal of each measured shell, at a displaced point.
pub(crate) struct ExactNormals {
    ground: GroundField,
    water: WaterField,
    clouds: CloudField,
    tilt: Option<Tilt>,
    /// A gas giant's ground is the sphere.
    gas: bool,
}

impl ExactNormals {
    pub(crate) fn new(params: &Params) -> ExactNormals {
        ExactNormals {
            ground: GroundField::new(params),
            water: WaterField::new(params),
            clouds: CloudField::new(params),
            tilt: Tilt::of(params),
            gas: params.surface == crate::Surface::Gas,
        }
    }

    /// The exact normal of `shell` at (or radially nearest to) point `q`.
    pub(crate) fn at(&self, shell: Shell, q: [f32; 3]) -> [f32; 3] {
        fn of<F: RadialField>(f: &F, q: [f32; 3]) -> [f32; 3] {
            let dir = crate::mesh::normalize(q);
            let r = f.radius();
            let s = f.sample(dir.map(|c| c * r));
            exact_normal(dir, r, s.d, s.grad)
        }
        // The fields are the untilted planet's: undo the tilt, then tilt the normal.
        let (undo, apply) = match self.tilt {
            Some(t) if !shell.at_light() => (t.undo(q), Some(t)),
            _ => (q, None),
        };
        let n = match shell {
            Shell::Ground if self.gas => crate::mesh::normalize(undo),
            Shell::Ground => of(&self.ground, undo),
            Shell::Water => of(&self.water, undo),
            Shell::Clouds => of(&self.clouds, undo),
            Shell::Rings => [0.0, 1.0, 0.0],
            Shell::Atmosphere | Shell::Sun => crate::mesh::normalize(undo),
        };
        apply.map_or(n, |t| t.apply(n))
    }
}

fn angle_deg(a: [f32; 3], b: [f32; 3]) -> f64 {
    let d = (a[0] as f64 * b[0] as f64 + a[1] as f64 * b[1] as f64 + a[2] as f64 * b[2] as f64)
        .clamp(-1.0, 1.0);
    d.acos().to_degrees()
}

/// Measures a probe of a view of the planet made from `params`.
pub fn measure(probe: &ProbeBuffers, params: &Params) -> NormalStats {
    let exact = ExactNormals::new(params);
    let n = probe.normal.len();
    let light = crate::scene::light_position(params);
    // Per pixel: (shell, lambert term, error angle).
    let per_pixel: Vec<Option<(Shell, f32, f64)>> = (0..n)
        .into_par_iter()
        .map(|i| {
            let shell = probe.shell(i)?;
            let [nx, ny, nz, _] = probe.normal[i];
            let ns = crate::mesh::normalize([nx, ny, nz]);
            let q = [
                probe.position[i][0],
                probe.position[i][1],
                probe.position[i][2],
            ];
            let l = crate::mesh::normalize((Vec3::from(light) - Vec3::from(q)).to_array());
            let lambert = Vec3::from(ns).dot(Vec3::from(l));
            Some((shell, lambert, angle_deg(ns, exact.at(shell, q))))
        })
        .collect();

    let mut errors: Vec<f64> = per_pixel.iter().flatten().map(|p| p.2).collect();
    let pixels = errors.len();
    let (mut edge_d, mut all_d, mut edge_pairs, mut pairs) = (0.0f64, 0.0f64, 0usize, 0usize);
    let (w, h) = (probe.width as usize, probe.height as usize);
    for y in 0..h {
        for x in 0..w {
            let i = y * w + x;
            let Some((sa, ia, _)) = per_pixel[i] else {
                continue;
            };
            for j in [(x + 1 < w).then(|| i + 1), (y + 1 < h).then(|| i + w)]
                .into_iter()
                .flatten()
            {
                let Some((sb, ib, _)) = per_pixel[j] else {
                    continue;
                };
                if sa != sb {
                    continue;
                }
                let d = (ia - ib).abs() as f64;
                pairs += 1;
                all_d += d;
                if probe.triangle(i) != probe.triangle(j) {
                    edge_pairs += 1;
                    edge_d += d;
                }
            }
        }
    }
    let mean = if pixels > 0 {
        errors.iter().sum::<f64>() / pixels as f64
    } else {
        0.0
    };
    let p95 = crate::accuracy::percentile(&mut errors, 0.95);
    let edge_share = if all_d > 0.0 { edge_d / all_d } else { 0.0 };
    let edge_pair_share = if pairs > 0 {
        edge_pairs as f64 / pairs as f64
    } else {
        0.0
    };
    let faceting = if edge_pair_share < 1.0 {
        (edge_share - edge_pair_share) / (1.0 - edge_pair_share)
    } else {
        0.0
    };
    NormalStats {
        pixels,
        mean_error_deg: mean,
        p95_error_deg: p95,
        faceting,
        edge_share,
        edge_pair_share,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A synthetic probe: a 4x1-pixel strip of water, two triangles of two pixels each.
    fn strip(normals: [[f32; 3]; 4]) -> ProbeBuffers {
        let q = [0.0, 0.0, 300.0];
        ProbeBuffers {
            width: 4,
            height: 1,
            normal: normals.map(|n| [n[0], n[1], n[2], 2.0]).to_vec(),
            position: [1.0, 1.0, 2.0, 2.0].map(|t| [q[0], q[1], q[2], t]).to_vec(),
        }
    }

    #[test]
    fn faceting_is_one_when_lighting_jumps_only_at_edges() {
        let a = crate::mesh::normalize([0.3, 0.0, 1.0]);
        let b = crate::mesh::normalize([-0.3, 0.0, 1.0]);
        let s = measure(&strip([a, a, b, b]), &Params::default());
        assert_eq!(s.pixels, 4);
        assert!((s.edge_pair_share - 1.0 / 3.0).abs() < 1e-9);
        assert!((s.faceting - 1.0).abs() < 1e-9, "{s:?}");
    }

    #[test]
    fn faceting_is_zero_when_lighting_changes_evenly() {
        let n = [-0.3f32, -0.1, 0.1, 0.3].map(|x| crate::mesh::normalize([x, 0.0, 1.0]));
        let s = measure(&strip(n), &Params::default());
        // Evenly spaced normals: the edge pair carries about a third of the change.
        assert!(s.faceting.abs() < 0.15, "{s:?}");
    }
}
