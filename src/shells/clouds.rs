//! The cloud shell: 4D simplex noise `f` on the radius-(R + 50) sphere, pushed out by
//! `f * cloud_height`, kept only where `f >= cloud_limit` and cut cleanly along the
//! iso-line `f = cloud_limit` (see `clip`).

use super::field::{RadialField, Sample, displace, exact_normal};
use super::{CLOUD_RADIUS, seed_offset};
use crate::clip::{IsoSurface, clip_above};
use crate::mesh::Mesh;
use crate::noise::snoise4_grad;
use crate::normals::angle_weighted;
use crate::params::{NormalMethod, Params};
use crate::sphere::BaseSphere;

/// `f(p) = S4(cv (p, tau ca))`, displacement `f ch`.
#[derive(Clone, Debug)]
pub struct CloudField {
    variation: f32,
    w: f32,
    height: f32,
    offset: [f32; 4],
}

impl CloudField {
    pub fn new(params: &Params) -> CloudField {
        CloudField {
            variation: params.cloud_variation,
            w: params.time * params.cloud_animation,
            height: params.cloud_height,
            offset: seed_offset::<4>(params.seed, 2),
        }
    }

    /// The cloud noise `f` and its 3D gradient at base point `p`.
    #[inline]
    pub fn cover_grad(&self, p: [f32; 3]) -> (f32, [f32; 3]) {
        let cv = self.variation;
        let o = self.offset;
        let x = [
            cv * p[0] + o[0],
            cv * p[1] + o[1],
            cv * p[2] + o[2],
            cv * self.w + o[3],
        ];
        let (f, g) = snoise4_grad(x);
        (f, [cv * g[0], cv * g[1], cv * g[2]])
    }
}

impl RadialField for CloudField {
    fn radius(&self) -> f32 {
        CLOUD_RADIUS
    }
    #[inline]
    fn sample(&self, p: [f32; 3]) -> Sample {
        let (f, g) = self.cover_grad(p);
        let h = self.height;
        Sample {
            d: f * h,
            grad: g.map(|c| c * h),
            value: f,
        }
    }
}

impl IsoSurface for CloudField {
    fn level(&self, dir: [f32; 3]) -> f32 {
        let r = CLOUD_RADIUS;
        self.cover_grad(dir.map(|c| c * r)).0
    }
    fn point(&self, dir: [f32; 3]) -> ([f32; 3], [f32; 3]) {
        let r = CLOUD_RADIUS;
        let p = dir.map(|c| c * r);
        let s = self.sample(p);
        let q = [0, 1, 2].map(|k| p[k] + dir[k] * s.d);
        (q, exact_normal(dir, r, s.d, s.grad))
    }
}

/// The full (unclipped) cloud shell and each vertex's cloud noise `f`.
pub fn cloud_shell(params: &Params, base: &BaseSphere) -> (Mesh, Vec<f32>) {
    displace("clouds", base, &CloudField::new(params))
}

/// The clouds: the cloud shell where `f >= cloud_limit`, cut along `f = cloud_limit`.
/// With `NormalMethod::Average` the normals are averaged over the whole shell before the
/// cut, so the cut does not bend them; cut points get the exact normal otherwise.
pub fn clouds(params: &Params, base: &BaseSphere) -> Mesh {
    let field = CloudField::new(params);
    let (mut shell, f) = cloud_shell(params, base);
    let exact = params.normals != NormalMethod::Average;
    if !exact {
        shell.normals = angle_weighted(&shell);
    }
    clip_above(&shell, &base.dirs, &f, params.cloud_limit, &field, exact)
}
