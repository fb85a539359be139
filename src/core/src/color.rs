//! Colour helpers: GLSL's `smoothstep` and `mix` (over any [`Real`]), and the sRGB
//! transfer function.

use crate::simd::Real;
use std::sync::LazyLock;

/// GLSL `smoothstep(e0, e1, x)`: `h^2 (3 - 2h)`, `h = clamp((x - e0) / (e1 - e0), 0, 1)`,
/// also for `e0 > e1` (a falling edge), as the original's pole rule uses it.
#[inline(always)]
pub(crate) fn smoothstep<R: Real>(e0: R, e1: R, x: R) -> R {
    let h = (x - e0).div(e1 - e0).max(R::splat(0.0)).min(R::splat(1.0));
    h * h * (R::splat(3.0) - R::splat(2.0) * h)
}

/// GLSL `mix(a, b, w) = a + w (b - a)`, per component, `w` not clamped.
#[inline(always)]
pub(crate) fn mix3<R: Real>(a: [R; 3], b: [R; 3], w: R) -> [R; 3] {
    [
        a[0] + w * (b[0] - a[0]),
        a[1] + w * (b[1] - a[1]),
        a[2] + w * (b[2] - a[2]),
    ]
}

/// The sRGB curve's constants (IEC 61966-2-1): the one source of this file's curves, the
/// WGSL prelude's `SRGB_*` and the Blender scene's (`scene.json`'s `srgb`). Above the knee
/// a display value `v` is `SCALE l^(1 / GAMMA) - OFFSET` of linear `l`; below, `SLOPE l`.
pub mod srgb {
    pub const GAMMA: f64 = 2.4;
    pub const SCALE: f64 = 1.055;
    pub const OFFSET: f64 = 0.055;
    pub const SLOPE: f64 = 12.92;
    /// The knee as a display value, and as a linear one.
    pub const DISPLAY_KNEE: f64 = 0.04045;
    pub const LINEAR_KNEE: f64 = 0.0031308;
}

/// The sRGB electro-optical transfer function (IEC 61966-2-1): display value to linear.
/// The original wrote its colours straight to an 8-bit sRGB display; glTF colours are
/// linear, so this makes Blender show the original's colours.
///
/// Evaluated from a 4096-interval table of the exact curve (computed once in f64) with
/// linear interpolation: the interpolation error is below 3e-8 (the curve's second
/// derivative is under 3.4), it costs a few nanoseconds instead of a `powf`, and its
/// result does not depend on the platform's libm (only on f64 `powf` rounding to the same
/// f32, which it does everywhere in practice).
#[inline]
pub fn srgb_to_linear(c: f32) -> f32 {
    srgb_to_linear_r(c)
}

/// Intervals of the [`srgb_to_linear`] table.
const STEPS: usize = 4096;

/// Entry `i`: the exact curve at the ends of interval `i`.
static SRGB_TABLE: LazyLock<Vec<[f32; 4]>> = LazyLock::new(|| {
    let at = |i: usize| srgb_to_linear_exact(i as f64 / STEPS as f64) as f32;
    (0..STEPS).map(|i| [at(i), at(i + 1), 0.0, 0.0]).collect()
});

/// [`srgb_to_linear`] over any [`Real`] (SIMD lanes read the table with a gather).
#[inline(always)]
pub(crate) fn srgb_to_linear_r<R: Real>(c: R) -> R {
    let x = c.max(R::splat(0.0)).min(R::splat(1.0)) * R::splat(STEPS as f32);
    let i = x.floor().min(R::splat((STEPS - 1) as f32));
    let [a, b] = i.lookup(&SRGB_TABLE);
    a + (x - i) * (b - a)
}

/// The sRGB curve in f64, from its definition.
pub fn srgb_to_linear_exact(c: f64) -> f64 {
    if c <= srgb::DISPLAY_KNEE {
        c / srgb::SLOPE
    } else {
        ((c + srgb::OFFSET) / srgb::SCALE).powf(srgb::GAMMA)
    }
}

/// [`srgb_to_linear`] per component.
pub fn srgb_to_linear3(c: [f32; 3]) -> [f32; 3] {
    c.map(srgb_to_linear)
}

/// The inverse of [`srgb_to_linear`] (linear to display value), to within f32 rounding.
/// In f64, rounded once: f32 `powf` differs between libms (WebAssembly's and glibc's), and
/// the OBJ colours must be the same bytes in the browser as on the desktop.
pub fn linear_to_srgb(c: f32) -> f32 {
    let c = c.clamp(0.0, 1.0);
    // The f64 constants as f32 are the f32 literals they replace (each the nearest f32).
    let s = if c <= srgb::LINEAR_KNEE as f32 {
        c * srgb::SLOPE as f32
    } else {
        (srgb::SCALE * (c as f64).powf(1.0 / srgb::GAMMA) - srgb::OFFSET) as f32
    };
    debug_assert!((srgb_to_linear(s) - c).abs() < 1e-4);
    s
}
