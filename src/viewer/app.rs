//! The viewer: one eframe app for the window (`planet view`, [`super::native`]) and the page
//! (src/web/viewer, `super::web`). Each frame [`Viewer::frame`] advances the clock, takes
//! finished builds, runs the panel and the controls, asks for the next water and clouds,
//! and draws the planet with the shared [`Renderer`] into a texture that egui shows right
//! of the panel. What differs between a window and a page (where exports and screenshots
//! go, what the page is told) is the [`Host`].

use super::link;
use super::panel::{self, Actions, ExportRequest, PanelState, Timings};
use super::state::UiState;
use super::worker::Latest;
use crate::animation::{Animation, Frames};
use crate::error::ExportError;
use crate::export::gltf::Light;
use crate::export::{self, ExportOptions, Format};
use crate::mesh::Mesh;
use crate::params::Params;
use crate::planet::Planet;
use crate::render::offscreen::texture;
use crate::render::{Gpu, Look, Renderer, RgbaImage, Target};
use crate::scene::OrbitCamera;
use crate::shell::{Shell, ShellSet};
use crate::shells;
use crate::sphere::BaseSphere;
use std::sync::{Arc, Mutex};
use web_time::Instant;

/// The texture the planet is drawn into, shown by egui: values straight to the screen,
/// as the original's canvas did (egui passes a non-sRGB texture through unchanged).
pub(crate) const VIEW_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// An export to make: the planet at `params`, and the animation's frames when there is one.
pub(crate) struct ExportJob {
    pub params: Params,
    pub animation: Option<Animation>,
    pub format: Format,
    pub light: Light,
}

impl ExportJob {
    /// The export's files as the command line writes them, by name (the page's downloads).
    #[cfg_attr(not(target_arch = "wasm32"), allow(dead_code))]
    pub(crate) fn encode(&self) -> Result<Vec<(String, Vec<u8>)>, ExportError> {
        self.with_planet(|planet, opts| {
            export::encode_with(planet, &self.params, self.format, opts)
                .map(|files| files.iter().map(|f| (f.name.clone(), f.bytes())).collect())
        })
    }

    /// `f` of the job's planet and the options the command line would give it.
    pub(crate) fn with_planet<T>(&self, f: impl FnOnce(&Planet, &ExportOptions) -> T) -> T {
        let planet = Planet::build(&self.params, |_| {});
        let frames = self.animation.map(|a| Frames::new(&self.params, a, |_| {}));
        let opts = ExportOptions {
            frames: frames.as_ref(),
            light: self.light,
            ..ExportOptions::default()
        };
        f(&planet, &opts)
    }
}

/// Something from outside the panel: the page's link, a `planet.toml` dropped or picked.
/// Only the page makes them (a window has no link and reads dropped files at once).
#[cfg_attr(not(target_arch = "wasm32"), allow(dead_code))]
pub(crate) enum Request {
    Link(String),
    Toml {
        name: String,
        text: String,
    },
    Export(Format, Light),
    /// Texture maps (`planet maps`) of this layout and size.
    Maps(crate::maps::Layout, u32),
    /// A message for the status line (a file that could not be read).
    Status(String),
}

/// Where the viewer runs: a window (files into `--out`) or a page (downloads).
pub(crate) trait Host {
    /// Starts `job`; the status line for now.
    fn export(&mut self, job: ExportJob) -> String;
    /// Starts writing the maps of `spec` for `params` (`planet maps`); the status line.
    fn maps(&mut self, params: Params, spec: crate::maps::MapSpec) -> String;
    /// The status line of an export that finished since the last call.
    fn finished(&mut self) -> Option<String>;
    /// Keeps a screenshot (F12); the status line.
    fn screenshot(&mut self, img: &RgbaImage) -> String;
    /// Requests from outside the panel since the last frame.
    fn requests(&mut self) -> Vec<Request> {
        Vec::new()
    }
    /// After each frame: what the viewer shows (the state, frames drawn, the 3D view's
    /// rectangle in points; the water-and-clouds build, the ground build and the last
    /// edit in ms), for the page around it.
    fn shown(&mut self, _state: &UiState, _drawn: u64, _view: egui::Rect, _times: [f64; 3]) {}
    /// The export button's words.
    fn export_label(&self) -> String;
    /// The folder whose disk an animation's export must fit on (the window's `--out`; the
    /// page has none, and downloads have no disk to ask about).
    fn out_dir(&self) -> &std::path::Path {
        std::path::Path::new("")
    }
    /// Opens a file picker for a `planet.toml` (the page's); false where there is none.
    fn pick_toml(&mut self) -> bool {
        false
    }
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
    ShellSet::filter(|s| !s.is_animated() && !s.is_fixed())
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

/// The planet's texture and its egui id, for one size in pixels.
struct ViewTexture {
    size: [u32; 2],
    view: wgpu::TextureView,
    id: egui::TextureId,
}

/// The GPU side: eframe's device, the renderer and the texture it draws into.
struct Gfx {
    gpu: Gpu,
    renderer: Renderer,
    texture: Option<ViewTexture>,
    egui: Arc<egui::mutex::RwLock<egui_wgpu::Renderer>>,
}

impl Gfx {
    /// The texture for `size`, made (and given to egui) when the size changes.
    fn texture(&mut self, size: [u32; 2]) -> &ViewTexture {
        if self.texture.as_ref().is_none_or(|t| t.size != size) {
            let usage =
                wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING;
            let texture = texture(&self.gpu, size, VIEW_FORMAT, usage, "planet view");
            let view = texture.create_view(&Default::default());
            let mut egui = self.egui.write();
            let filter = wgpu::FilterMode::Nearest;
            let id = match self.texture.take() {
                Some(old) => {
                    egui.update_egui_texture_from_wgpu_texture(
                        &self.gpu.device,
                        &view,
                        filter,
                        old.id,
                    );
                    old.id
                }
                None => egui.register_native_texture(&self.gpu.device, &view, filter),
            };
            self.texture = Some(ViewTexture { size, view, id });
        }
        self.texture.as_ref().unwrap()
    }
}

pub(crate) struct Viewer {
    pub state: UiState,
    panel: PanelState,
    timings: Timings,
    gfx: Gfx,
    /// The ground and atmosphere (slow at high resolution).
    statics: Latest<(Params, ShellSet), Built>,
    /// The water and clouds (both, from the animator), every frame while playing.
    frames_job: Latest<(Params, ShellSet), Built>,
    /// The parameters the uploaded meshes were built from.
    shown: Params,
    /// The time tau of the water and clouds on screen (they lag the clock by a build).
    shown_tau: f32,
    last: Instant,
    /// When the edit whose ground or atmosphere is being rebuilt was taken, and whether
    /// this frame draws its result.
    edit: Option<Instant>,
    edit_drawn: bool,
    /// Frames drawn so far.
    pub drawn: u64,
    /// A screenshot on its way back from eframe.
    shot: Arc<Mutex<Option<RgbaImage>>>,
    host: Box<dyn Host>,
}

impl Viewer {
    /// The viewer on eframe's device (the window's or the canvas's), the first planet
    /// built before the first frame (load time); later ones as edits come.
    pub(crate) fn new(
        cc: &eframe::CreationContext<'_>,
        state: UiState,
        host: Box<dyn Host>,
    ) -> Result<Viewer, crate::error::RenderError> {
        let rs = cc.wgpu_render_state.as_ref().ok_or_else(|| {
            crate::error::RenderError::Window("eframe gave no wgpu device".into())
        })?;
        // The original's page was dark, whatever the system's theme.
        cc.egui_ctx.set_theme(egui::Theme::Dark);
        let gpu = Gpu::of_eframe(rs);
        let samples = gpu.msaa_samples(VIEW_FORMAT, 4);
        let mut renderer = Renderer::new(&gpu, VIEW_FORMAT, samples);
        let first = state.params_now();
        renderer.set_planet(&gpu, &Planet::build(&first, |_| {}));
        let panel = PanelState {
            export_label: host.export_label(),
            ..PanelState::default()
        };
        Ok(Viewer {
            shown: state.params.clone(),
            shown_tau: first.time,
            state,
            panel,
            timings: Timings::default(),
            gfx: Gfx {
                gpu,
                renderer,
                texture: None,
                egui: rs.renderer.clone(),
            },
            statics: Latest::spawn("statics", |(p, s): (Params, ShellSet)| build_statics(&p, s)),
            frames_job: {
                // The per-frame update keeps its buffers between frames.
                let mut animator: Option<shells::Animator> = None;
                Latest::spawn("animated shells", move |(p, _): (Params, ShellSet)| {
                    let t = Instant::now();
                    let a = animator.get_or_insert_with(|| shells::Animator::new(&p));
                    Built {
                        meshes: a.update(&p).map(|(s, m)| (s, m.clone())).to_vec(),
                        ms: t.elapsed().as_secs_f64() * 1e3,
                        tau: p.time,
                    }
                })
            },
            last: Instant::now(),
            edit: None,
            edit_drawn: false,
            drawn: 0,
            shot: Arc::default(),
            host,
        })
    }

    /// Takes finished builds and uploads them.
    fn poll_builds(&mut self) {
        let g = &mut self.gfx;
        if let Some(b) = self.statics.poll() {
            for (s, m) in &b.meshes {
                g.renderer.set_shell(&g.gpu, *s, m);
            }
            if b.meshes.iter().any(|(s, _)| *s == Shell::Ground) {
                self.timings.ground_ms = b.ms;
            }
            // The newest edit's shells, once no later request is waiting.
            self.edit_drawn = self.edit.is_some() && !self.statics.busy();
        }
        if let Some(b) = self.frames_job.poll() {
            for (s, m) in &b.meshes {
                g.renderer.set_shell(&g.gpu, *s, m);
            }
            self.shown_tau = b.tau;
            self.timings.cpu_update_ms = b.ms;
        }
        if let Some(msg) = self.host.finished() {
            self.state.status = msg;
        }
    }

    /// Sends parameter changes and the animation's next step to the builders.
    fn request_builds(&mut self) {
        let changed = self.shown.rebuilds(&self.state.params);
        if !changed.is_empty() {
            let s = changed.intersection(statics());
            if !s.is_empty() {
                self.statics
                    .submit_merged((self.state.params.clone(), s), merge);
                self.edit.get_or_insert_with(Instant::now);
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

    /// Checks an export the panel or the page asks for, then hands it to the host.
    fn start_export(&mut self, request: ExportRequest) {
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
        let params = self.state.params_now();
        if let Some(a) = &animation
            && let Err(e) = export::check_animation(a, &params, request.format, self.host.out_dir())
        {
            self.state.status = format!("export refused: {e}");
            return;
        }
        let params = animation.map_or(params.clone(), |a| a.params(&params));
        self.state.status = self.host.export(ExportJob {
            params,
            animation,
            format: request.format,
            light: request.light,
        });
    }

    /// Checks the maps the panel or the page asks for (as `planet maps` does), then hands
    /// them to the host.
    fn start_maps(&mut self, layout: crate::maps::Layout, size: u32) {
        let params = self.state.params_now();
        let spec = crate::maps::MapSpec::new(&params, layout, size, None, false)
            .and_then(|spec| crate::maps::check_memory(&spec, false).map(|_| spec));
        self.state.status = match spec {
            Ok(spec) => self.host.maps(params, spec),
            Err(e) => format!("maps refused: {e}"),
        };
    }

    /// Sets the panel from a `planet.toml`'s text; a refused file keeps the planet.
    fn load_toml(&mut self, name: &str, text: &str) {
        let mut p = Params::default();
        match p
            .apply_toml(text, name)
            .and_then(|_| crate::memory::check(&p))
        {
            Ok(()) => {
                self.state.params = p;
                self.state.time_s = self.state.params.time / crate::scene::TAU_PER_SECOND;
                self.state.status = format!("loaded {name}");
            }
            Err(e) => self.state.status = e.to_string(),
        }
    }

    /// What came from outside the panel: the page's requests and dropped files.
    fn take_requests(&mut self, ctx: &egui::Context) {
        for r in self.host.requests() {
            match r {
                Request::Link(hash) => {
                    let errors = link::read(&mut self.state, &hash);
                    self.state.status = errors.join("; ");
                }
                Request::Toml { name, text } => self.load_toml(&name, &text),
                Request::Status(text) => self.state.status = text,
                Request::Export(format, light) => self.start_export(ExportRequest {
                    format,
                    animation: None,
                    light,
                }),
                Request::Maps(layout, size) => self.start_maps(layout, size),
            }
        }
        for file in ctx.input(|i| i.raw.dropped_files.clone()) {
            let name = file
                .path()
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            // The browser reads a file asynchronously: it comes back as a request.
            #[cfg(target_arch = "wasm32")]
            super::web::read_dropped(name, file);
            #[cfg(not(target_arch = "wasm32"))]
            match file.bytes() {
                Ok(bytes) => self.load_bytes(&name, bytes),
                Err(e) => self.state.status = format!("{name}: {e}"),
            }
        }
    }

    /// A dropped file's contents, as a `planet.toml`.
    #[cfg(not(target_arch = "wasm32"))]
    fn load_bytes(&mut self, name: &str, bytes: Vec<u8>) {
        match String::from_utf8(bytes) {
            Ok(text) => self.load_toml(name, &text),
            Err(_) => self.state.status = format!("{name}: not a planet.toml (not text)"),
        }
    }

    /// A screenshot of the next frame, whole window, into `self.shot`.
    pub(crate) fn request_screenshot(&self, ctx: &egui::Context) {
        let shot = self.shot.clone();
        let ctx2 = ctx.clone();
        ctx.request_screenshot(move |img| {
            *shot.lock().unwrap() = Some(RgbaImage {
                width: img.size[0] as u32,
                height: img.size[1] as u32,
                pixels: img.pixels.iter().map(|c| c.to_array()).collect(),
            });
            ctx2.request_repaint();
        });
    }

    /// A screenshot requested earlier, once it has arrived.
    pub(crate) fn take_screenshot(&self) -> Option<RgbaImage> {
        self.shot.lock().unwrap().take()
    }

    /// One frame: update, the panel, the controls, and the planet drawn right of it.
    /// With `keep_shot`, a screenshot that arrives stays for [`Viewer::take_screenshot`].
    pub(crate) fn frame(&mut self, ui: &mut egui::Ui, keep_shot: bool) -> Actions {
        let now = Instant::now();
        let dt = now.duration_since(self.last).as_secs_f32();
        self.last = now;
        self.timings.frame_ms = self.timings.frame_ms * 0.9 + dt as f64 * 1e3 * 0.1;
        let ctx = ui.ctx().clone();
        self.state.tick(dt);
        self.take_requests(&ctx);
        self.poll_builds();
        if !keep_shot && let Some(img) = self.take_screenshot() {
            self.state.status = self.host.screenshot(&img);
        }
        let state = &mut self.state;
        let (panel_state, timings) = (&mut self.panel, self.timings);
        let mut actions = Actions::default();
        egui::Panel::left("parameters")
            .default_size(330.0)
            .resizable(true)
            .show(ui, |ui| {
                actions = panel::show(ui, state, panel_state, &timings);
            });
        let rect = ui.available_rect_before_wrap();
        orbit_controls(ui, rect, state);
        keys(ui, state, &mut actions);
        if actions.reset_camera {
            self.state.view.camera = OrbitCamera::default();
        }
        if let Some(r) = actions.export {
            self.start_export(r);
        }
        if let Some((layout, size)) = actions.maps {
            self.start_maps(layout, size);
        }
        if actions.screenshot {
            self.request_screenshot(&ctx);
        }
        if actions.load && !self.host.pick_toml() {
            self.state.status = "drop a planet.toml on the window to load it".into();
        }
        self.request_builds();
        // In the browser the builders run at a poll: this frame draws what it asked for.
        self.poll_builds();
        self.draw(ui, rect);
        self.drawn += 1;
        if self.edit_drawn
            && let Some(t) = self.edit.take()
        {
            self.timings.edit_ms = t.elapsed().as_secs_f64() * 1e3;
            self.edit_drawn = false;
        }
        let times = [
            self.timings.cpu_update_ms,
            self.timings.ground_ms,
            self.timings.edit_ms,
        ];
        self.host.shown(&self.state, self.drawn, rect, times);
        ctx.request_repaint();
        actions
    }

    /// Draws the planet into the view's texture and shows it over `rect`.
    fn draw(&mut self, ui: &mut egui::Ui, rect: egui::Rect) {
        let ppp = ui.ctx().pixels_per_point();
        let size = [
            ((rect.width() * ppp).round() as u32).max(1),
            ((rect.height() * ppp).round() as u32).max(1),
        ];
        let look = Look::new(&self.state.drawn_params(self.shown_tau));
        let g = &mut self.gfx;
        let view = g.texture(size).view.clone();
        let id = g.texture.as_ref().unwrap().id;
        let mut encoder = g.gpu.device.create_command_encoder(&Default::default());
        g.renderer.encode(
            &g.gpu,
            &mut encoder,
            Target::full(&view, size),
            &self.state.view,
            &look,
        );
        g.gpu.queue.submit([encoder.finish()]);
        let uv = egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0));
        ui.painter().image(id, rect, uv, egui::Color32::WHITE);
    }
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

/// eframe's device for the renderer: the backends this build has, the limits
/// [`Gpu::limits`] asks (WebGL2's on GL), no dithering of the planet's colours.
pub(crate) fn wgpu_options() -> egui_wgpu::WgpuConfiguration {
    let mut setup = egui_wgpu::WgpuSetupCreateNew::without_display_handle();
    #[cfg(not(target_arch = "wasm32"))]
    {
        setup.instance_descriptor.backends =
            wgpu::Backends::from_env().unwrap_or(wgpu::Backends::PRIMARY);
    }
    setup.device_descriptor = Arc::new(|adapter| wgpu::DeviceDescriptor {
        label: Some("little-planet"),
        required_limits: Gpu::limits(adapter),
        ..Default::default()
    });
    egui_wgpu::WgpuConfiguration {
        wgpu_setup: egui_wgpu::WgpuSetup::CreateNew(setup),
        ..Default::default()
    }
}
