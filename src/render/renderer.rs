//! The one renderer behind `planet render`, `planet compare` and `planet view`: pipelines
//! for the original's five shells, their meshes on the GPU, and `Renderer::encode`,
//! which draws a frame into any texture view (an offscreen texture or a window's surface
//! texture) in the original's draw order.

use super::gpu::Gpu;
use super::gpu_mesh::{GpuMesh, Vertex, pack};
use super::wgsl::uniform_struct;
use super::{DEPTH_FORMAT, Shading, View, shader_source};
use crate::material::{Phong, phong};
use crate::params::Params;
use crate::planet::Planet;
use crate::scene::OrbitCamera;
use crate::shell::{PerShell, Shell};
use crate::shells::gas::{GasGiant, consts::MAX_STORMS};
use crate::shells::lights::NightLights;
use crate::shells::rings::{self, RING_TEXELS};
use crate::shells::{BAND_ALTITUDE, CloudField, GroundField, OCTAVES, Tilt, WaterField};

/// The wireframe's colour: black, mostly opaque.
const WIRE_COLOR: [f32; 4] = [0.0, 0.0, 0.0, 0.6];

uniform_struct! {
    /// A shell's Phong material, from the table the exporters use (`src/material.rs`).
    pub struct MaterialUniform as "Material" {
        /// rgb: ambient term; a: opacity.
        ambient: [f32; 4],
        /// rgb: diffuse colour; a: shininess.
        diffuse: [f32; 4],
        /// rgb: specular colour.
        specular: [f32; 4],
    }
}

uniform_struct! {
    /// The renderer's one uniform, the GPU form of a `View` and a `Look`: the camera, the
    /// light, the modes, the materials (one slot per shell, in `Shell` order) and the
    /// fields.
    pub struct ViewUniform as "View" {
        view_proj: [f32; 16],
        /// xyz: camera position.
        eye: [f32; 4],
        /// xyz: the point light's position L.
        light: [f32; 4],
        /// x: viewport left edge and y: its width (pixels); z: split column (pixels).
        viewport: [f32; 4],
        /// x: sea level O; y: pole size P; z: band altitude D; w: 1 for the grey palette.
        ground: [f32; 4],
        /// The axial tilt (`shells::Tilt`): x: cos, y: sin; z: 1 where the planet is tilted.
        tilt: [f32; 4],
        /// The rings: x: inner radius, y: outer radius; z: 1 where they are on.
        rings: [f32; 4],
        /// The night lights (`shells::lights`): rgb: their display colour; w: their
        /// intensity (0: off).
        night: [f32; 4],
        /// xyz: the towns' noise offset; w: the density.
        night_towns: [f32; 4],
        /// xyz: the regions' noise offset.
        night_regions: [f32; 4],
        /// A gas giant (`shells::gas`): x: bands, y: turbulence, z: drift; w: 1 where the
        /// surface is gas.
        gas: [f32; 4],
        /// rgb: the zones' colour (display values); w: the number of storms.
        gas_zone: [f32; 4],
        gas_belt: [f32; 4],
        gas_storm: [f32; 4],
        /// xyz: the wave noise's offset.
        gas_offset: [f32; 4],
        /// x, y: the loop's two window times (x alone without a loop); z, w: their weights.
        gas_time: [f32; 4],
        /// Per storm: latitude, longitude, radius, spin.
        storms: [[f32; 4]; MAX_STORMS],
        /// x: the shading mode (`SHADING_*`); y: 1 if the target is sRGB.
        modes: [u32; 4],
        /// rgba: wireframe colour.
        wire: [f32; 4],
        /// Indexed by `SHELL_*`.
        materials: [MaterialUniform; Shell::COUNT],
        fields: FieldsUniform,
    }
}

/// What the shading takes from the parameters (everything else is in the meshes): the
/// materials, and the fields the `pixel` mode evaluates per fragment.
#[derive(Clone, Debug)]
pub struct Look {
    /// The shells' Phong materials, in [`Shell`] order (the exporters' table).
    pub(crate) materials: [Phong; Shell::COUNT],
    pub ground: GroundField,
    pub water: WaterField,
    pub clouds: CloudField,
    pub tilt: Option<Tilt>,
    /// The rings' radii, where they are on.
    pub rings: Option<[f32; 2]>,
    /// The rings' texture (`shells::rings::ring_texels`), which their shadow reads too;
    /// empty where they are off (the viewer makes a `Look` every frame).
    pub ring_texels: Vec<[u8; 4]>,
    /// The light's position (`scene::light_position`).
    pub light: [f32; 3],
    pub night_lights: Option<NightLights>,
    pub gas: Option<GasGiant>,
}

impl Look {
    pub fn new(params: &Params) -> Look {
        let on = params.shells().has(Shell::Rings);
        Look {
            materials: Shell::ALL.map(|s| phong(s, params)),
            ground: GroundField::new(params),
            water: WaterField::new(params),
            clouds: CloudField::new(params),
            tilt: Tilt::of(params),
            rings: on.then(|| rings::ring_radii(params)),
            ring_texels: if on {
                rings::ring_texels(params)
            } else {
                Vec::new()
            },
            light: crate::scene::light_position(params),
            night_lights: NightLights::of(params),
            gas: GasGiant::of(params),
        }
    }
}

uniform_struct! {
    /// The shells' fields, for the per-fragment normal of the `pixel` mode, as the CPU's
    /// fields compute them.
    pub(crate) struct FieldsUniform as "Fields" {
        /// The ground's octave frequencies f_1..f_9 (x, y, z, w of each; three unused).
        frequencies: [[f32; 4]; OCTAVES.div_ceil(4)],
        /// xyz: the ground's noise offset; w: its altitude A.
        ground: [f32; 4],
        /// x: rho, y: k, z: k tau, w: the sea level O.
        water: [f32; 4],
        water_offset: [f32; 4],
        /// x: cv, y: cv tau ca, z: ch.
        clouds: [f32; 4],
        cloud_offset: [f32; 4],
        /// A loop's cross-fade (`shells::Fade`): x, y: the weights a, b of the two time
        /// windows (1, 0 without a loop; then water.z and clouds.y are the first
        /// window's); z: k tau_b; w: cv tau_b ca.
        fade: [f32; 4],
    }
}

impl FieldsUniform {
    /// The fields' inputs, as the fields themselves give them (`time_inputs`), so the
    /// per-fragment noise is the CPU's, window for window.
    fn new(look: &Look) -> FieldsUniform {
        let (g, w, c) = (&look.ground, &look.water, &look.clouds);
        let mut frequencies = [[0.0; 4]; OCTAVES.div_ceil(4)];
        for (k, f) in g.frequencies.iter().enumerate() {
            frequencies[k / 4][k % 4] = *f;
        }
        let (wt, ct) = (w.time_inputs(), c.time_inputs());
        // Water and clouds share the loop (one period, one clock), so one pair of weights.
        debug_assert_eq!(wt.weights, ct.weights);
        FieldsUniform {
            frequencies,
            ground: [g.offset[0], g.offset[1], g.offset[2], g.altitude],
            water: [w.roughness, w.intensity, wt.w[0], w.sea_level],
            water_offset: w.offset,
            clouds: [c.variation, ct.w[0], c.height, 0.0],
            cloud_offset: c.offset,
            fade: [wt.weights[0], wt.weights[1], wt.w[1], ct.w[1]],
        }
    }
}

/// `f` of an optional layer's data, or zeros where the layer is off (the uniform's vectors).
fn or_zero<T>(layer: &Option<T>, f: impl Fn(&T) -> [f32; 4]) -> [f32; 4] {
    layer.as_ref().map_or([0.0; 4], f)
}

/// Pixels of the target to draw into: `[x, y, width, height]`.
pub(crate) type Viewport = [f32; 4];

/// Where a frame goes: a view of a `size` texture in [`Renderer::format`], drawn inside
/// `viewport` (the window's area right of the panel, or the whole texture).
#[derive(Clone, Copy)]
pub(crate) struct Target<'a> {
    pub view: &'a wgpu::TextureView,
    pub size: [u32; 2],
    pub viewport: Viewport,
}

impl<'a> Target<'a> {
    /// The whole of a `size` texture.
    pub(crate) fn full(view: &'a wgpu::TextureView, size: [u32; 2]) -> Target<'a> {
        Target {
            view,
            size,
            viewport: [0.0, 0.0, size[0] as f32, size[1] as f32],
        }
    }
}

/// The size-dependent attachments: the multisampled colour target and the depth buffer.
struct Targets {
    size: [u32; 2],
    msaa: Option<wgpu::TextureView>,
    depth: wgpu::TextureView,
}

pub struct Renderer {
    /// The format of the views `Renderer::encode` draws into.
    pub format: wgpu::TextureFormat,
    /// MSAA samples per pixel (1: none).
    pub samples: u32,
    pub(crate) module: wgpu::ShaderModule,
    pub(crate) layout: wgpu::PipelineLayout,
    pub(crate) bind_group: wgpu::BindGroup,
    pub(crate) uniform: wgpu::Buffer,
    /// The rings' 1D texture (RING_TEXELS x 1), written with the uniform.
    ring_texture: wgpu::Texture,
    shells: [wgpu::RenderPipeline; Shell::COUNT],
    wire: wgpu::RenderPipeline,
    divider: wgpu::RenderPipeline,
    meshes: PerShell<GpuMesh>,
    targets: Option<Targets>,
}

fn blend_for(shell: Shell) -> Option<wgpu::BlendState> {
    use crate::material::{Blending, blending};
    use wgpu::{BlendComponent, BlendFactor as F, BlendOperation::Add};
    let keep_alpha = BlendComponent {
        src_factor: F::Zero,
        dst_factor: F::One,
        operation: Add,
    };
    let color = |dst_factor| BlendComponent {
        src_factor: F::SrcAlpha,
        dst_factor,
        operation: Add,
    };
    match blending(shell) {
        Blending::Opaque => None,
        // Three.js AdditiveBlending: source scaled by its alpha, added to what is behind.
        Blending::Additive => Some(wgpu::BlendState {
            color: color(F::One),
            alpha: keep_alpha,
        }),
        Blending::Alpha => Some(wgpu::BlendState {
            color: color(F::OneMinusSrcAlpha),
            alpha: keep_alpha,
        }),
    }
}

/// What differs between the renderer's pipelines.
struct PipelineDesc {
    label: &'static str,
    vertex: &'static str,
    fragment: String,
    topology: wgpu::PrimitiveTopology,
    blend: Option<wgpu::BlendState>,
    depth_write: bool,
    depth_compare: wgpu::CompareFunction,
    /// Whether it reads the mesh's vertex buffer (the divider makes its own corners).
    with_vertices: bool,
    /// Whether back faces are drawn too (the rings).
    double_sided: bool,
}

impl PipelineDesc {
    /// A shell's triangles. Every shell writes depth, as Three.js materials do by default.
    fn shell(s: Shell) -> PipelineDesc {
        PipelineDesc {
            label: s.name(),
            vertex: if s.at_light() { "vs_sun" } else { "vs_main" },
            fragment: format!("fs_{}", s.name()),
            topology: wgpu::PrimitiveTopology::TriangleList,
            blend: blend_for(s),
            depth_write: true,
            depth_compare: wgpu::CompareFunction::Less,
            with_vertices: true,
            double_sided: s.double_sided(),
        }
    }

    /// A shell's wireframe, blended over it.
    fn wire() -> PipelineDesc {
        PipelineDesc {
            label: "wire",
            vertex: "vs_wire",
            fragment: "fs_wire".into(),
            topology: wgpu::PrimitiveTopology::LineList,
            blend: blend_for(Shell::Clouds),
            depth_write: false,
            depth_compare: wgpu::CompareFunction::LessEqual,
            with_vertices: true,
            double_sided: false,
        }
    }

    /// The split view's divider: a full-height strip over everything.
    fn divider() -> PipelineDesc {
        PipelineDesc {
            label: "divider",
            vertex: "vs_divider",
            fragment: "fs_divider".into(),
            topology: wgpu::PrimitiveTopology::TriangleList,
            blend: None,
            depth_write: false,
            depth_compare: wgpu::CompareFunction::Always,
            with_vertices: false,
            double_sided: false,
        }
    }

    /// The pipeline for views of `format` with `samples` MSAA samples.
    fn create(
        self,
        device: &wgpu::Device,
        layout: &wgpu::PipelineLayout,
        module: &wgpu::ShaderModule,
        format: wgpu::TextureFormat,
        samples: u32,
    ) -> wgpu::RenderPipeline {
        let buffers = [Some(Vertex::LAYOUT)];
        device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some(self.label),
            layout: Some(layout),
            vertex: wgpu::VertexState {
                module,
                entry_point: Some(self.vertex),
                compilation_options: Default::default(),
                buffers: if self.with_vertices { &buffers } else { &[] },
            },
            primitive: wgpu::PrimitiveState {
                topology: self.topology,
                cull_mode: (self.topology == wgpu::PrimitiveTopology::TriangleList
                    && !self.double_sided)
                    .then_some(wgpu::Face::Back),
                front_face: wgpu::FrontFace::Ccw,
                ..Default::default()
            },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(self.depth_write),
                depth_compare: Some(self.depth_compare),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: wgpu::MultisampleState {
                count: samples,
                ..Default::default()
            },
            fragment: Some(wgpu::FragmentState {
                module,
                entry_point: Some(&self.fragment),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format,
                    blend: self.blend,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        })
    }
}

/// The frame's bindings (group 0): the uniform (binding 0), the rings' texture (1) and
/// its sampler (2, linear, clamped).
struct FrameBinding {
    layout: wgpu::BindGroupLayout,
    uniform: wgpu::Buffer,
    ring_texture: wgpu::Texture,
    group: wgpu::BindGroup,
}

fn frame_binding(device: &wgpu::Device) -> FrameBinding {
    let entry = |binding, ty| wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
        ty,
        count: None,
    };
    let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("frame"),
        entries: &[
            entry(
                0,
                wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
            ),
            entry(
                1,
                wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: true },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
            ),
            entry(
                2,
                wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
            ),
        ],
    });
    let uniform = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("frame"),
        size: std::mem::size_of::<ViewUniform>() as u64,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    // Display values, as the exports' PNG holds them (the shaders blend display values).
    let ring_texture = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("rings"),
        size: wgpu::Extent3d {
            width: RING_TEXELS as u32,
            height: 1,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8Unorm,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("rings"),
        mag_filter: wgpu::FilterMode::Linear,
        min_filter: wgpu::FilterMode::Linear,
        ..Default::default()
    });
    let view = ring_texture.create_view(&Default::default());
    let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("frame"),
        layout: &layout,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: uniform.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: wgpu::BindingResource::TextureView(&view),
            },
            wgpu::BindGroupEntry {
                binding: 2,
                resource: wgpu::BindingResource::Sampler(&sampler),
            },
        ],
    });
    FrameBinding {
        layout,
        uniform,
        ring_texture,
        group,
    }
}

impl Renderer {
    /// Pipelines for views of `format` with `samples` MSAA samples.
    pub fn new(gpu: &Gpu, format: wgpu::TextureFormat, samples: u32) -> Renderer {
        let device = &gpu.device;
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("planet.wgsl"),
            source: wgpu::ShaderSource::Wgsl(shader_source().into()),
        });
        let frame = frame_binding(device);
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("planet"),
            bind_group_layouts: &[Some(&frame.layout)],
            immediate_size: 0,
        });
        let pipeline = |d: PipelineDesc| d.create(device, &layout, &module, format, samples);
        let shells = Shell::ALL.map(|s| pipeline(PipelineDesc::shell(s)));
        let wire = pipeline(PipelineDesc::wire());
        let divider = pipeline(PipelineDesc::divider());
        Renderer {
            format,
            samples,
            module,
            layout,
            bind_group: frame.group,
            uniform: frame.uniform,
            ring_texture: frame.ring_texture,
            shells,
            wire,
            divider,
            meshes: Default::default(),
            targets: None,
        }
    }

    /// Uploads one shell's mesh (every frame for the animated water and clouds).
    pub(crate) fn set_shell(&mut self, gpu: &Gpu, shell: Shell, mesh: &crate::Mesh) {
        let vertices = pack(mesh, shell == Shell::Ground);
        self.meshes[shell].upload(&gpu.device, &gpu.queue, &vertices, &mesh.indices);
    }

    /// Uploads every shell of `planet` (a shell switched off as its empty mesh).
    pub fn set_planet(&mut self, gpu: &Gpu, planet: &Planet) {
        for (shell, mesh) in planet.every() {
            self.set_shell(gpu, shell, mesh);
        }
    }

    /// The frame uniform for `view` and `look`, drawing into `viewport`.
    pub fn view_uniform(&self, view: &View, look: &Look, viewport: Viewport) -> ViewUniform {
        let [x, _, w, h] = viewport;
        let cam: &OrbitCamera = &view.camera;
        let eye = cam.eye();
        let material = |p: &Phong| MaterialUniform {
            ambient: [p.ambient[0], p.ambient[1], p.ambient[2], p.opacity],
            diffuse: [
                p.diffuse[0],
                p.diffuse[1],
                p.diffuse[2],
                p.shininess.unwrap_or(1.0),
            ],
            specular: [p.specular[0], p.specular[1], p.specular[2], 0.0],
        };
        let v4 = |v: [f32; 3], w: f32| [v[0], v[1], v[2], w];
        ViewUniform {
            view_proj: cam.view_proj(w / h).to_cols_array(),
            eye: [eye.x, eye.y, eye.z, 1.0],
            light: [look.light[0], look.light[1], look.light[2], 1.0],
            viewport: [x, w, x + (w / 2.0).round(), 0.0],
            ground: [
                look.ground.sea_level,
                look.ground.pole_size,
                BAND_ALTITUDE,
                if look.ground.grey { 1.0 } else { 0.0 },
            ],
            tilt: match look.tilt {
                Some(t) => [t.cos, t.sin, 1.0, 0.0],
                None => [1.0, 0.0, 0.0, 0.0],
            },
            rings: match look.rings {
                Some([inner, outer]) => [inner, outer, 1.0, 0.0],
                None => [0.0; 4],
            },
            night: or_zero(&look.night_lights, |n| v4(n.color, n.intensity)),
            night_towns: or_zero(&look.night_lights, |n| v4(n.town_offset, n.density)),
            night_regions: or_zero(&look.night_lights, |n| v4(n.region_offset, 0.0)),
            gas: or_zero(&look.gas, |g| [g.bands, g.turbulence, g.drift, 1.0]),
            gas_zone: or_zero(&look.gas, |g| v4(g.zone, g.storms.len() as f32)),
            gas_belt: or_zero(&look.gas, |g| v4(g.belt, 0.0)),
            gas_storm: or_zero(&look.gas, |g| v4(g.storm, 0.0)),
            gas_offset: or_zero(&look.gas, |g| v4(g.offset, 0.0)),
            gas_time: or_zero(&look.gas, GasGiant::time_windows),
            storms: std::array::from_fn(|i| {
                look.gas
                    .as_ref()
                    .and_then(|g| g.storms.get(i))
                    .map_or([0.0; 4], |s| [s.latitude, s.longitude, s.radius, s.spin])
            }),
            modes: [
                view.shading.code(),
                if self.format.is_srgb() {
                    super::wgsl::TARGET_SRGB
                } else {
                    0
                },
                0,
                0,
            ],
            wire: WIRE_COLOR,
            materials: look.materials.each_ref().map(material),
            fields: FieldsUniform::new(look),
        }
    }

    /// Writes the view uniform for `view` and `look`, drawing into `viewport`.
    pub(crate) fn write_uniform(&self, gpu: &Gpu, view: &View, look: &Look, viewport: Viewport) {
        let u = self.view_uniform(view, look, viewport);
        gpu.queue
            .write_buffer(&self.uniform, 0, bytemuck::bytes_of(&u));
        // Without rings the shaders read no texel.
        if look.ring_texels.len() != RING_TEXELS {
            return;
        }
        gpu.queue.write_texture(
            self.ring_texture.as_image_copy(),
            bytemuck::cast_slice(&look.ring_texels),
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(4 * RING_TEXELS as u32),
                rows_per_image: None,
            },
            wgpu::Extent3d {
                width: RING_TEXELS as u32,
                height: 1,
                depth_or_array_layers: 1,
            },
        );
    }

    fn ensure_targets(&mut self, gpu: &Gpu, size: [u32; 2]) {
        if self.targets.as_ref().is_some_and(|t| t.size == size) {
            return;
        }
        let texture = |format, label| {
            gpu.device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: wgpu::Extent3d {
                        width: size[0],
                        height: size[1],
                        depth_or_array_layers: 1,
                    },
                    mip_level_count: 1,
                    sample_count: self.samples,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                    view_formats: &[],
                })
                .create_view(&Default::default())
        };
        self.targets = Some(Targets {
            size,
            msaa: (self.samples > 1).then(|| texture(self.format, "msaa colour")),
            depth: texture(DEPTH_FORMAT, "depth"),
        });
    }

    /// Records a frame of `view` into `target`, cleared to the original's black: the
    /// ground and the sun, then water, clouds and atmosphere blended in that order, each
    /// shell's wireframe after it, and the split view's divider last.
    pub(crate) fn encode(
        &mut self,
        gpu: &Gpu,
        encoder: &mut wgpu::CommandEncoder,
        target: Target<'_>,
        view: &View,
        look: &Look,
    ) {
        let (output, viewport) = (target.view, target.viewport);
        self.ensure_targets(gpu, target.size);
        self.write_uniform(gpu, view, look, viewport);
        if view.wireframe {
            for m in &mut self.meshes.0 {
                m.prepare_lines(&gpu.device, &gpu.queue);
            }
        }
        let targets = self.targets.as_ref().unwrap();
        let (color, resolve) = match &targets.msaa {
            Some(msaa) => (msaa, Some(output)),
            None => (output, None),
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("planet"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: color,
                depth_slice: None,
                resolve_target: resolve,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &targets.depth,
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
        let [x, y, w, h] = viewport;
        pass.set_viewport(x, y, w, h, 0.0, 1.0);
        pass.set_bind_group(0, &self.bind_group, &[]);
        for shell in Shell::DRAW_ORDER {
            let mesh = &self.meshes[shell];
            if !view.visible.has(shell) || mesh.index_count == 0 {
                continue;
            }
            let (Some(vb), Some(ib)) = (mesh.vertex_buffer(), mesh.index_buffer()) else {
                continue;
            };
            pass.set_pipeline(&self.shells[shell.index()]);
            pass.set_vertex_buffer(0, vb.slice(..));
            pass.set_index_buffer(ib.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..mesh.index_count, 0, 0..1);
            if view.wireframe
                && !shell.at_light()
                && let Some(lb) = mesh.line_buffer()
            {
                pass.set_pipeline(&self.wire);
                pass.set_index_buffer(lb.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..mesh.line_count, 0, 0..1);
            }
        }
        if view.shading == Shading::Split {
            pass.set_pipeline(&self.divider);
            pass.draw(0..6, 0..1);
        }
    }
}
