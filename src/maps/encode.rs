//! The maps' file formats, written row band by row band: PNG (8 or 16 bits, grey or RGB),
//! and a 32-bit float TIFF (a baseline TIFF: one uncompressed little-endian strip, which
//! Pillow reads in `tests/tools/python_maps.py`).

use std::io::{self, Write};
use std::sync::{Arc, Mutex};

/// The texels of one band of one map, row-major, `channels` samples a texel.
#[derive(Clone, Debug, PartialEq)]
pub enum Texels {
    U8(Vec<u8>),
    U16(Vec<u16>),
    F32(Vec<f32>),
}

impl Texels {
    pub fn len(&self) -> usize {
        match self {
            Texels::U8(v) => v.len(),
            Texels::U16(v) => v.len(),
            Texels::F32(v) => v.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Appends `other` (of the same type).
    pub fn extend(&mut self, other: Texels) {
        match (self, other) {
            (Texels::U8(a), Texels::U8(b)) => a.extend(b),
            (Texels::U16(a), Texels::U16(b)) => a.extend(b),
            (Texels::F32(a), Texels::F32(b)) => a.extend(b),
            _ => unreachable!("a map's bands share one sample type"),
        }
    }

    /// The bytes as the file holds them: PNG's 16-bit samples big-endian, TIFF's floats
    /// little-endian.
    fn file_bytes(&self) -> Vec<u8> {
        match self {
            Texels::U8(v) => v.clone(),
            Texels::U16(v) => v.iter().flat_map(|x| x.to_be_bytes()).collect(),
            Texels::F32(v) => v.iter().flat_map(|x| x.to_le_bytes()).collect(),
        }
    }
}

/// How a map's file holds its samples.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sample {
    U8,
    U16,
    F32,
}

impl Sample {
    pub fn bits(self) -> u32 {
        match self {
            Sample::U8 => 8,
            Sample::U16 => 16,
            Sample::F32 => 32,
        }
    }

    pub fn extension(self) -> &'static str {
        match self {
            Sample::F32 => "tif",
            _ => "png",
        }
    }
}

/// Where a PNG stream puts its bytes until a band is done: the encoder then moves them to
/// its file (png's stream writer must own its output).
#[derive(Clone, Default)]
struct Spool(Arc<Mutex<Vec<u8>>>);

impl Write for Spool {
    fn write(&mut self, bytes: &[u8]) -> io::Result<usize> {
        self.0
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .extend_from_slice(bytes);
        Ok(bytes.len())
    }
    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}

impl Spool {
    /// Moves what is spooled to `out`.
    fn drain_to(&self, out: &mut impl Write) -> io::Result<()> {
        let mut v = self.0.lock().unwrap_or_else(|e| e.into_inner());
        out.write_all(&v)?;
        v.clear();
        Ok(())
    }
}

/// A map's file being written into `W`: its header is out, its rows follow band by band.
pub struct Encoder<W: Write> {
    out: W,
    png: Option<(png::StreamWriter<'static, Spool>, Spool)>,
}

impl<W: Write> Encoder<W> {
    /// Starts a `width` x `height` file of `channels` (1 or 3) samples of `sample` in `out`.
    pub fn new(
        mut out: W,
        width: u32,
        height: u32,
        channels: u32,
        sample: Sample,
    ) -> io::Result<Encoder<W>> {
        if sample == Sample::F32 {
            debug_assert_eq!(channels, 1, "the float maps have one channel");
            out.write_all(&tiff_header(width, height))?;
            return Ok(Encoder { out, png: None });
        }
        let spool = Spool::default();
        let mut enc = png::Encoder::new(spool.clone(), width, height);
        enc.set_color(match channels {
            1 => png::ColorType::Grayscale,
            _ => png::ColorType::Rgb,
        });
        enc.set_depth(match sample {
            Sample::U8 => png::BitDepth::Eight,
            _ => png::BitDepth::Sixteen,
        });
        enc.set_compression(png::Compression::Fast);
        let writer = enc.write_header().map_err(io::Error::other)?;
        let stream = writer.into_stream_writer().map_err(io::Error::other)?;
        spool.drain_to(&mut out)?;
        Ok(Encoder {
            out,
            png: Some((stream, spool)),
        })
    }

    /// Writes the next rows.
    pub fn write(&mut self, texels: &Texels) -> io::Result<()> {
        let bytes = texels.file_bytes();
        match &mut self.png {
            Some((stream, spool)) => {
                stream.write_all(&bytes)?;
                spool.drain_to(&mut self.out)
            }
            None => self.out.write_all(&bytes),
        }
    }

    /// Ends the file once every row is written.
    pub fn finish(mut self) -> io::Result<()> {
        if let Some((stream, spool)) = self.png.take() {
            stream.finish().map_err(io::Error::other)?;
            spool.drain_to(&mut self.out)?;
        }
        self.out.flush()
    }
}

/// The largest float TIFF: classic TIFF's offsets are 32-bit.
pub(super) const MAX_TIFF_BYTES: u64 = u32::MAX as u64 - 4096;

/// A little-endian TIFF header and its one IFD, for an uncompressed one-channel float
/// image whose one strip follows at once.
fn tiff_header(width: u32, height: u32) -> Vec<u8> {
    const TAGS: u16 = 11;
    let ifd = 8u32;
    let data = ifd + 2 + TAGS as u32 * 12 + 4;
    let (short, long) = (3u16, 4u16);
    // (tag, type, value), in ascending tag order as TIFF requires: width, height, 32 bits,
    // no compression, black is zero, the strip's offset, one sample a pixel, one strip of
    // every row, its bytes, chunky, IEEE floats.
    let entries: [(u16, u16, u32); TAGS as usize] = [
        (256, long, width),
        (257, long, height),
        (258, short, 32),
        (259, short, 1),
        (262, short, 1),
        (273, long, data),
        (277, short, 1),
        (278, long, height),
        (279, long, width * height * 4),
        (284, short, 1),
        (339, short, 3),
    ];
    let mut h = Vec::with_capacity(data as usize);
    h.extend_from_slice(b"II");
    h.extend_from_slice(&42u16.to_le_bytes());
    h.extend_from_slice(&ifd.to_le_bytes());
    h.extend_from_slice(&TAGS.to_le_bytes());
    for (tag, ty, value) in entries {
        h.extend_from_slice(&tag.to_le_bytes());
        h.extend_from_slice(&ty.to_le_bytes());
        h.extend_from_slice(&1u32.to_le_bytes());
        if ty == short {
            h.extend_from_slice(&(value as u16).to_le_bytes());
            h.extend_from_slice(&[0, 0]);
        } else {
            h.extend_from_slice(&value.to_le_bytes());
        }
    }
    h.extend_from_slice(&0u32.to_le_bytes());
    debug_assert_eq!(h.len(), data as usize);
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_float_tiff_holds_its_samples_after_the_header() {
        let values = vec![1.5, -2.0, 3.25, 0.0, 7.0, 1e-3];
        let mut bytes = Vec::new();
        let mut enc = Encoder::new(&mut bytes, 3, 2, 1, Sample::F32).unwrap();
        enc.write(&Texels::F32(values.clone())).unwrap();
        enc.finish().unwrap();
        assert_eq!(&bytes[..4], b"II\x2a\x00");
        assert_eq!(bytes.len(), tiff_header(3, 2).len() + 24);
        let tail: Vec<f32> = bytes[bytes.len() - 24..]
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
            .collect();
        assert_eq!(tail, values);
    }
}
