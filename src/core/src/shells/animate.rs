//! The per-frame update of the animated shells, water and clouds (`MODEL.md`: tau moves
//! both), with their normals. Each shell is built by [`build_into`] into buffers that
//! persist between frames, so a frame allocates nothing once they have grown; the meshes
//! are those of [`super::build`].

use super::build::{ShellBuffers, build_into};
use crate::mesh::Mesh;
use crate::params::{Params, SphereKind};
use crate::shell::Shell;
use crate::sphere::BaseSphere;

/// Water and clouds, updated frame by frame.
pub struct Animator {
    base: BaseSphere,
    sphere: (SphereKind, u32),
    water: ShellBuffers,
    clouds: ShellBuffers,
}

impl Animator {
    pub fn new(params: &Params) -> Animator {
        let mut a = Animator {
            base: BaseSphere::new(params.sphere, params.segments),
            sphere: (params.sphere, params.segments),
            water: ShellBuffers::default(),
            clouds: ShellBuffers::default(),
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
        let base = &self.base;
        let (water, clouds) = (&mut self.water, &mut self.clouds);
        // Water beside clouds: the water's chunks fill the cores while the cut's serial
        // passes run.
        rayon::join(
            || build_into(Shell::Water, params, base, water),
            || build_into(Shell::Clouds, params, base, clouds),
        );
        self.meshes()
    }

    /// The current water and clouds.
    pub fn meshes(&self) -> (&Mesh, &Mesh) {
        (self.water.mesh(), self.clouds.mesh())
    }
}
