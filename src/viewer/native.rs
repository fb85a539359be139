//! `planet view`'s window: the viewer on eframe's native integration. Exports are written
//! into `--out` on a thread, as `planet export` writes them; F12 screenshots go there too.
//! `--frames N --screenshot FILE` draws N frames, then writes the window's last one.

use super::app::{ExportJob, Host, Viewer, wgpu_options};
use super::state::UiState;
use crate::error::RenderError;
use crate::export;
use crate::params::Params;
use crate::render::RgbaImage;
use std::path::PathBuf;
use std::sync::mpsc::{Receiver, channel};
use std::time::Instant;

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

/// Files into `out_dir`.
struct Folder {
    out_dir: PathBuf,
    done: Option<Receiver<String>>,
}

impl Host for Folder {
    fn export(&mut self, job: ExportJob) -> String {
        let dir = self.out_dir.clone();
        let (tx, rx) = channel();
        let format = job.format;
        std::thread::spawn(move || {
            let t = Instant::now();
            let written = job.with_planet(|planet, opts| {
                export::write_with(planet, &job.params, job.format, &dir, opts)
            });
            let msg = match written {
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
        self.done = Some(rx);
        format!("exporting {format} into {} ...", self.out_dir.display())
    }

    fn maps(&mut self, params: crate::Params, spec: crate::maps::MapSpec) -> String {
        let dir = self.out_dir.join("maps");
        let (tx, rx) = channel();
        let shown = dir.display().to_string();
        std::thread::spawn(move || {
            let t = Instant::now();
            let msg = match crate::atomic::prepare_dir(&dir)
                .and_then(|_| crate::maps::write(&params, &spec, &dir))
            {
                Ok(files) => format!(
                    "wrote {} maps and maps.json into {} in {:.0} ms",
                    files.len() - 2,
                    dir.display(),
                    t.elapsed().as_secs_f64() * 1e3
                ),
                Err(e) => format!("maps failed: {e}"),
            };
            let _ = tx.send(msg);
        });
        self.done = Some(rx);
        format!("writing maps into {shown} ...")
    }

    fn finished(&mut self) -> Option<String> {
        let msg = self.done.as_ref()?.try_recv().ok()?;
        self.done = None;
        Some(msg)
    }

    fn screenshot(&mut self, img: &RgbaImage) -> String {
        let secs = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_secs())
            .unwrap_or(0);
        let path = self.out_dir.join(format!("screenshot-{secs}.png"));
        match crate::atomic::prepare_dir(&self.out_dir).and_then(|_| img.write_png(&path)) {
            Ok(()) => format!("saved {}", path.display()),
            Err(e) => format!("screenshot failed: {e}"),
        }
    }

    fn export_label(&self) -> String {
        format!("export to {}", self.out_dir.display())
    }

    fn out_dir(&self) -> &std::path::Path {
        &self.out_dir
    }
}

/// The window's app: the viewer, and the `--frames` / `--screenshot` count.
struct Window {
    viewer: Viewer,
    frames: Option<u32>,
    screenshot: Option<PathBuf>,
    /// Asked eframe for the last frame's pixels.
    asked: bool,
    result: std::rc::Rc<std::cell::RefCell<Result<u32, RenderError>>>,
}

impl eframe::App for Window {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.viewer.frame(ui, self.screenshot.is_some());
        let drawn = self.viewer.drawn as u32;
        let Some(n) = self.frames else { return };
        let ctx = ui.ctx();
        match &self.screenshot {
            None if drawn >= n => {
                *self.result.borrow_mut() = Ok(drawn);
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            }
            Some(_) if drawn >= n && !self.asked => {
                // eframe reads back the next frame it paints: this one, frame n.
                self.asked = true;
                self.viewer.request_screenshot(ctx);
            }
            Some(path) => {
                if let Some(img) = self.viewer.take_screenshot() {
                    *self.result.borrow_mut() = img
                        .write_png(path)
                        .map(|_| n)
                        .map_err(|e| RenderError::Device(e.to_string()));
                    ctx.send_viewport_cmd(egui::ViewportCommand::Close);
                }
            }
            None => {}
        }
    }
}

/// Opens the viewer window and runs until it is closed (or `frames` have been drawn).
/// Returns the number of frames drawn.
pub fn run(opts: ViewerOptions) -> Result<u32, RenderError> {
    let (w, h) = opts.size;
    let native = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("little planet")
            .with_inner_size([w as f32, h as f32]),
        wgpu_options: wgpu_options(),
        dithering: false,
        depth_buffer: 0,
        ..Default::default()
    };
    let result = std::rc::Rc::new(std::cell::RefCell::new(Ok(0)));
    let closed = result.clone();
    let shared = result;
    let state = UiState::new(opts.params.clone(), opts.view.clone());
    let host = Folder {
        out_dir: opts.out_dir.clone(),
        done: None,
    };
    eframe::run_native(
        "little planet",
        native,
        Box::new(move |cc| {
            let viewer = Viewer::new(cc, state, Box::new(host))?;
            Ok(Box::new(Window {
                viewer,
                frames: opts.frames,
                screenshot: opts.screenshot.clone(),
                asked: false,
                result: shared,
            }))
        }),
    )
    .map_err(|e| RenderError::Window(e.to_string()))?;
    closed.replace(Ok(0))
}
