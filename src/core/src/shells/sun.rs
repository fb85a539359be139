//! The sun: the original's small unlit white sphere at the light position.

use crate::mesh::Mesh;
use crate::shell::Shell;
use crate::sphere::uv_sphere;

/// The sun sphere's radius.
pub(crate) const SUN_RADIUS: f32 = 20.0;

/// The sun sphere, centred on the origin (its node is placed at the light position).
pub(crate) fn sun() -> Mesh {
    let base = uv_sphere(10, 10);
    Mesh {
        name: Shell::Sun.name().into(),
        positions: base
            .dirs
            .iter()
            .map(|d| d.map(|c| c * SUN_RADIUS))
            .collect(),
        normals: base.dirs.clone(),
        colors: None,
        texcoords: base.uv,
        indices: base.indices,
        weld: Some(base.weld),
    }
}
