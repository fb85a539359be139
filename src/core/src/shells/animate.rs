//! The per-frame update of the animated shells (`Shell::ANIMATED`: water and clouds;
//! `MODEL.md`: tau moves both), with their normals. Each shell is built by [`build_into`] into buffers that
//! persist between frames, so a frame allocates nothing once they have grown; the meshes
//! are those of [`super::build`].

use super::build::{ShellBuffers, build_into};
use crate::mesh::Mesh;
use crate::params::{Params, SphereKind};
use crate::shell::Shell;
use crate::sphere::BaseSphere;
use rayon::prelude::*;

/// The animated shells ([`Shell::ANIMATED`]), updated frame by frame.
pub struct Animator {
    base: BaseSphere,
    sphere: (SphereKind, u32),
    /// Each animated shell's buffers, in [`Shell::ANIMATED`] order.
    buffers: [ShellBuffers; Shell::ANIMATED_COUNT],
}

impl Animator {
    pub fn new(params: &Params) -> Animator {
        let mut a = Animator {
            base: BaseSphere::new(params.sphere, params.segments),
            sphere: (params.sphere, params.segments),
            buffers: Default::default(),
        };
        a.update(params);
        a
    }

    /// The animated shells at `params.time`, with `params.normals`, in
    /// [`Shell::ANIMATED`] order. A change of the base sphere (`segments`, `sphere`)
    /// starts over with new buffers.
    pub fn update(&mut self, params: &Params) -> [(Shell, &Mesh); Shell::ANIMATED_COUNT] {
        if self.sphere != (params.sphere, params.segments) {
            *self = Animator::new(params);
            return self.meshes();
        }
        let base = &self.base;
        // The shells side by side: the water's chunks fill the cores while the clouds'
        // cut runs its serial passes.
        self.buffers
            .par_iter_mut()
            .zip(Shell::ANIMATED)
            .for_each(|(buffers, shell)| {
                build_into(shell, params, base, buffers);
            });
        self.meshes()
    }

    /// The current meshes of the animated shells, in [`Shell::ANIMATED`] order.
    pub fn meshes(&self) -> [(Shell, &Mesh); Shell::ANIMATED_COUNT] {
        std::array::from_fn(|i| (Shell::ANIMATED[i], self.buffers[i].mesh()))
    }

    /// The current mesh of the animated shell `shell`; `None` for a shell that is not.
    pub fn mesh(&self, shell: Shell) -> Option<&Mesh> {
        let i = Shell::ANIMATED.iter().position(|&s| s == shell)?;
        Some(self.buffers[i].mesh())
    }
}
