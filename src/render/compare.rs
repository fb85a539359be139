//! The picture of `planet compare`: the same view in each shading mode side by side (CPU
//! normals, derivative normals, per-pixel normals), each labelled and with a zoomed inset
//! of the same region, as Figure 5 of the paper zooms in on the facets.

use super::image::RgbaImage;
use crate::scene::LIGHT_POSITION;
use crate::scene::OrbitCamera;
use crate::shells::PLANET_RADIUS;
use glam::Vec3;

/// How many times the inset enlarges its region.
pub(crate) const INSET_ZOOM: u32 = 3;
const FRAME: [u8; 4] = [255, 220, 0, 255];
const TEXT: [u8; 4] = [255, 255, 255, 255];

/// The inset's source region, `(x, y, side)` in pixels: a square of a tenth of the image
/// height around the surface point halfway between the camera's and the light's
/// directions (lit, and facing the camera), clamped inside the image.
pub(crate) fn inset_region(camera: &OrbitCamera, width: u32, height: u32) -> (u32, u32, u32) {
    let side = (height / 10).max(4);
    let to_eye = (camera.eye() - camera.target).normalize();
    let to_light = Vec3::from(LIGHT_POSITION).normalize();
    let p = camera.target + (to_eye + to_light).normalize() * PLANET_RADIUS;
    let (cx, cy) = camera
        .project(p, width as f32, height as f32)
        .unwrap_or((width as f32 / 2.0, height as f32 / 2.0));
    let clamp = |c: f32, max: u32| (c - side as f32 / 2.0).clamp(0.0, (max - side) as f32) as u32;
    (clamp(cx, width), clamp(cy, height), side)
}

/// `img` with the inset region outlined and its enlargement in the bottom-right corner.
fn with_inset(img: &RgbaImage, region: (u32, u32, u32)) -> RgbaImage {
    let (x, y, side) = region;
    let mut out = img.clone();
    let mut zoomed = img.zoom(x, y, side, side, INSET_ZOOM);
    zoomed.outline(0, 0, zoomed.width, zoomed.height, 2, FRAME);
    out.outline(x, y, side, side, 2, FRAME);
    let margin = img.height / 64;
    let zx = img.width.saturating_sub(zoomed.width + margin);
    let zy = img.height.saturating_sub(zoomed.height + margin);
    out.blit(&zoomed, zx, zy);
    out
}

/// The renders side by side, left to right, each with its label and inset; 4 white
/// pixels between them.
pub fn side_by_side(panels: &[(&RgbaImage, &str)], camera: &OrbitCamera) -> RgbaImage {
    let (w, h) = (panels[0].0.width, panels[0].0.height);
    assert!(panels.iter().all(|(p, _)| (p.width, p.height) == (w, h)));
    let region = inset_region(camera, w, h);
    let n = panels.len() as u32;
    let mut out = RgbaImage::new(w * n + 4 * (n - 1), h, [255, 255, 255, 255]);
    let scale = (h / 256).max(1);
    let m = h / 64;
    for (k, (img, label)) in panels.iter().enumerate() {
        let x = k as u32 * (w + 4);
        out.blit(&with_inset(img, region), x, 0);
        draw_text(&mut out, label, x + m, m, scale, TEXT);
    }
    out
}

/// A 5x7 bitmap glyph (rows top to bottom, bit 4 the leftmost column), for the few
/// letters the labels use.
fn glyph(c: char) -> [u8; 7] {
    match c {
        'A' => [14, 17, 17, 31, 17, 17, 17],
        'C' => [14, 17, 16, 16, 16, 17, 14],
        'D' => [30, 17, 17, 17, 17, 17, 30],
        'E' => [31, 16, 16, 30, 16, 16, 31],
        'F' => [31, 16, 16, 30, 16, 16, 16],
        'I' => [14, 4, 4, 4, 4, 4, 14],
        'L' => [16, 16, 16, 16, 16, 16, 31],
        'M' => [17, 27, 21, 21, 17, 17, 17],
        'N' => [17, 25, 21, 19, 17, 17, 17],
        'O' => [14, 17, 17, 17, 17, 17, 14],
        'P' => [30, 17, 17, 30, 16, 16, 16],
        'R' => [30, 17, 17, 30, 20, 18, 17],
        'S' => [15, 16, 16, 14, 1, 1, 30],
        'U' => [17, 17, 17, 17, 17, 17, 14],
        'X' => [17, 17, 10, 4, 10, 17, 17],
        _ => [0; 7],
    }
}

/// Draws `text` (capitals from `glyph`) at `(x, y)`, each font pixel `scale` pixels.
pub(crate) fn draw_text(img: &mut RgbaImage, text: &str, x: u32, y: u32, scale: u32, c: [u8; 4]) {
    for (k, ch) in text.chars().enumerate() {
        let rows = glyph(ch);
        let gx = x + k as u32 * 6 * scale;
        for (r, bits) in rows.iter().enumerate() {
            for col in 0..5u32 {
                if bits & (16 >> col) != 0 {
                    for dy in 0..scale {
                        for dx in 0..scale {
                            img.put(gx + col * scale + dx, y + r as u32 * scale + dy, c);
                        }
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inset_region_lies_on_the_lit_planet() {
        let cam = OrbitCamera::default();
        let (x, y, side) = inset_region(&cam, 1024, 1024);
        assert_eq!(side, 102);
        // Right of and above the centre (the light is at +x, +y), inside the planet disc.
        let (cx, cy) = (x + side / 2, y + side / 2);
        assert!(cx > 512 && cy < 512, "{cx} {cy}");
        let r = ((cx as f32 - 512.0).powi(2) + (cy as f32 - 512.0).powi(2)).sqrt();
        assert!(r < 200.0, "{r}");
    }

    #[test]
    fn side_by_side_has_every_panel_and_labels() {
        let cpu = RgbaImage::new(256, 256, [0, 0, 255, 255]);
        let dfdx = RgbaImage::new(256, 256, [0, 255, 0, 255]);
        let pixel = RgbaImage::new(256, 256, [255, 0, 0, 255]);
        let panels = [(&cpu, "CPU"), (&dfdx, "DFDX"), (&pixel, "PIXEL")];
        let out = side_by_side(&panels, &OrbitCamera::default());
        assert_eq!((out.width, out.height), (3 * 256 + 8, 256));
        assert_eq!(out.get(100, 128), [0, 0, 255, 255]);
        assert_eq!(out.get(260 + 100, 128), [0, 255, 0, 255]);
        assert_eq!(out.get(520 + 100, 128), [255, 0, 0, 255]);
        assert!(out.pixels.contains(&TEXT));
        assert!(out.pixels.contains(&FRAME));
    }
}
