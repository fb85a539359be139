//! Colour helpers: GLSL's `smoothstep`, and the sRGB transfer function.

/// GLSL `smoothstep(e0, e1, x)`: `h^2 (3 - 2h)`, `h = clamp((x - e0) / (e1 - e0), 0, 1)`,
/// also for `e0 > e1` (a falling edge), as the original's pole rule uses it.
#[inline(always)]
pub fn smoothstep(e0: f32, e1: f32, x: f32) -> f32 {
    let h = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    h * h * (3.0 - 2.0 * h)
}

/// GLSL `mix(a, b, w) = a + w (b - a)`, per component, `w` not clamped.
#[inline(always)]
pub fn mix3(a: [f32; 3], b: [f32; 3], w: f32) -> [f32; 3] {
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
