//! Seamless loops of the animated shells (`Params::loop_period`). The original's water and
//! clouds move through 4D noise along time, which never repeats. A looped field is a
//! cross-fade of two time windows of the same field, one period apart:
//!
//! `f_loop(p, tau) = a(s) f(p, tau') + b(s) f(p, tau' - T)`, `tau' = tau mod T`,
//! `s = smoothstep(0, T, tau')`, `a = cos(pi s / 2)`, `b = sin(pi s / 2)`.
//!
//! At `tau' = 0` it is `f(p, 0)`; as `tau'` reaches `T` it becomes `f(p, 0)` again, so it
//! has period `T`; the smoothstep makes the weights' rates 0 at both ends, so the motion has
//! no kink at the loop point either. `a^2 + b^2 = 1` keeps the variance of the field where
//! the two windows are uncorrelated (a plain linear fade would drop it to one half at the
//! middle, calmer water and fewer clouds); the cost is a field of two noises, evaluated
//! twice. Where the windows are correlated (a period short against the noise's time scale)
//! the variance rises by up to `2ab`, at most 2x at the middle. Everything the shells take
//! from the field (value, gradient, the cloud cut) is the same linear combination, so the
//! normals stay exact.

use crate::color::smoothstep;

/// The two time windows of a looped field at one moment, and their weights.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Fade {
    /// `tau'` and `tau' - T`.
    pub times: [f32; 2],
    /// `a` and `b`.
    pub weights: [f32; 2],
}

impl Fade {
    /// The fade at time `tau` for a loop of `period`; `None` for `period` 0 (no loop:
    /// the original's field at `tau`).
    pub(crate) fn new(tau: f32, period: f32) -> Option<Fade> {
        if period <= 0.0 {
            return None;
        }
        let t = tau.rem_euclid(period);
        let s = smoothstep(0.0f32, period, t);
        let (b, a) = (s * std::f32::consts::FRAC_PI_2).sin_cos();
        Some(Fade {
            times: [t, t - period],
            weights: [a, b],
        })
    }
}

/// The time coordinates of a field's 4D noise input (its fourth component, before the
/// seed's offset) and their weights: what a renderer evaluating the field per fragment
/// needs to agree with the CPU bit for bit. Without a loop one window at weight 1 (the
/// second is 0 at weight 0); with one, the fade's two windows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeInputs {
    /// The fourth noise coordinate of each window.
    pub w: [f32; 2],
    /// The windows' weights.
    pub weights: [f32; 2],
}

impl TimeInputs {
    /// The inputs of a field whose fourth coordinate is `now` without a loop, and
    /// `scale(t)` at each window's time `t` of `fade` with one.
    pub(crate) fn new(now: f32, fade: Option<Fade>, scale: impl Fn(f32) -> f32) -> TimeInputs {
        match fade {
            None => TimeInputs {
                w: [now, 0.0],
                weights: [1.0, 0.0],
            },
            Some(f) => TimeInputs {
                w: [scale(f.times[0]), scale(f.times[1])],
                weights: f.weights,
            },
        }
    }
}
