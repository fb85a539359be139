//! The per-frame update of the animated shells, water and clouds (ORIGINAL.md: tau moves
//! both), with their normals. The buffers persist between frames: displacement is written
//! in place (`displace_into`) and the cloud cut reuses its output and working buffers, so
//! a frame allocates nothing once the buffers have grown (fresh buffers cost page faults,
//! about a fifth of the frame at 256 segments). Gives the same meshes as
//! [`super::water`] and [`super::clouds`].

use super::clouds::CloudField;
use super::field::{displace, displace_into};
use super::water::WaterField;
use crate::clip::{ClipScratch, clip_above_into};
use crate::mesh::Mesh;
use crate::normals::{angle_weighted, flat};
use crate::params::{NormalMethod, Params, SphereKind};
use crate::sphere::BaseSphere;

/// Water and clouds, updated frame by frame.
pub struct Animator {
    base: BaseSphere,
    sphere: (SphereKind, u32),
    water: Mesh,
    water_values: Vec<f32>,
    cloud_shell: Mesh,
    cloud_values: Vec<f32>,
    clouds: Mesh,
    scratch: ClipScratch,
    /// The flat-shaded copies, for `NormalMethod::Flat`.
    flat: Option<(Mesh, Mesh)>,
}

impl Animator {
    pub fn new(params: &Params) -> Animator {
        let base = BaseSphere::new(params.sphere, params.segments);
        let (water, water_values) = displace("water", &base, &WaterField::new(params));
        let (cloud_shell, cloud_values) = displace("clouds", &base, &CloudField::new(params));
        let mut a = Animator {
            base,
            sphere: (params.sphere, params.segments),
            water,
            water_values,
            cloud_shell,
            cloud_values,
            clouds: Mesh::empty("clouds"),
            scratch: ClipScratch::default(),
            flat: None,
        };
        a.update(params);
        a
    }

    /// The water and the clouds at `params.time`, with `params.normals`. A change of the
    /// base sphere (`segments`, `sphere`) starts over with new buffers.
    pub fn update(&mut self, params: &Params) -> (&Mesh, &Mesh) {
        if self.sphere != (params.sphere, params.segments) {
            *self = Animator::new(params);
            return self.meshes();
        }
        let cloud_field = CloudField::new(params);
        let method = params.normals;
        let base = &self.base;
        let (water, water_values) = (&mut self.water, &mut self.water_values);
        let (shell, values) = (&mut self.cloud_shell, &mut self.cloud_values);
        let (clouds, scratch) = (&mut self.clouds, &mut self.scratch);
        // Water beside clouds: the water's chunks fill the cores while the cut's serial
        // passes run.
        rayon::join(
            || {
                displace_into(base, &WaterField::new(params), water, water_values);
                if method == NormalMethod::Average {
                    water.normals = angle_weighted(water);
                }
            },
            || {
                displace_into(base, &cloud_field, shell, values);
                if method == NormalMethod::Average {
                    shell.normals = angle_weighted(shell);
                }
                clip_above_into(
                    shell,
                    &base.dirs,
                    values,
                    params.cloud_limit,
                    &cloud_field,
                    method != NormalMethod::Average,
                    scratch,
                    clouds,
                );
            },
        );
        self.flat = (method == NormalMethod::Flat).then(|| (flat(&self.water), flat(&self.clouds)));
        self.meshes()
    }

    /// The current water and clouds.
    pub fn meshes(&self) -> (&Mesh, &Mesh) {
        match &self.flat {
            Some((w, c)) => (w, c),
            None => (&self.water, &self.clouds),
        }
    }
}
