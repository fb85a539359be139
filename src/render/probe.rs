//! The measurement pass behind `planet compare`: the same view and normal mode as the
//! picture, but writing, per pixel, the shading normal, the surface point and the
//! triangle, so the normals' error and the faceting can be measured on the CPU
//! ([`super::metrics`]). Single-sampled: each pixel is one surface point.

use super::gpu::Gpu;
use super::gpu_mesh::Vertex;
use super::offscreen::{check_size, read_texture, target_texture};
use super::renderer::Renderer;
use super::wgsl::PROBE_SHELL_BASE;
use super::{DEPTH_FORMAT, View};
use crate::error::RenderError;
use crate::mesh::Mesh;
use crate::planet::Planet;
use crate::shell::Shell;
use wgpu::util::DeviceExt;

/// The shells the probe measures: the displaced ones (the atmosphere is a plain sphere in
/// front of them and is left out, as is the sun).
pub(crate) const MEASURED: [Shell; 3] = [Shell::Ground, Shell::Water, Shell::Clouds];

/// What the probe read back, row-major, top row first.
#[derive(Clone, Debug)]
pub struct ProbeBuffers {
    pub width: u32,
    pub height: u32,
    /// Shading normal (xyz) and the shell's index + `render::wgsl::PROBE_SHELL_BASE` (w; 0 where no
    /// measured shell was hit).
    pub normal: Vec<[f32; 4]>,
    /// The interpolated surface point `q` (xyz) and the triangle number + 1 within its
    /// shell (w; 0: none).
    pub position: Vec<[f32; 4]>,
}

impl ProbeBuffers {
    /// The shell hit at pixel `i`, if any.
    pub fn shell(&self, i: usize) -> Option<Shell> {
        // The measured shells: ground, water and clouds.
        let base = PROBE_SHELL_BASE as usize;
        let id = self.normal[i][3].round() as usize;
        (base..base + 3)
            .contains(&id)
            .then(|| Shell::ALL[id - base])
    }

    /// The triangle hit at pixel `i` (0: none).
    pub fn triangle(&self, i: usize) -> u32 {
        self.position[i][3] as u32
    }
}

/// `mesh` without its index buffer (three vertices per triangle), tagged with `shell`.
fn unindexed(mesh: &Mesh, shell: Shell) -> Vec<Vertex> {
    mesh.indices
        .iter()
        .map(|&i| Vertex {
            position: mesh.positions[i as usize],
            normal: mesh.normals[i as usize],
            aux: [(shell.index() as u32 + PROBE_SHELL_BASE) as f32, 0.0],
        })
        .collect()
}

const TARGETS: [wgpu::TextureFormat; 2] = [
    wgpu::TextureFormat::Rgba32Float,
    wgpu::TextureFormat::Rgba32Float,
];

/// The probe's pipeline and the measured shells' unindexed vertices.
pub struct Probe {
    pipeline: wgpu::RenderPipeline,
    shells: Vec<(wgpu::Buffer, u32)>,
}

impl Probe {
    pub fn new(gpu: &Gpu, renderer: &Renderer, planet: &Planet) -> Probe {
        let targets = TARGETS.map(|format| {
            Some(wgpu::ColorTargetState {
                format,
                blend: None,
                write_mask: wgpu::ColorWrites::ALL,
            })
        });
        let pipeline = gpu
            .device
            .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some("probe"),
                layout: Some(&renderer.layout),
                vertex: wgpu::VertexState {
                    module: &renderer.module,
                    entry_point: Some("vs_probe"),
                    compilation_options: Default::default(),
                    buffers: &[Some(Vertex::LAYOUT)],
                },
                primitive: wgpu::PrimitiveState {
                    cull_mode: Some(wgpu::Face::Back),
                    ..Default::default()
                },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(true),
                    depth_compare: Some(wgpu::CompareFunction::Less),
                    stencil: Default::default(),
                    bias: Default::default(),
                }),
                multisample: Default::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &renderer.module,
                    entry_point: Some("fs_probe"),
                    compilation_options: Default::default(),
                    targets: &targets,
                }),
                multiview_mask: None,
                cache: None,
            });
        let shells = MEASURED
            .iter()
            .map(|&s| {
                let v = unindexed(&planet[s], s);
                let buf = gpu
                    .device
                    .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                        label: Some("probe vertices"),
                        contents: bytemuck::cast_slice(&v),
                        usage: wgpu::BufferUsages::VERTEX,
                    });
                (buf, v.len() as u32)
            })
            .collect();
        Probe { pipeline, shells }
    }

    /// Renders the probe for `view` (visibility of the measured shells as in `view`).
    pub fn capture(
        &self,
        gpu: &Gpu,
        renderer: &Renderer,
        width: u32,
        height: u32,
        view: &View,
        look: &super::Look,
    ) -> Result<ProbeBuffers, RenderError> {
        check_size(width, height)?;
        let size = [width, height];
        let viewport = [0.0, 0.0, width as f32, height as f32];
        renderer.write_uniform(gpu, view, look, viewport);
        let textures = TARGETS.map(|f| target_texture(gpu, size, f));
        let views = textures
            .each_ref()
            .map(|t| t.create_view(&Default::default()));
        let depth = gpu
            .device
            .create_texture(&wgpu::TextureDescriptor {
                label: Some("probe depth"),
                size: textures[0].size(),
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: DEPTH_FORMAT,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                view_formats: &[],
            })
            .create_view(&Default::default());
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        {
            let attachments = views.each_ref().map(|v| {
                Some(wgpu::RenderPassColorAttachment {
                    view: v,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                        store: wgpu::StoreOp::Store,
                    },
                })
            });
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("probe"),
                color_attachments: &attachments,
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &depth,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &renderer.bind_group, &[]);
            for (shell, (buf, count)) in MEASURED.iter().zip(&self.shells) {
                if view.visible.has(*shell) && *count > 0 {
                    pass.set_vertex_buffer(0, buf.slice(..));
                    pass.draw(0..*count, 0..1);
                }
            }
        }
        gpu.queue.submit([encoder.finish()]);
        let normal = read_texture(gpu, &textures[0], 16)?;
        let position = read_texture(gpu, &textures[1], 16)?;
        Ok(ProbeBuffers {
            width,
            height,
            normal: bytemuck::pod_collect_to_vec(&normal),
            position: bytemuck::pod_collect_to_vec(&position),
        })
    }
}
