//! Colour helpers: GLSL's `smoothstep` and `mix` (over any [`Real`]), and the sRGB
//! transfer function.

use crate::noise::Real;

/// GLSL `smoothstep(e0, e1, x)`: `h^2 (3 - 2h)`, `h = clamp((x - e0) / (e1 - e0), 0, 1)`,
/// also for `e0 > e1` (a falling edge), as the original's pole rule uses it.
#[inline(always)]
pub fn smoothstep<R: Real>(e0: R, e1: R, x: R) -> R {
    let h = (x - e0).div(e1 - e0).max(R::splat(0.0)).min(R::splat(1.0));
    h * h * (R::splat(3.0) - R::splat(2.0) * h)
}

/// GLSL `mix(a, b, w) = a + w (b - a)`, per component, `w` not clamped.
#[inline(always)]
pub fn mix3<R: Real>(a: [R; 3], b: [R; 3], w: R) -> [R; 3] {
    [
        a[0] + w * (b[0] - a[0]),
        a[1] + w * (b[1] - a[1]),
        a[2] + w * (b[2] - a[2]),
    ]
}

/// The sRGB electro-optical transfer function (IEC 61966-2-1): display value to linear.
/// The original wrote its colours straight to an 8-bit sRGB display; glTF colours are
/// linear, so this makes Blender show the original's colours.
#[inline]
pub fn srgb_to_linear(c: f32) -> f32 {
    let c = c.clamp(0.0, 1.0);
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// [`srgb_to_linear`] per component.
pub fn srgb_to_linear3(c: [f32; 3]) -> [f32; 3] {
    c.map(srgb_to_linear)
}
