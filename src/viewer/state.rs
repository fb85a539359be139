//! The viewer's UI state: plain data, no GPU resources (egui's custom3d split). The
//! window code turns it into frames; the panel edits it.

use crate::params::Params;
use crate::render::View;
use crate::scene::TAU_PER_SECOND;

/// Everything the panel and the controls change.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct UiState {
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
    pub(crate) fn new(params: Params, view: View) -> UiState {
        UiState {
            time_s: params.time / TAU_PER_SECOND,
            params,
            view,
            playing: true,
            speed: 1.0,
            status: String::new(),
        }
    }

    /// Advances the animation clock by `dt` seconds of wall time.
    pub(crate) fn tick(&mut self, dt: f32) {
        if self.playing {
            self.time_s += dt * self.speed;
        }
    }

    /// The original's time tau at the animation clock.
    pub(crate) fn tau(&self) -> f32 {
        self.time_s * TAU_PER_SECOND
    }

    /// The parameters at the current animation time (`time` = tau), kept in its range.
    pub(crate) fn params_now(&self) -> Params {
        let mut p = self.params.clone();
        let (lo, hi) = Params::spec("time")
            .ok()
            .and_then(|s| s.range)
            .unwrap_or((f64::MIN, f64::MAX));
        p.time = self.tau().clamp(lo as f32, hi as f32);
        p
    }
}

impl UiState {
    /// The parameters a frame is drawn with: the edited ones at `shown_tau`, the time of
    /// the water and clouds on screen. The `pixel` mode evaluates the shells' fields per
    /// fragment, so they must be the fields the meshes were built from, at the meshes'
    /// time, not the edited `time` (the animation's start) nor the clock (ahead of the
    /// meshes by the build in flight).
    pub(crate) fn drawn_params(&self, shown_tau: f32) -> Params {
        let mut p = self.params.clone();
        p.time = shown_tau;
        p
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn changes_rebuild_only_their_shells() {
        use crate::shell::{Shell, ShellSet};
        let a = Params::default();
        let mut b = a.clone();
        b.altitude = 60.0;
        assert_eq!(a.rebuilds(&b), ShellSet::of(&[Shell::Ground]));
        b.cloud_color = crate::params::Color([1, 2, 3]);
        assert_eq!(a.rebuilds(&b), ShellSet::of(&[Shell::Ground]));
        let mut c = a.clone();
        c.pole_size = 0.3;
        assert!(a.rebuilds(&c).is_empty());
        assert!(a.rebuilds(&a).is_empty());
        c.segments = 64;
        // The rings are no base sphere's: their annulus is their own.
        assert_eq!(
            a.rebuilds(&c),
            ShellSet::filter(|s| s != Shell::Sun && s != Shell::Rings)
        );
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

    /// While the planet plays, a frame is drawn with the time of the meshes on screen: the
    /// `pixel` mode's fields once stayed at the edited start time.
    #[test]
    fn frames_are_drawn_at_the_meshes_time() {
        let mut s = UiState::new(Params::default(), View::default());
        s.tick(0.5);
        let built = s.params_now();
        s.tick(0.25);
        let drawn = s.drawn_params(built.time);
        assert_eq!(drawn, built);
        assert_ne!(drawn.time, s.params.time);
        let look = crate::render::Look::new(&drawn);
        let want = crate::shells::WaterField::new(&built);
        assert_eq!(format!("{:?}", look.water), format!("{want:?}"));
    }
}
