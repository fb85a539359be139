//! The window: winit events, the surface, egui, and the frame loop. `App::init` makes
//! the window and GPU resources, a resize reconfigures the surface, and each frame
//! `App::redraw` updates (polls the background builders, runs the panel and the
//! controls, asks for the next water and clouds), then renders the planet with the
//! shared [`Renderer`] into the surface texture and egui over it, and reads the frame
//! back when a screenshot is due.

use super::panel::{self, Actions, ExportRequest, PanelState, Timings};
use super::state::UiState;
use super::worker::Latest;
use crate::animation::{Animation, Frames};
use crate::error::RenderError;
use crate::export::{self, ExportOptions};
use crate::mesh::Mesh;
use crate::params::Params;
use crate::planet::Planet;
use crate::render::offscreen::read_texture;
use crate::render::{Gpu, Look, Renderer, RgbaImage, Target};
use crate::scene::OrbitCamera;
use crate::shell::{Shell, ShellSet};
use crate::shells;
use crate::sphere::BaseSphere;
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::mpsc::{Receiver, channel};
use std::time::Instant;
use winit::application::ApplicationHandler;
use winit::event::WindowEvent;
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::window::{Window, WindowId};

/// What `planet view` was asked for.
#[derive(Clone, Debug)]
pub struct ViewerOptions {
    pub params: Params,
    pub view: crate::render::View,
    /// Initial window size, physical pixels.
    pub size: (u32, u32),
    /// Render this many frames, then exit (with `screenshot`: write the last one).
    pub frames: Option<u32>,
    pub screenshot: Option<PathBuf>,
    /// Where exports and F12 screenshots go.
    pub out_dir: PathBuf,
}

/// Shells built off the UI thread, with the time it took.
struct Built {
    meshes: Vec<(Shell, Mesh)>,
    ms: f64,
    /// The time tau the meshes were built at.
    tau: f32,
}

/// The shells the animator makes, every frame while playing: the animated ones.
fn animated() -> ShellSet {
    ShellSet::filter(Shell::is_animated)
}

/// The shells the static builder makes: the others but the sun, which never changes.
fn statics() -> ShellSet {
    ShellSet::filter(|s| !s.is_animated() && !s.at_light())
}

/// Builds the requested static shells of `params`.
fn build_statics(params: &Params, set: ShellSet) -> Built {
    let t = Instant::now();
    let base = BaseSphere::new(params.sphere, params.segments);
    let meshes = set
        .intersection(statics())
        .iter()
        .map(|s| (s, shells::build(s, params, &base)))
        .collect();
    Built {
        meshes,
        ms: t.elapsed().as_secs_f64() * 1e3,
        tau: params.time,
    }
}

fn merge(a: (Params, ShellSet), b: (Params, ShellSet)) -> (Params, ShellSet) {
    (b.0, a.1.union(b.1))
}

/// GPU and window resources; created when the event loop resumes.
struct Gfx {
    window: Arc<Window>,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    gpu: Gpu,
    renderer: Renderer,
    egui_ctx: egui::Context,
    egui_state: egui_winit::State,
    egui_renderer: egui_wgpu::Renderer,
}

impl Gfx {
    /// Reconfigures the surface for a new window size (a minimised window has none).
    fn resize(&mut self, size: winit::dpi::PhysicalSize<u32>) {
        if size.width > 0 && size.height > 0 {
            self.config.width = size.width;
            self.config.height = size.height;
            self.surface.configure(&self.gpu.device, &self.config);
        }
    }
}

struct App {
    opts: ViewerOptions,
    state: UiState,
    panel: PanelState,
    timings: Timings,
    gfx: Option<Gfx>,
    /// The ground and atmosphere (slow at high resolution).
    statics: Latest<(Params, ShellSet), Built>,
    /// The water and clouds (both, from the animator), every frame while playing.
    frames_job: Latest<(Params, ShellSet), Built>,
    /// The parameters the uploaded meshes were built from.
    shown: Params,
    /// The time tau of the water and clouds on screen (they lag the clock by a build).
    shown_tau: f32,
    export_rx: Option<Receiver<String>>,
    frame: u32,
    last: Instant,
    error: Option<RenderError>,
}

impl App {
    fn new(opts: ViewerOptions) -> App {
        let state = UiState::new(opts.params.clone(), opts.view.clone());
        App {
            shown: state.params.clone(),
            shown_tau: state.tau(),
            state,
            panel: PanelState {
                out_dir: opts.out_dir.display().to_string(),
                ..PanelState::default()
            },
            timings: Timings::default(),
            gfx: None,
            statics: Latest::spawn("statics", |(p, s): (Params, ShellSet)| build_statics(&p, s)),
            frames_job: {
                // The per-frame update keeps its buffers between frames.
                let mut animator: Option<shells::Animator> = None;
                Latest::spawn("water+clouds", move |(p, _): (Params, ShellSet)| {
                    let t = Instant::now();
                    let a = animator.get_or_insert_with(|| shells::Animator::new(&p));
                    let (water, clouds) = a.update(&p);
                    let meshes = vec![
                        (Shell::Water, water.clone()),
                        (Shell::Clouds, clouds.clone()),
                    ];
                    Built {
                        meshes,
                        ms: t.elapsed().as_secs_f64() * 1e3,
                        tau: p.time,
                    }
                })
            },
            export_rx: None,
            frame: 0,
            last: Instant::now(),
            error: None,
            opts,
        }
    }

    fn init(&mut self, event_loop: &ActiveEventLoop) -> Result<(), RenderError> {
        let (w, h) = self.opts.size;
        let attrs = Window::default_attributes()
            .with_title("little planet")
            .with_inner_size(winit::dpi::PhysicalSize::new(w, h));
        let window = Arc::new(
            event_loop
                .create_window(attrs)
                .map_err(|e| RenderError::Window(e.to_string()))?,
        );
        let instance = Gpu::instance();
        let surface = instance
            .create_surface(window.clone())
            .map_err(|e| RenderError::Window(e.to_string()))?;
        let gpu = Gpu::with_instance(instance, Some(&surface))?;
        let size = window.inner_size();
        let mut config = surface
            .get_default_config(&gpu.adapter, size.width.max(1), size.height.max(1))
            .ok_or_else(|| {
                RenderError::Window("the surface is not supported by the adapter".into())
            })?;
        // Display values straight to the screen, as the original's canvas did.
        let caps = surface.get_capabilities(&gpu.adapter);
        if let Some(f) = caps.formats.iter().find(|f| !f.is_srgb()) {
            config.format = *f;
        }
        config.usage = wgpu::TextureUsages::RENDER_ATTACHMENT;
        surface.configure(&gpu.device, &config);

        let samples = gpu.msaa_samples(config.format, 4);
        let mut renderer = Renderer::new(&gpu, config.format, samples);
        // The first planet is built before the first frame (load time); later ones in
        // the background.
        let first = self.state.params_now();
        let planet = Planet::build(&first, |_| {});
        renderer.set_planet(&gpu, &planet);
        self.shown = self.state.params.clone();
        self.shown_tau = first.time;

        let egui_ctx = egui::Context::default();
        let egui_state = egui_winit::State::new(
            egui_ctx.clone(),
            egui::ViewportId::ROOT,
            &window,
            Some(window.scale_factor() as f32),
            None,
            Some(gpu.device.limits().max_texture_dimension_2d as usize),
        );
        let egui_renderer = egui_wgpu::Renderer::new(
            &gpu.device,
            config.format,
            egui_wgpu::RendererOptions::default(),
        );
        self.gfx = Some(Gfx {
            window,
            surface,
            config,
            gpu,
            renderer,
            egui_ctx,
            egui_state,
            egui_renderer,
        });
        Ok(())
    }

    /// Takes finished builds and uploads them.
    fn poll_builds(&mut self) {
        let Some(g) = self.gfx.as_mut() else { return };
        if let Some(b) = self.statics.poll() {
            for (s, m) in &b.meshes {
                g.renderer.set_shell(&g.gpu, *s, m);
            }
            if b.meshes.iter().any(|(s, _)| *s == Shell::Ground) {
                self.timings.ground_ms = b.ms;
            }
        }
        if let Some(b) = self.frames_job.poll() {
            for (s, m) in &b.meshes {
                g.renderer.set_shell(&g.gpu, *s, m);
            }
            self.shown_tau = b.tau;
            self.timings.cpu_update_ms = b.ms;
        }
        if let Some(rx) = &self.export_rx
            && let Ok(msg) = rx.try_recv()
        {
            self.state.status = msg;
            self.export_rx = None;
        }
    }

    /// Sends parameter changes and the animation's next step to the builders.
    fn request_builds(&mut self) {
        let changed = self.shown.viewer_rebuilds(&self.state.params);
        if !changed.is_empty() {
            let s = changed.intersection(statics());
            if !s.is_empty() {
                self.statics
                    .submit_merged((self.state.params.clone(), s), merge);
            }
            let a = changed.intersection(animated());
            if !a.is_empty() {
                self.frames_job
                    .submit_merged((self.state.params_now(), a), merge);
            }
            self.shown = self.state.params.clone();
        }
        if self.state.playing && !self.frames_job.busy() {
            self.frames_job
                .submit((self.state.params_now(), animated()));
        }
    }

    fn start_export(&mut self, request: ExportRequest) {
        let format = request.format;
        let animation = match request
            .animation
            .map(|(s, fps, l)| Animation::new(s, fps, l))
        {
            Some(Err(e)) => {
                self.state.status = format!("export refused: {e}");
                return;
            }
            Some(Ok(a)) => Some(a),
            None => None,
        };
        if let Some(a) = &animation
            && let Err(e) =
                export::check_animation(a, &self.state.params_now(), format, &self.opts.out_dir)
        {
            self.state.status = format!("export refused: {e}");
            return;
        }
        let params = self.state.params_now();
        let params = animation.map_or(params.clone(), |a| a.params(&params));
        let dir = self.opts.out_dir.clone();
        let (tx, rx) = channel();
        self.state.status = format!("exporting {format} into {} ...", dir.display());
        std::thread::spawn(move || {
            let t = Instant::now();
            let planet = Planet::build(&params, |_| {});
            let frames = animation.map(|a| Frames::new(&params, a, |_| {}));
            let opts = ExportOptions {
                frames: frames.as_ref(),
                ..ExportOptions::default()
            };
            let msg = match export::write_with(&planet, &params, format, &dir, &opts) {
                Ok(files) => format!(
                    "exported {} in {:.0} ms",
                    files
                        .iter()
                        .map(|p| p.display().to_string())
                        .collect::<Vec<_>>()
                        .join(", "),
                    t.elapsed().as_secs_f64() * 1e3
                ),
                Err(e) => format!("export failed: {e}"),
            };
            let _ = tx.send(msg);
        });
        self.export_rx = Some(rx);
    }

    /// One frame: update, then render into the surface (and into a read-back texture
    /// when a screenshot is due). Returns the screenshot if one was taken.
    fn redraw(&mut self, capture: bool) -> Result<Option<RgbaImage>, RenderError> {
        let now = Instant::now();
        let dt = now.duration_since(self.last).as_secs_f32();
        self.last = now;
        self.timings.frame_ms = self.timings.frame_ms * 0.9 + dt as f64 * 1e3 * 0.1;
        self.state.tick(dt);
        self.poll_builds();
        let Some(ui) = self.update_ui() else {
            return Ok(None);
        };
        if ui.actions.reset_camera {
            self.state.view.camera = OrbitCamera::default();
        }
        if let Some(r) = ui.actions.export {
            self.start_export(r);
        }
        self.request_builds();
        self.render(&ui)?;
        let shot = if capture || ui.actions.screenshot {
            let img = self.read_back(&ui)?;
            if ui.actions.screenshot {
                self.state.status = self.save_screenshot(&img);
            }
            Some(img)
        } else {
            None
        };
        let g = self.gfx.as_mut().unwrap();
        for id in &ui.output.textures_delta.free {
            g.egui_renderer.free_texture(id);
        }
        Ok(shot)
    }

    /// Runs the panel and the mouse and key controls on this frame's input.
    fn update_ui(&mut self) -> Option<FrameUi> {
        let g = self.gfx.as_mut()?;
        let raw = g.egui_state.take_egui_input(&g.window);
        let state = &mut self.state;
        let panel_state = &mut self.panel;
        let timings = self.timings;
        let mut actions = Actions::default();
        let mut view_rect = egui::Rect::NOTHING;
        let output = g.egui_ctx.run_ui(raw, |ui| {
            egui::Panel::left("parameters")
                .default_size(330.0)
                .resizable(true)
                .show(ui, |ui| {
                    actions = panel::show(ui, state, panel_state, &timings);
                });
            view_rect = ui.available_rect_before_wrap();
            orbit_controls(ui, view_rect, state);
            keys(ui, state, &mut actions);
        });
        g.egui_state
            .handle_platform_output(&g.window, output.platform_output.clone());
        let ppp = output.pixels_per_point;
        let paint = g.egui_ctx.tessellate(output.shapes.clone(), ppp);
        for (id, deltas) in &output.textures_delta.set {
            for delta in deltas {
                g.egui_renderer
                    .update_texture(&g.gpu.device, &g.gpu.queue, *id, delta);
            }
        }
        let size = [g.config.width, g.config.height];
        Some(FrameUi {
            viewport: viewport_pixels(view_rect, ppp, size),
            screen: egui_wgpu::ScreenDescriptor {
                size_in_pixels: size,
                pixels_per_point: ppp,
            },
            actions,
            paint,
            output,
        })
    }

    /// Draws the planet and the UI into `target`.
    fn draw(&mut self, ui: &FrameUi, target: &wgpu::TextureView) {
        let look = Look::new(&self.state.drawn_params(self.shown_tau));
        let g = self.gfx.as_mut().unwrap();
        let mut encoder = g.gpu.device.create_command_encoder(&Default::default());
        let t = Target {
            view: target,
            size: ui.screen.size_in_pixels,
            viewport: ui.viewport,
        };
        g.renderer
            .encode(&g.gpu, &mut encoder, t, &self.state.view, &look);
        let extra = g.egui_renderer.update_buffers(
            &g.gpu.device,
            &g.gpu.queue,
            &mut encoder,
            &ui.paint,
            &ui.screen,
        );
        {
            let mut pass = encoder
                .begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("egui"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: target,
                        depth_slice: None,
                        resolve_target: None,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Load,
                            store: wgpu::StoreOp::Store,
                        },
                    })],
                    depth_stencil_attachment: None,
                    timestamp_writes: None,
                    occlusion_query_set: None,
                    multiview_mask: None,
                })
                .forget_lifetime();
            g.egui_renderer.render(&mut pass, &ui.paint, &ui.screen);
        }
        g.gpu
            .queue
            .submit(extra.into_iter().chain([encoder.finish()]));
    }

    /// Renders the frame into the window's surface and presents it.
    fn render(&mut self, ui: &FrameUi) -> Result<(), RenderError> {
        let g = self.gfx.as_mut().unwrap();
        let frame = match g.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t)
            | wgpu::CurrentSurfaceTexture::Suboptimal(t) => t,
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                g.surface.configure(&g.gpu.device, &g.config);
                return Ok(());
            }
            _ => return Ok(()),
        };
        let view = frame.texture.create_view(&Default::default());
        self.draw(ui, &view);
        self.gfx.as_ref().unwrap().gpu.queue.present(frame);
        Ok(())
    }

    /// The same frame again, into a texture that can be read back.
    fn read_back(&mut self, ui: &FrameUi) -> Result<RgbaImage, RenderError> {
        let size = ui.screen.size_in_pixels;
        let format = self.gfx.as_ref().unwrap().config.format;
        let tex = {
            let gpu = &self.gfx.as_ref().unwrap().gpu;
            crate::render::offscreen::target_texture(gpu, size, format)
        };
        let view = tex.create_view(&Default::default());
        self.draw(ui, &view);
        let bytes = read_texture(&self.gfx.as_ref().unwrap().gpu, &tex, 4)?;
        let bgra = matches!(
            format,
            wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb
        );
        let pixels = bytes
            .chunks_exact(4)
            .map(|c| {
                if bgra {
                    [c[2], c[1], c[0], 255]
                } else {
                    [c[0], c[1], c[2], 255]
                }
            })
            .collect();
        Ok(RgbaImage {
            width: size[0],
            height: size[1],
            pixels,
        })
    }

    /// Saves an F12 screenshot into the output folder; the status line to show.
    fn save_screenshot(&self, img: &RgbaImage) -> String {
        let secs = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_secs())
            .unwrap_or(0);
        let path = self.opts.out_dir.join(format!("screenshot-{secs}.png"));
        match crate::atomic::prepare_dir(&self.opts.out_dir).and_then(|_| img.write_png(&path)) {
            Ok(()) => format!("saved {}", path.display()),
            Err(e) => format!("screenshot failed: {e}"),
        }
    }
}

/// What one frame's UI produced: the egui output to paint and the panel's requests.
struct FrameUi {
    output: egui::FullOutput,
    paint: Vec<egui::ClippedPrimitive>,
    screen: egui_wgpu::ScreenDescriptor,
    /// The 3D view's area, in pixels.
    viewport: crate::render::Viewport,
    actions: Actions,
}

/// The 3D view: the area right of the panel, in pixels, kept inside the surface.
fn viewport_pixels(rect: egui::Rect, ppp: f32, size: [u32; 2]) -> crate::render::Viewport {
    let (sw, sh) = (size[0] as f32, size[1] as f32);
    let x = (rect.min.x * ppp).clamp(0.0, sw - 1.0);
    let y = (rect.min.y * ppp).clamp(0.0, sh - 1.0);
    [
        x,
        y,
        (rect.width() * ppp).clamp(1.0, sw - x),
        (rect.height() * ppp).clamp(1.0, sh - y),
    ]
}

/// OrbitControls over the 3D view: left drag rotates, right drag pans, the wheel zooms.
fn orbit_controls(ui: &mut egui::Ui, rect: egui::Rect, state: &mut UiState) {
    let resp = ui.allocate_rect(rect, egui::Sense::click_and_drag());
    let ppp = ui.ctx().pixels_per_point();
    let h = rect.height() * ppp;
    let d = resp.drag_delta() * ppp;
    if resp.dragged_by(egui::PointerButton::Primary) {
        state.view.camera.rotate(d.x, d.y, h);
    }
    if resp.dragged_by(egui::PointerButton::Secondary) {
        state.view.camera.pan(d.x, d.y, h);
    }
    if resp.hovered() {
        let scroll = ui.input(|i| i.smooth_scroll_delta.y);
        if scroll != 0.0 {
            // One wheel notch is about 50 points: one OrbitControls step.
            state.view.camera.zoom(scroll / 50.0);
        }
    }
}

/// The keys: F12 screenshot, Space play/pause, W wireframe, N next shading mode.
fn keys(ui: &mut egui::Ui, state: &mut UiState, actions: &mut Actions) {
    if ui.ctx().egui_wants_keyboard_input() {
        return;
    }
    ui.input(|i| {
        if i.key_pressed(egui::Key::F12) {
            actions.screenshot = true;
        }
        if i.key_pressed(egui::Key::Space) {
            state.playing = !state.playing;
        }
        if i.key_pressed(egui::Key::W) {
            state.view.wireframe = !state.view.wireframe;
        }
        if i.key_pressed(egui::Key::N) {
            state.view.shading = state.view.shading.next();
        }
    });
}

impl ApplicationHandler for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.gfx.is_none()
            && let Err(e) = self.init(event_loop)
        {
            self.error = Some(e);
            event_loop.exit();
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _: WindowId, event: WindowEvent) {
        let Some(g) = self.gfx.as_mut() else { return };
        let _ = g.egui_state.on_window_event(&g.window, &event);
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => g.resize(size),
            WindowEvent::RedrawRequested => {
                self.frame += 1;
                let last = self.opts.frames.is_some_and(|n| self.frame >= n);
                let capture = last && self.opts.screenshot.is_some();
                match self.redraw(capture) {
                    Ok(Some(img)) if capture => {
                        let path = self.opts.screenshot.clone().unwrap();
                        if let Err(e) = img.write_png(&path) {
                            self.error = Some(RenderError::Device(e.to_string()));
                        }
                    }
                    Ok(_) => {}
                    Err(e) => {
                        self.error = Some(e);
                        event_loop.exit();
                    }
                }
                if last {
                    event_loop.exit();
                }
            }
            _ => {}
        }
    }

    fn about_to_wait(&mut self, _: &ActiveEventLoop) {
        if let Some(g) = &self.gfx {
            g.window.request_redraw();
        }
    }
}

/// Opens the viewer window and runs until it is closed (or `frames` have been drawn).
/// Returns the number of frames drawn.
pub fn run(opts: ViewerOptions) -> Result<u32, RenderError> {
    let event_loop = EventLoop::new().map_err(|e| RenderError::Window(e.to_string()))?;
    event_loop.set_control_flow(ControlFlow::Poll);
    let mut app = App::new(opts);
    event_loop
        .run_app(&mut app)
        .map_err(|e| RenderError::Window(e.to_string()))?;
    match app.error {
        Some(e) => Err(e),
        None => Ok(app.frame),
    }
}
