//! The viewer in the browser: the same app on eframe's web integration, drawn with WebGL2
//! (or WebGPU where the browser has it) into the page's canvas. Exports and screenshots
//! are downloads of the bytes the command line writes. The page's link carries the
//! parameters ([`super::link`]) both ways. Messages go to the page's status line, never
//! only to the console: a refused value, a failed export, a panic.
//!
//! The page (src/web/viewer/index.html) calls [`start`], and [`load_toml`], [`open_link`]
//! and [`download`] for its file picker, its link and its scripts.

use super::app::{ExportJob, Host, Request, Viewer, wgpu_options};
use super::link;
use super::state::UiState;
use crate::export::Format;
use crate::export::gltf::Light;
use crate::params::Params;
use crate::render::{RgbaImage, View};
use std::cell::RefCell;
use wasm_bindgen::prelude::*;

thread_local! {
    /// What the page asked since the last frame.
    static INBOX: RefCell<Vec<Request>> = const { RefCell::new(Vec::new()) };
    /// The running app's context, to wake it when the page asks something.
    static CONTEXT: RefCell<Option<egui::Context>> = const { RefCell::new(None) };
    /// The runner, kept for the page's life.
    static RUNNER: RefCell<Option<eframe::WebRunner>> = const { RefCell::new(None) };
}

fn ask(r: Request) {
    INBOX.with(|i| i.borrow_mut().push(r));
    CONTEXT.with(|c| {
        if let Some(ctx) = c.borrow().as_ref() {
            ctx.request_repaint();
        }
    });
}

fn document() -> web_sys::Document {
    web_sys::window()
        .and_then(|w| w.document())
        .expect("a page has a document")
}

/// Writes `text` into the page's status line (`#status`).
fn status_line(text: &str) {
    if let Some(el) = document().get_element_by_id("status") {
        el.set_text_content(Some(text));
    }
}

/// Offers `bytes` as a download named `name`.
fn offer(name: &str, bytes: &[u8], mime: &str) -> Result<(), JsValue> {
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob)?;
    let a: web_sys::HtmlAnchorElement = document().create_element("a")?.dyn_into()?;
    a.set_href(&url);
    a.set_download(name);
    a.click();
    web_sys::Url::revoke_object_url(&url)
}

fn mime(name: &str) -> &'static str {
    match name.rsplit('.').next() {
        Some("glb") => "model/gltf-binary",
        Some("gltf") => "model/gltf+json",
        Some("png") => "image/png",
        Some("toml" | "obj" | "mtl") => "text/plain",
        _ => "application/octet-stream",
    }
}

/// The page: downloads, the link, the status line, and what it tells its scripts
/// (`document.body.dataset`: frames drawn, the view's rectangle, the build times).
struct Page {
    link: Option<String>,
    status: String,
}

impl Host for Page {
    fn export(&mut self, job: ExportJob) -> String {
        let t = web_time::Instant::now();
        // planet.toml comes last with every export, as the command line writes it.
        let files = match job.encode() {
            Ok(files) => files,
            Err(e) => return format!("export failed: {e}"),
        };
        let mut names = Vec::new();
        for (name, bytes) in &files {
            if let Err(e) = offer(name, bytes, mime(name)) {
                return format!("download of {name} failed: {e:?}");
            }
            names.push(name.as_str());
        }
        format!(
            "downloaded {} in {:.0} ms",
            names.join(", "),
            t.elapsed().as_secs_f64() * 1e3
        )
    }

    fn maps(&mut self, params: crate::Params, spec: crate::maps::MapSpec) -> String {
        let t = web_time::Instant::now();
        let zip = crate::maps::encode_files(&params, &spec)
            .map_err(|e| format!("maps failed: {e}"))
            .and_then(|files| {
                crate::maps::zip::store(&files)
                    .map(|z| (files.len() - 2, z))
                    .ok_or_else(|| "maps refused: over a zip's 4 GiB: a smaller size".into())
            });
        match zip {
            Ok((n, bytes)) => match offer("planet-maps.zip", &bytes, "application/zip") {
                Ok(()) => format!(
                    "downloaded planet-maps.zip ({n} maps and maps.json) in {:.0} ms",
                    t.elapsed().as_secs_f64() * 1e3
                ),
                Err(e) => format!("download of planet-maps.zip failed: {e:?}"),
            },
            Err(e) => e,
        }
    }

    fn finished(&mut self) -> Option<String> {
        None
    }

    fn screenshot(&mut self, img: &RgbaImage) -> String {
        match img
            .encode_png()
            .map_err(|e| format!("{e}"))
            .and_then(|png| {
                offer("screenshot.png", &png, "image/png").map_err(|e| format!("{e:?}"))
            }) {
            Ok(()) => "downloaded screenshot.png".into(),
            Err(e) => format!("screenshot failed: {e}"),
        }
    }

    fn requests(&mut self) -> Vec<Request> {
        INBOX.with(|i| std::mem::take(&mut *i.borrow_mut()))
    }

    fn shown(&mut self, state: &UiState, drawn: u64, view: egui::Rect, times: [f64; 3]) {
        let hash = link::write(state);
        if self.link.as_ref() != Some(&hash) {
            if let Some(h) = web_sys::window().and_then(|w| w.history().ok()) {
                let url = if hash.is_empty() {
                    // No fragment: the page's own address.
                    document()
                        .location()
                        .and_then(|l| l.pathname().ok())
                        .unwrap_or_default()
                } else {
                    format!("#{hash}")
                };
                let _ = h.replace_state_with_url(&JsValue::NULL, "", Some(&url));
            }
            self.link = Some(hash);
        }
        if self.status != state.status {
            status_line(&state.status);
            self.status = state.status.clone();
        }
        if let Some(body) = document().body() {
            let data = body.dataset();
            let _ = data.set("frames", &drawn.to_string());
            if drawn == 1
                && let Some(p) = web_sys::window().and_then(|w| w.performance())
            {
                // From the page's start (navigation) to the first planet drawn.
                let _ = data.set("firstMs", &format!("{:.0}", p.now()));
            }
            let r = view;
            let _ = data.set(
                "view",
                &format!("{},{},{},{}", r.min.x, r.min.y, r.width(), r.height()),
            );
            let _ = data.set("updateMs", &format!("{:.2}", times[0]));
            let _ = data.set("groundMs", &format!("{:.2}", times[1]));
            let _ = data.set("editMs", &format!("{:.2}", times[2]));
            let _ = data.set("seed", &state.params.seed.to_string());
        }
    }

    fn export_label(&self) -> String {
        "download".into()
    }

    fn pick_toml(&mut self) -> bool {
        match document().get_element_by_id("toml-input") {
            Some(el) => el
                .dyn_into::<web_sys::HtmlElement>()
                .map(|e| e.click())
                .is_ok(),
            None => false,
        }
    }
}

/// The app in the page.
struct PageApp(Viewer);

impl eframe::App for PageApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.0.frame(ui, false);
    }
}

/// Starts the viewer in `canvas`, on the planet of the page's link.
#[wasm_bindgen]
pub async fn start(canvas: web_sys::HtmlCanvasElement) -> Result<(), JsValue> {
    std::panic::set_hook(Box::new(|info| {
        let msg = format!("the viewer stopped: {info}");
        status_line(&little_planet_core::error::one_line(msg.clone()));
        web_sys::console::error_1(&msg.into());
    }));
    let hash = document()
        .location()
        .and_then(|l| l.hash().ok())
        .unwrap_or_default();
    let mut state = UiState::new(Params::default(), View::default());
    state.status = link::read(&mut state, &hash).join("; ");
    let options = eframe::WebOptions {
        wgpu_options: wgpu_options(),
        dithering: false,
        depth_buffer: 0,
        ..Default::default()
    };
    let runner = eframe::WebRunner::new();
    RUNNER.with(|r| *r.borrow_mut() = Some(runner.clone()));
    runner
        .start(
            canvas,
            options,
            Box::new(move |cc| {
                CONTEXT.with(|c| *c.borrow_mut() = Some(cc.egui_ctx.clone()));
                let page = Page {
                    link: None,
                    status: String::new(),
                };
                Ok(Box::new(PageApp(Viewer::new(cc, state, Box::new(page))?)))
            }),
        )
        .await
}

/// Reads a file dropped on the canvas, then hands it to the viewer as a `planet.toml`.
pub(crate) fn read_dropped(name: String, file: egui::DroppedFileHandle) {
    wasm_bindgen_futures::spawn_local(async move {
        match file.bytes_async().await.map(String::from_utf8) {
            Ok(Ok(text)) => ask(Request::Toml { name, text }),
            Ok(Err(_)) => ask(Request::Status(format!(
                "{name}: not a planet.toml (not text)"
            ))),
            Err(e) => ask(Request::Status(format!("{name}: {e}"))),
        }
    });
}

/// Sets the panel from a `planet.toml` the page's file picker read.
#[wasm_bindgen(js_name = loadToml)]
pub fn load_toml(name: String, text: String) {
    ask(Request::Toml { name, text });
}

/// Shows the planet of a link's fragment (`#seed=7&shading=pixel`), as opening it would.
#[wasm_bindgen(js_name = openLink)]
pub fn open_link(hash: String) {
    ask(Request::Link(hash));
}

/// Downloads the planet shown as `format` (`glb`, `gltf`, `obj`, `usd`, `all`), with the
/// glTF `light` (`blender`, the default, or `viewer`), as the panel's button does.
#[wasm_bindgen]
pub fn download(format: &str, light: Option<String>) -> Result<(), JsValue> {
    let refused = |e: String| JsValue::from(js_sys::Error::new(&e));
    let format: Format = format.parse().map_err(refused)?;
    let light: Light = light
        .as_deref()
        .unwrap_or("blender")
        .parse()
        .map_err(refused)?;
    ask(Request::Export(format, light));
    Ok(())
}

/// Downloads the texture maps of the planet shown (`planet maps`, every layer) as
/// `planet-maps.zip`, in `layout` (`equirect`, the default, or `cube`) at `size` (2048), as
/// the panel's button does.
#[wasm_bindgen(js_name = downloadMaps)]
pub fn download_maps(layout: Option<String>, size: Option<u32>) -> Result<(), JsValue> {
    let refused = |e: String| JsValue::from(js_sys::Error::new(&e));
    let layout: crate::maps::Layout = layout
        .as_deref()
        .unwrap_or("equirect")
        .parse()
        .map_err(refused)?;
    ask(Request::Maps(layout, size.unwrap_or(2048)));
    Ok(())
}
