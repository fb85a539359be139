//! Rendering without a window: into a texture, read back to memory (wgpu's
//! `render_to_texture` pattern). `planet render`, `planet compare` and the tests use it.

use super::View;
use super::gpu::Gpu;
use super::image::RgbaImage;
use super::renderer::{Look, Renderer, Target};
use crate::error::RenderError;

/// The offscreen colour format: 8-bit display values, as the original's canvas held them.
pub const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// The largest image side accepted.
pub const MAX_SIDE: u32 = crate::scene::MAX_IMAGE_SIDE;

/// Checks an image size where it enters.
pub(crate) fn check_size(width: u32, height: u32) -> Result<(), RenderError> {
    if (16..=MAX_SIDE).contains(&width) && (16..=MAX_SIDE).contains(&height) {
        Ok(())
    } else {
        Err(RenderError::Size {
            width,
            height,
            max: MAX_SIDE,
        })
    }
}

/// A `size` texture that can be rendered into and copied out.
pub(crate) fn target_texture(
    gpu: &Gpu,
    size: [u32; 2],
    format: wgpu::TextureFormat,
) -> wgpu::Texture {
    let usage = wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC;
    texture(gpu, size, format, usage, "offscreen")
}

/// A plain 2D `size` texture (one sample, one level) for `usage`.
pub fn texture(
    gpu: &Gpu,
    size: [u32; 2],
    format: wgpu::TextureFormat,
    usage: wgpu::TextureUsages,
    label: &str,
) -> wgpu::Texture {
    gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage,
        view_formats: &[],
    })
}

/// Copies `texture` (`bytes_per_pixel` per texel) back to memory, rows packed tightly.
pub(crate) fn read_texture(
    gpu: &Gpu,
    texture: &wgpu::Texture,
    bytes_per_pixel: u32,
) -> Result<Vec<u8>, RenderError> {
    let (w, h) = (texture.width(), texture.height());
    let row = w * bytes_per_pixel;
    let padded = row.next_multiple_of(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT);
    let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size: padded as u64 * h as u64,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded),
                rows_per_image: Some(h),
            },
        },
        texture.size(),
    );
    gpu.queue.submit([encoder.finish()]);
    let (tx, rx) = std::sync::mpsc::channel();
    buffer.map_async(wgpu::MapMode::Read, .., move |r| {
        let _ = tx.send(r);
    });
    gpu.wait()?;
    rx.recv()
        .map_err(|e| RenderError::Device(e.to_string()))?
        .map_err(|e| RenderError::Device(e.to_string()))?;
    let mapped = buffer
        .get_mapped_range(..)
        .map_err(|e| RenderError::Device(e.to_string()))?;
    let mut out = Vec::with_capacity((row * h) as usize);
    for y in 0..h as usize {
        let start = y * padded as usize;
        out.extend_from_slice(&mapped[start..start + row as usize]);
    }
    Ok(out)
}

/// Renders `view` of the shells in `renderer` into a new `width x height` image.
pub fn render_image(
    gpu: &Gpu,
    renderer: &mut Renderer,
    width: u32,
    height: u32,
    view: &View,
    look: &Look,
) -> Result<RgbaImage, RenderError> {
    check_size(width, height)?;
    let texture = target_texture(gpu, [width, height], renderer.format);
    let out = texture.create_view(&Default::default());
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    let target = Target::full(&out, [width, height]);
    renderer.encode(gpu, &mut encoder, target, view, look);
    gpu.queue.submit([encoder.finish()]);
    let bytes = read_texture(gpu, &texture, 4)?;
    Ok(RgbaImage {
        width,
        height,
        pixels: bytemuck::cast_slice(&bytes).to_vec(),
    })
}
