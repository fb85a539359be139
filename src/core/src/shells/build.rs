//! One function per shell that builds it with its normal rule: [`build`] for a mesh of its
//! own, [`build_into`] into buffers kept between builds (the animated water and clouds,
//! every frame). The planet, the animator and the viewer all build through here, so each
//! shell's rule is written once:
//!
//! | shell | analytic | average | flat |
//! | --- | --- | --- | --- |
//! | ground, water | the field's exact normal | angle-weighted over the mesh | unwelded, one per face |
//! | clouds | exact, also at the cut | averaged over the whole shell before the cut (averaging the cut shell would bend them at the cut); cut points interpolate | the cut shell unwelded |
//! | atmosphere | the sphere's normal | angle-weighted | unwelded |
//! | sun | the sphere's normal, whatever the method | | |

use super::Tilt;
use super::atmosphere::atmosphere;
use super::clouds::CloudField;
use super::field::displace_into;
use super::gas::GasGiant;
use super::ground::GroundField;
use super::rings::rings;
use super::sun::sun;
use super::water::WaterField;
use crate::clip::{ClipScratch, Cut, CutVertices};
use crate::mesh::Mesh;
use crate::normals::{angle_weighted, flat};
use crate::params::{NormalMethod, Params};
use crate::shell::Shell;
use crate::sphere::BaseSphere;
use std::sync::Arc;

/// Which of a [`ShellBuffers`]' meshes is the shell.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
enum Which {
    #[default]
    Displaced,
    Cut,
    Flat,
}

/// The buffers of one shell, kept between builds so that a rebuild over the same base
/// sphere allocates nothing (fresh buffers cost page faults, about a fifth of a frame at
/// 256 segments): the displaced mesh, the cloud cut and its scratch, and the flat copy.
#[derive(Default)]
pub struct ShellBuffers {
    displaced: Mesh,
    cut: Mesh,
    scratch: ClipScratch,
    flat: Mesh,
    result: Which,
}

impl ShellBuffers {
    /// The shell as last built.
    pub fn mesh(&self) -> &Mesh {
        match self.result {
            Which::Displaced => &self.displaced,
            Which::Cut => &self.cut,
            Which::Flat => &self.flat,
        }
    }

    fn mesh_mut(&mut self) -> &mut Mesh {
        match self.result {
            Which::Displaced => &mut self.displaced,
            Which::Cut => &mut self.cut,
            Which::Flat => &mut self.flat,
        }
    }

    /// The shell as last built, moved out: the buffers keep the rest (the cut's scratch,
    /// the base sphere's shared buffers) for the next [`build_into`], which must come
    /// before [`ShellBuffers::mesh`] is asked again.
    pub fn take_mesh(&mut self) -> Mesh {
        std::mem::take(match self.result {
            Which::Displaced => &mut self.displaced,
            Which::Cut => &mut self.cut,
            Which::Flat => &mut self.flat,
        })
    }

    /// Makes `source`'s mesh the shell, with `method`'s normals. Averaging is only asked
    /// of the displaced mesh (the clouds average theirs before the cut).
    fn finish(&mut self, method: NormalMethod, source: Which) {
        self.result = source;
        match method {
            NormalMethod::Analytic => {}
            NormalMethod::Average => {
                debug_assert_eq!(source, Which::Displaced);
                self.displaced.normals = angle_weighted(&self.displaced);
            }
            NormalMethod::Flat => {
                self.flat = flat(self.mesh());
                self.result = Which::Flat;
            }
        }
    }
}

/// Makes `m` a displaced mesh over `base`, named for `shell`, unless it is one: its shared
/// buffers (triangles, texture coordinates, weld map) are `base`'s own.
fn displaced_over<'a>(m: &'a mut Mesh, shell: Shell, base: &BaseSphere) -> &'a mut Mesh {
    if !Arc::ptr_eq(&m.indices, &base.indices) {
        *m = Mesh {
            texcoords: base.uv.clone(),
            indices: base.indices.clone(),
            weld: Some(base.weld.clone()),
            ..Mesh::empty(shell.name())
        };
    }
    m
}

/// `shell` for `params` over `base`, with its normal rule (`params.normals`).
pub fn build(shell: Shell, params: &Params, base: &BaseSphere) -> Mesh {
    let mut buffers = ShellBuffers::default();
    build_into(shell, params, base, &mut buffers);
    buffers.take_mesh()
}

/// [`build`] into `buffers`, reusing them; returns the shell.
pub fn build_into<'a>(
    shell: Shell,
    params: &Params,
    base: &BaseSphere,
    buffers: &'a mut ShellBuffers,
) -> &'a Mesh {
    if !params.shells().has(shell) {
        // Switched off: an empty mesh, which every consumer leaves out.
        buffers.flat = Mesh::empty(shell.name());
        buffers.result = Which::Flat;
        return buffers.mesh();
    }
    let method = params.normals;
    match shell {
        Shell::Ground | Shell::Water => {
            let mesh = displaced_over(&mut buffers.displaced, shell, base);
            match shell {
                Shell::Ground => match GasGiant::of(params) {
                    Some(gas) => gas.paint_into(base, mesh),
                    None => displace_into(base, &GroundField::new(params), mesh),
                },
                _ => displace_into(base, &WaterField::new(params), mesh),
            }
            buffers.finish(method, Which::Displaced);
        }
        Shell::Clouds => {
            let field = CloudField::new(params);
            let shell_mesh = displaced_over(&mut buffers.displaced, shell, base);
            let vertices = if method == NormalMethod::Average {
                displace_into(base, &field, shell_mesh);
                shell_mesh.normals = angle_weighted(shell_mesh);
                CutVertices::FromMesh
            } else {
                // Nothing displaced: the cut evaluates the cloud noise everywhere and
                // displaces the vertices it keeps.
                shell_mesh.positions.clear();
                shell_mesh.normals.clear();
                CutVertices::Exact
            };
            Cut {
                mesh: shell_mesh,
                dirs: &base.dirs,
                columns: base.dir_columns(),
                limit: params.cloud_limit,
                field: &field,
                vertices,
                grid: base.grid,
            }
            .clip_into(&mut buffers.scratch, &mut buffers.cut);
            // Averaged before the cut: only the flat step remains.
            let after_cut = match method {
                NormalMethod::Average => NormalMethod::Analytic,
                m => m,
            };
            buffers.finish(after_cut, Which::Cut);
        }
        Shell::Atmosphere => {
            buffers.displaced = atmosphere(params, base);
            buffers.finish(method, Which::Displaced);
        }
        Shell::Rings => {
            // A plane: its one normal whatever the method.
            buffers.displaced = rings(params);
            buffers.result = Which::Displaced;
        }
        Shell::Sun => {
            buffers.displaced = sun();
            buffers.result = Which::Displaced;
        }
    }
    if let Some(tilt) = Tilt::of(params).filter(|_| !shell.at_light()) {
        let mesh = buffers.mesh_mut();
        for p in &mut mesh.positions {
            *p = tilt.apply(*p);
        }
        for n in &mut mesh.normals {
            *n = tilt.apply(*n);
        }
    }
    buffers.mesh()
}

#[cfg(test)]
#[allow(clippy::field_reassign_with_default)]
mod tests {
    use super::{angle_weighted, build};
    use crate::shells::CloudField;
    use crate::shells::field::displace;
    use crate::sphere::BaseSphere;
    use crate::{NormalMethod, Params, Shell};

    #[test]
    fn averaged_cloud_normals_are_taken_over_the_whole_shell() {
        let mut params = Params::default();
        params.segments = 64;
        params.normals = NormalMethod::Average;
        let base = BaseSphere::new(params.sphere, params.segments);
        let clouds = build(Shell::Clouds, &params, &base);
        let field = CloudField::new(&params);
        let mut shell = displace(Shell::Clouds, &base, &field);
        shell.normals = angle_weighted(&shell);
        let by_position: std::collections::HashMap<[u32; 3], [f32; 3]> = shell
            .positions
            .iter()
            .zip(&shell.normals)
            .map(|(p, n)| (p.map(f32::to_bits), *n))
            .collect();
        let mut kept = 0;
        for (p, n) in clouds.positions.iter().zip(&clouds.normals) {
            if let Some(want) = by_position.get(&p.map(f32::to_bits)) {
                kept += 1;
                assert_eq!(
                    n, want,
                    "a kept cloud vertex keeps the whole shell's averaged normal"
                );
            }
        }
        assert!(kept > 100, "{kept} kept vertices");
    }
}
