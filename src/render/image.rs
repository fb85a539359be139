//! An 8-bit RGBA image in memory, and writing it as PNG (atomically, as exports are).

use crate::error::ExportError;
use std::path::Path;

/// Row-major RGBA pixels, top row first.
#[derive(Clone, Debug, PartialEq)]
pub struct RgbaImage {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<[u8; 4]>,
}

impl RgbaImage {
    /// A `width x height` image filled with `fill`.
    pub fn new(width: u32, height: u32, fill: [u8; 4]) -> RgbaImage {
        RgbaImage {
            width,
            height,
            pixels: vec![fill; width as usize * height as usize],
        }
    }

    pub fn get(&self, x: u32, y: u32) -> [u8; 4] {
        self.pixels[y as usize * self.width as usize + x as usize]
    }

    pub fn put(&mut self, x: u32, y: u32, c: [u8; 4]) {
        if x < self.width && y < self.height {
            self.pixels[y as usize * self.width as usize + x as usize] = c;
        }
    }

    /// Copies `src` with its top-left corner at `(x, y)`, clipped to this image.
    pub fn blit(&mut self, src: &RgbaImage, x: u32, y: u32) {
        for sy in 0..src.height {
            for sx in 0..src.width {
                self.put(x + sx, y + sy, src.get(sx, sy));
            }
        }
    }

    /// The `w x h` region at `(x, y)` scaled up `k` times, nearest neighbour (pixels stay
    /// visible as pixels, as a zoomed inset should show them).
    pub fn zoom(&self, x: u32, y: u32, w: u32, h: u32, k: u32) -> RgbaImage {
        let mut out = RgbaImage::new(w * k, h * k, [0, 0, 0, 255]);
        for oy in 0..h * k {
            for ox in 0..w * k {
                let (sx, sy) = (x + ox / k, y + oy / k);
                if sx < self.width && sy < self.height {
                    out.put(ox, oy, self.get(sx, sy));
                }
            }
        }
        out
    }

    /// The image `k` times smaller, each pixel the mean of a `k x k` block.
    pub fn shrink(&self, k: u32) -> RgbaImage {
        let k = k.max(1);
        let (w, h) = (self.width / k, self.height / k);
        let mut out = RgbaImage::new(w.max(1), h.max(1), [0, 0, 0, 255]);
        for y in 0..h {
            for x in 0..w {
                let mut sum = [0u32; 4];
                for dy in 0..k {
                    for dx in 0..k {
                        let c = self.get(x * k + dx, y * k + dy);
                        for i in 0..4 {
                            sum[i] += c[i] as u32;
                        }
                    }
                }
                out.put(x, y, sum.map(|s| (s / (k * k)) as u8));
            }
        }
        out
    }

    /// A `thickness`-pixel rectangle outline.
    pub(crate) fn outline(&mut self, x: u32, y: u32, w: u32, h: u32, thickness: u32, c: [u8; 4]) {
        for t in 0..thickness {
            for i in 0..w {
                self.put(x + i, y + t, c);
                self.put(x + i, (y + h).saturating_sub(1 + t), c);
            }
            for j in 0..h {
                self.put(x + t, y + j, c);
                self.put((x + w).saturating_sub(1 + t), y + j, c);
            }
        }
    }

    /// The image as a PNG file (RGB: every pixel is opaque).
    pub fn encode_png(&self) -> Result<Vec<u8>, ExportError> {
        let mut bytes = Vec::new();
        let mut enc = png::Encoder::new(&mut bytes, self.width, self.height);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_compression(png::Compression::Fast);
        let rgb: Vec<u8> = self
            .pixels
            .iter()
            .flat_map(|p| [p[0], p[1], p[2]])
            .collect();
        enc.write_header()
            .and_then(|mut w| w.write_image_data(&rgb))
            .map_err(|e| ExportError::Format(format!("PNG encoding failed: {e}")))?;
        Ok(bytes)
    }

    /// Writes the image as PNG to `path` atomically: a failure leaves no file behind and
    /// any earlier file unchanged.
    pub fn write_png(&self, path: &Path) -> Result<(), ExportError> {
        let bytes = self.encode_png()?;
        crate::atomic::write_file(path, bytes)
    }

    /// Reads a PNG file (8-bit RGB or RGBA).
    pub fn read_png(path: &Path) -> Result<RgbaImage, String> {
        let file = std::fs::File::open(path).map_err(|e| e.to_string())?;
        let mut reader = png::Decoder::new(std::io::BufReader::new(file))
            .read_info()
            .map_err(|e| e.to_string())?;
        let mut buf = vec![0; reader.output_buffer_size().ok_or("PNG too large")?];
        let info = reader.next_frame(&mut buf).map_err(|e| e.to_string())?;
        let channels = match info.color_type {
            png::ColorType::Rgb => 3,
            png::ColorType::Rgba => 4,
            other => return Err(format!("unsupported PNG colour type {other:?}")),
        };
        let pixels = buf[..info.buffer_size()]
            .chunks_exact(channels)
            .map(|c| [c[0], c[1], c[2], if channels == 4 { c[3] } else { 255 }])
            .collect();
        Ok(RgbaImage {
            width: info.width,
            height: info.height,
            pixels,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn png_round_trips() {
        let mut img = RgbaImage::new(5, 3, [10, 20, 30, 255]);
        img.put(4, 2, [200, 100, 0, 255]);
        let dir = std::env::temp_dir().join(format!("lp-png-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("t.png");
        img.write_png(&path).unwrap();
        assert_eq!(RgbaImage::read_png(&path).unwrap(), img);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn zoom_repeats_pixels() {
        let mut img = RgbaImage::new(2, 2, [0, 0, 0, 255]);
        img.put(1, 0, [255, 0, 0, 255]);
        let z = img.zoom(0, 0, 2, 2, 3);
        assert_eq!((z.width, z.height), (6, 6));
        assert_eq!(z.get(3, 2), [255, 0, 0, 255]);
        assert_eq!(z.get(2, 2), [0, 0, 0, 255]);
    }
}
