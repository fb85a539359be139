//! A whole planet: the five shells of the original, built from validated parameters.

use crate::mesh::Mesh;
use crate::params::Params;
use crate::shell::{PerShell, Shell};
use crate::shells;
use crate::sphere::BaseSphere;
use std::ops::Index;

/// Every shell's mesh, indexed by [`Shell`].
#[derive(Clone, Debug)]
pub struct Planet {
    meshes: PerShell<Mesh>,
}

impl Planet {
    /// Builds every shell, in [`Shell::ALL`] order, each with its normal rule
    /// ([`shells::build`]). `progress` is called after each shell.
    pub fn build(params: &Params, mut progress: impl FnMut(Shell)) -> Planet {
        let base = BaseSphere::new(params.sphere, params.segments);
        let meshes = PerShell::from_fn(|s| {
            let mesh = shells::build(s, params, &base);
            progress(s);
            mesh
        });
        Planet { meshes }
    }

    /// `(shell, mesh)` in export order: ground, water, clouds, atmosphere, sun.
    pub fn iter(&self) -> impl Iterator<Item = (Shell, &Mesh)> {
        self.meshes.iter()
    }
}

impl Index<Shell> for Planet {
    type Output = Mesh;
    fn index(&self, s: Shell) -> &Mesh {
        &self.meshes[s]
    }
}
