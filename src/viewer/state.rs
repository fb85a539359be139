//! The viewer's UI state: plain data, no GPU resources (egui's custom3d split). The
//! window code turns it into frames; the panel edits it.

use crate::params::Params;
use crate::render::{Shell, View};

/// A set of shells, indexed by [`Shell`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ShellSet(pub [bool; 5]);

impl ShellSet {
    pub const NONE: ShellSet = ShellSet([false; 5]);
    pub const ALL: ShellSet = ShellSet([true; 5]);

    pub fn of(shells: &[Shell]) -> ShellSet {
        let mut s = ShellSet::NONE;
        for &x in shells {
            s.0[x as usize] = true;
        }
        s
    }
    pub fn has(self, s: Shell) -> bool {
        self.0[s as usize]
    }
    pub fn union(self, o: ShellSet) -> ShellSet {
        ShellSet(std::array::from_fn(|i| self.0[i] || o.0[i]))
    }
    pub fn is_empty(self) -> bool {
        !self.0.iter().any(|&b| b)
    }
}

/// The meshes a parameter changes. Colours, opacities, the cloud density and the ground's
/// colour bands are shading inputs (uniforms), so changing them rebuilds nothing; the sea
/// level moves the water and, through the uniforms, the ground's bands.
pub fn meshes_of(key: &str) -> ShellSet {
    use Shell::*;
    match key {
        "altitude" | "surface_intensity" | "noise_offset" => ShellSet::of(&[Ground]),
        "temperature" | "sea_level" | "ocean_roughness" | "ocean_intensity" => {
            ShellSet::of(&[Water])
        }
        "cloud_animation" | "cloud_height" | "cloud_limit" | "cloud_variation" => {
            ShellSet::of(&[Clouds])
        }
        "time" => ShellSet::of(&[Water, Clouds]),
        "atmosphere_altitude" => ShellSet::of(&[Atmosphere]),
        "seed" | "normals" => ShellSet::of(&[Ground, Water, Clouds]),
        "segments" | "sphere" => ShellSet::of(&[Ground, Water, Clouds, Atmosphere]),
        "humidity" | "pole_size" | "atmosphere_color" | "atmosphere_opacity" | "cloud_color"
        | "cloud_density" => ShellSet::NONE,
        // A parameter this table does not know yet: rebuild everything (a test keeps the
        // table complete).
        _ => ShellSet::ALL,
    }
}

/// The parameter keys whose values differ between `a` and `b`.
pub fn changed_keys(a: &Params, b: &Params) -> Vec<String> {
    let (ta, tb) = (a.to_toml_table(), b.to_toml_table());
    ta.iter()
        .filter(|(k, v)| tb.get(*k) != Some(*v))
        .map(|(k, _)| k.clone())
        .collect()
}

/// The meshes to rebuild when the parameters go from `a` to `b`.
pub fn meshes_changed(a: &Params, b: &Params) -> ShellSet {
    changed_keys(a, b)
        .iter()
        .fold(ShellSet::NONE, |s, k| s.union(meshes_of(k)))
}

/// Everything the panel and the controls change.
#[derive(Clone, Debug, PartialEq)]
pub struct UiState {
    /// The parameters being edited (always valid: edits are validated as they enter).
    pub params: Params,
    pub view: View,
    /// Water and clouds animate.
    pub playing: bool,
    /// Animation speed (1 = the original's tau = 4 x seconds).
    pub speed: f32,
    /// Animation time, seconds.
    pub time_s: f32,
    /// The last message for the user (export done, screenshot saved, a rejected value).
    pub status: String,
}

impl UiState {
    pub fn new(params: Params, view: View) -> UiState {
        UiState {
            time_s: params.time / 4.0,
            params,
            view,
            playing: true,
            speed: 1.0,
            status: String::new(),
        }
    }

    /// Advances the animation clock by `dt` seconds of wall time.
    pub fn tick(&mut self, dt: f32) {
        if self.playing {
            self.time_s += dt * self.speed;
        }
    }

    /// The parameters at the current animation time (`time` = tau = 4 x seconds).
    pub fn params_now(&self) -> Params {
        let mut p = self.params.clone();
        p.time = (self.time_s * 4.0).clamp(-1.0e6, 1.0e6);
        p
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_parameter_is_in_the_rebuild_table() {
        for spec in Params::specs() {
            assert_ne!(
                meshes_of(spec.key),
                ShellSet::ALL,
                "`{}` missing from meshes_of",
                spec.key
            );
        }
    }

    #[test]
    fn changes_rebuild_only_their_shells() {
        let a = Params::default();
        let mut b = a.clone();
        b.altitude = 60.0;
        assert_eq!(meshes_changed(&a, &b), ShellSet::of(&[Shell::Ground]));
        b.cloud_color = crate::params::Color([1, 2, 3]);
        assert_eq!(meshes_changed(&a, &b), ShellSet::of(&[Shell::Ground]));
        let mut c = a.clone();
        c.pole_size = 0.3;
        assert!(meshes_changed(&a, &c).is_empty());
        assert!(meshes_changed(&a, &a).is_empty());
    }

    #[test]
    fn time_follows_the_originals_tau() {
        let mut s = UiState::new(Params::default(), View::default());
        s.tick(0.5);
        assert_eq!(s.params_now().time, 2.0);
        s.playing = false;
        s.tick(1.0);
        assert_eq!(s.params_now().time, 2.0);
    }
}
