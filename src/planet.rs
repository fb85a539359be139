//! A whole planet: the shells of the original that its parameters switch on, built from
//! validated parameters.

use crate::mesh::Mesh;
use crate::params::Params;
use crate::shell::{PerShell, Shell, ShellSet};
use crate::shells;
use crate::sphere::BaseSphere;
use std::ops::Index;

/// Every shell's mesh, indexed by [`Shell`].
#[derive(Clone, Debug)]
pub struct Planet {
    meshes: PerShell<Mesh>,
    /// The shells it has (`Params::shells`); the others' meshes are empty.
    present: ShellSet,
}

impl Planet {
    /// Builds every shell, in [`Shell::ALL`] order, each with its normal rule
    /// ([`shells::build`]); a shell switched off is an empty mesh. `progress` is called
    /// after each shell.
    pub fn build(params: &Params, mut progress: impl FnMut(Shell)) -> Planet {
        let base = BaseSphere::new(params.sphere, params.segments);
        let meshes = PerShell::from_fn(|s| {
            let mesh = shells::build(s, params, &base);
            progress(s);
            mesh
        });
        Planet {
            meshes,
            present: params.shells(),
        }
    }

    /// `(shell, mesh)` of the shells the planet has, in export order (ground, water,
    /// clouds, atmosphere, sun): what every export writes.
    pub fn iter(&self) -> impl Iterator<Item = (Shell, &Mesh)> {
        self.meshes.iter().filter(|(s, _)| self.present.has(*s))
    }

    /// Every shell's mesh, those switched off included (empty): what a renderer uploads.
    pub fn every(&self) -> impl Iterator<Item = (Shell, &Mesh)> {
        self.meshes.iter()
    }

    /// Whether the planet has `shell` (its switch is on).
    pub fn has(&self, shell: Shell) -> bool {
        self.present.has(shell)
    }
}

impl Index<Shell> for Planet {
    type Output = Mesh;
    fn index(&self, s: Shell) -> &Mesh {
        &self.meshes[s]
    }
}
