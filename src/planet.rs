//! A whole planet: the five shells of the original, built from validated parameters.

use crate::mesh::Mesh;
use crate::normals;
use crate::params::{NormalMethod, Params};
use crate::shells;
use crate::sphere::BaseSphere;

/// The shells in the original's draw order, then the sun.
#[derive(Clone, Debug)]
pub struct Planet {
    pub ground: Mesh,
    pub water: Mesh,
    pub clouds: Mesh,
    pub atmosphere: Mesh,
    pub sun: Mesh,
}

/// The stages of [`Planet::build`], for progress reporting.
pub const BUILD_STAGES: [&str; 5] = ["ground", "water", "clouds", "atmosphere", "sun"];

impl Planet {
    /// Builds every shell. `progress` is called after each stage with its name.
    pub fn build(params: &Params, mut progress: impl FnMut(&str)) -> Planet {
        let base = BaseSphere::new(params.sphere, params.segments);
        let method = params.normals;
        let finish = |mut m: Mesh| {
            normals::apply(&mut m, method);
            m
        };
        let ground = finish(shells::ground(params, &base));
        progress("ground");
        let water = finish(shells::water(params, &base));
        progress("water");
        // The clouds average their normals themselves, over the whole shell before the
        // cut (see `shells::clouds`); averaging the cut shell again would bend them at the
        // cut. Only the flat step remains.
        let mut clouds = shells::clouds(params, &base);
        if method == NormalMethod::Flat {
            normals::apply(&mut clouds, method);
        }
        progress("clouds");
        let atmosphere = finish(shells::atmosphere(params, &base));
        progress("atmosphere");
        let sun = shells::sun();
        progress("sun");
        Planet {
            ground,
            water,
            clouds,
            atmosphere,
            sun,
        }
    }

    /// The shells in export order: ground, water, clouds, atmosphere, sun.
    pub fn meshes(&self) -> [&Mesh; 5] {
        [
            &self.ground,
            &self.water,
            &self.clouds,
            &self.atmosphere,
            &self.sun,
        ]
    }
}
