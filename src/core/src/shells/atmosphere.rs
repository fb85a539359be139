//! The atmosphere shell: the radius-R sphere pushed out by the atmosphere altitude, with
//! the undisplaced sphere's normals.

use super::PLANET_RADIUS;
use crate::mesh::Mesh;
use crate::params::Params;
use crate::shell::Shell;
use crate::sphere::BaseSphere;

/// The atmosphere shell (normals: the sphere's; `build` applies the normal rule).
pub(crate) fn atmosphere(params: &Params, base: &BaseSphere) -> Mesh {
    let r = PLANET_RADIUS + params.atmosphere_altitude;
    Mesh {
        name: Shell::Atmosphere.name().into(),
        positions: base.dirs.iter().map(|d| d.map(|c| c * r)).collect(),
        normals: base.dirs.clone(),
        colors: None,
        texcoords: base.uv.clone(),
        indices: base.indices.clone(),
        weld: Some(base.weld.clone()),
    }
}
