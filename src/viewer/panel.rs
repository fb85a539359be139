//! The side panel: every parameter, grouped as the original's panel grouped them (Weather,
//! Planet, Space!, Advanced, then this re-make's Mesh keys), built from the parameter
//! specs so it cannot fall out of step with them; then the view, animation and output
//! controls. Edits go through `Params::set` and `Params::validate`, like every other
//! way in.

use super::state::UiState;
use crate::export::Format;
use crate::export::gltf::Light;
use crate::params::{Color, Group, Panel, ParamKind, ParamSpec, Params};
use crate::render::Shading;
use crate::shell::{Shell, ShellSet};

/// What the panel asks the window to do this frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Actions {
    pub export: Option<ExportRequest>,
    /// Texture maps of the planet shown (`planet maps`): the layout and size.
    pub maps: Option<(crate::maps::Layout, u32)>,
    pub screenshot: bool,
    pub reset_camera: bool,
    /// Load a `planet.toml` (the page's file picker).
    pub load: bool,
}

/// An export the panel asks for: the format, and the animation to export from the time
/// shown (`None`: the frame shown).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ExportRequest {
    pub format: Format,
    /// Seconds, frames per second, looped.
    pub animation: Option<(f32, u32, bool)>,
    /// The glTF light (`--light`).
    pub light: Light,
}

/// Timings shown in the panel, milliseconds.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Timings {
    pub frame_ms: f64,
    pub cpu_update_ms: f64,
    pub ground_ms: f64,
    /// The last edit of the ground or atmosphere: from the frame that took it to the end
    /// of the frame that drew the rebuilt shells.
    pub edit_ms: f64,
}

/// The panel's edit state that is not a parameter.
#[derive(Clone, Debug)]
pub(crate) struct PanelState {
    pub export_format: Format,
    /// Seconds of animation to export (0: the frame shown).
    pub animate_seconds: f32,
    /// The exported animation's frames per second.
    pub fps: u32,
    pub looped: bool,
    /// The glTF light of an export (`--light`).
    pub light: Light,
    /// Where exports and screenshots go (`--out`, or downloads), as the button says it.
    pub export_label: String,
    /// The maps' layout and size (`planet maps --layout --size`).
    pub maps_layout: crate::maps::Layout,
    pub maps_size: u32,
}

impl Default for PanelState {
    fn default() -> Self {
        PanelState {
            export_format: Format::Glb,
            animate_seconds: 0.0,
            fps: crate::animation::DEFAULT_FPS,
            looped: false,
            light: Light::default(),
            export_label: "export to out".into(),
            maps_layout: crate::maps::Layout::Equirect,
            maps_size: 2048,
        }
    }
}

/// Applies one edit, keeping the parameters valid (and, for a new base sphere, within
/// memory); a rejected value becomes the status.
fn apply(state: &mut UiState, spec: &ParamSpec, value: &str) {
    let mut p = state.params.clone();
    let checked = p
        .set(spec.key, value)
        .and_then(|_| p.validate())
        .and_then(|_| {
            if spec.base_sphere {
                crate::memory::check(&p)
            } else {
                Ok(())
            }
        });
    match checked {
        Ok(()) => state.params = p,
        Err(e) => state.status = e.to_string(),
    }
}

/// One parameter's control, chosen by its kind and range.
fn param_row(ui: &mut egui::Ui, state: &mut UiState, spec: &ParamSpec, current: &toml::Value) {
    let label = spec.key.replace('_', " ");
    let cap = match spec.panel {
        Panel::EditUpTo(max) => max,
        Panel::Edit | Panel::Clock => f64::INFINITY,
    };
    let (lo, hi) = spec.range.unwrap_or((f64::MIN, f64::MAX));
    let hi = hi.min(cap);
    ui.horizontal(|ui| {
        ui.label(&label).on_hover_text(spec.effect);
        let edited = match (spec.kind, current) {
            (ParamKind::Number, toml::Value::Float(v)) => {
                let mut x = *v as f32;
                let resp = if hi - lo <= 1.0e4 {
                    ui.add(egui::Slider::new(&mut x, lo as f32..=hi as f32))
                } else {
                    ui.add(egui::DragValue::new(&mut x).speed(0.1))
                };
                resp.on_hover_text(spec.effect)
                    .changed()
                    .then(|| x.to_string())
            }
            (ParamKind::Integer, toml::Value::Integer(v)) => {
                let mut x = *v as u32;
                let range = lo.max(0.0) as u32..=hi.min(u32::MAX as f64) as u32;
                let resp = ui.add(egui::DragValue::new(&mut x).range(range));
                resp.on_hover_text(spec.effect)
                    .changed()
                    .then(|| x.to_string())
            }
            (ParamKind::Color, toml::Value::String(s)) => {
                let mut rgb = s.parse::<Color>().map(|c| c.0).unwrap_or_default();
                ui.color_edit_button_srgb(&mut rgb)
                    .changed()
                    .then(|| Color(rgb).to_string())
            }
            (ParamKind::Keyword(names), toml::Value::String(s)) => {
                let mut chosen = s.clone();
                egui::ComboBox::from_id_salt(spec.key)
                    .selected_text(&chosen)
                    .show_ui(ui, |ui| {
                        for n in names {
                            ui.selectable_value(&mut chosen, n.to_string(), *n);
                        }
                    });
                (&chosen != s).then_some(chosen)
            }
            (_, other) => {
                ui.label(other.to_string());
                None
            }
        };
        if let Some(value) = edited {
            apply(state, spec, &value);
        }
    });
}

/// The whole panel: the timings, then the parameters and the view, animation and output
/// controls in a scrolling column.
pub(crate) fn show(
    ui: &mut egui::Ui,
    state: &mut UiState,
    panel: &mut PanelState,
    timings: &Timings,
) -> Actions {
    let mut actions = Actions::default();
    ui.heading("little planet");
    ui.label(format!(
        "frame {:.1} ms · CPU update {:.2} ms (water + clouds) · ground {:.0} ms · edit {:.0} ms",
        timings.frame_ms, timings.cpu_update_ms, timings.ground_ms, timings.edit_ms
    ));
    ui.separator();
    egui::ScrollArea::vertical().show(ui, |ui| {
        parameters(ui, state);
        view_controls(ui, state, &mut actions);
        animation_controls(ui, state);
        output_controls(ui, panel, &mut actions);
        if !state.status.is_empty() {
            ui.separator();
            ui.label(&state.status);
        }
    });
    actions
}

/// Every edited parameter, in its panel group, in table order.
fn parameters(ui: &mut egui::Ui, state: &mut UiState) {
    let specs = Params::specs();
    let table = state.params.to_toml_table();
    for group in Group::ALL {
        egui::CollapsingHeader::new(group.name())
            .default_open(group.is_original())
            .show(ui, |ui| {
                let edited = |s: &&ParamSpec| s.group == group && s.panel != Panel::Clock;
                let present = state.params.shells();
                // The rows of a shell switched off stay, greyed, under one line that says so.
                let mut said = ShellSet::NONE;
                for spec in specs.iter().filter(edited) {
                    let Some(v) = table.get(spec.key) else {
                        continue;
                    };
                    let off = spec
                        .shell
                        .filter(|&s| !present.has(s) && Params::switch_of(s) != Some(spec.key));
                    match off {
                        Some(shell) => {
                            if !said.has(shell) {
                                said = said.union(ShellSet::of(&[shell]));
                                ui.label(format!(
                                    "{shell} is off (Worlds: {})",
                                    Params::switch_of(shell).unwrap_or_default()
                                ));
                            }
                            ui.add_enabled_ui(false, |ui| param_row(ui, state, spec, v));
                        }
                        None => param_row(ui, state, spec, v),
                    }
                }
            });
    }
}

/// The shading mode, the wireframe, the shells drawn, the camera.
fn view_controls(ui: &mut egui::Ui, state: &mut UiState, actions: &mut Actions) {
    egui::CollapsingHeader::new("View")
        .default_open(true)
        .show(ui, |ui| {
            ui.horizontal(|ui| {
                ui.label("shading");
                for m in Shading::ALL {
                    ui.radio_value(&mut state.view.shading, m, m.name());
                }
            });
            ui.checkbox(&mut state.view.wireframe, "wireframe (W)");
            ui.horizontal_wrapped(|ui| {
                for s in Shell::ALL {
                    ui.checkbox(state.view.visible.flag_mut(s), s.name());
                }
            });
            if ui.button("reset camera").clicked() {
                actions.reset_camera = true;
            }
        });
}

/// Play / pause and the animation speed.
fn animation_controls(ui: &mut egui::Ui, state: &mut UiState) {
    egui::CollapsingHeader::new("Animation")
        .default_open(true)
        .show(ui, |ui| {
            ui.horizontal(|ui| {
                let label = if state.playing { "pause" } else { "play" };
                if ui.button(label).on_hover_text("Space").clicked() {
                    state.playing = !state.playing;
                }
                ui.label(format!(
                    "t = {:.2} s (tau {:.1})",
                    state.time_s,
                    state.tau()
                ));
            });
            ui.add(egui::Slider::new(&mut state.speed, 0.0..=8.0).text("speed"));
        });
}

/// Export and screenshot.
fn output_controls(ui: &mut egui::Ui, panel: &mut PanelState, actions: &mut Actions) {
    egui::CollapsingHeader::new("Output")
        .default_open(true)
        .show(ui, |ui| {
            ui.horizontal(|ui| {
                egui::ComboBox::from_id_salt("format")
                    .selected_text(panel.export_format.name())
                    .show_ui(ui, |ui| {
                        for f in Format::standalone() {
                            ui.selectable_value(&mut panel.export_format, f, f.name());
                        }
                    });
                if ui.button(&panel.export_label).clicked() {
                    let a = panel.animate_seconds;
                    actions.export = Some(ExportRequest {
                        format: panel.export_format,
                        animation: (a > 0.0).then_some((a, panel.fps, panel.looped)),
                        light: panel.light,
                    });
                }
            });
            ui.horizontal(|ui| {
                ui.label("glTF light").on_hover_text(
                    "blender: pi x 683 lux for Blender's importer; viewer: pi lux for three.js and the web's viewers",
                );
                for l in Light::ALL {
                    ui.radio_value(&mut panel.light, l, l.name());
                }
            });
            ui.horizontal(|ui| {
                ui.add(
                    egui::DragValue::new(&mut panel.animate_seconds)
                        .range(0.0..=60.0)
                        .speed(0.1)
                        .suffix(" s"),
                )
                .on_hover_text("seconds of water and clouds to export from the time shown (0: the frame shown)");
                ui.label("animation at");
                ui.add(
                    egui::DragValue::new(&mut panel.fps)
                        .range(crate::animation::MIN_FPS..=crate::animation::MAX_FPS)
                        .suffix(" fps"),
                );
                ui.checkbox(&mut panel.looped, "loop");
            });
            ui.horizontal(|ui| {
                egui::ComboBox::from_id_salt("maps layout")
                    .selected_text(panel.maps_layout.name())
                    .show_ui(ui, |ui| {
                        for l in crate::maps::Layout::ALL {
                            ui.selectable_value(&mut panel.maps_layout, l, l.name());
                        }
                    });
                ui.add(
                    egui::DragValue::new(&mut panel.maps_size)
                        .range(crate::maps::MIN_SIZE..=8192)
                        .speed(16),
                )
                .on_hover_text("the equirectangular width (the map is N x N/2), or the cube's face");
                if ui
                    .button("texture maps")
                    .on_hover_text(
                        "planet maps: height, albedo, normals, roughness, water, clouds, emission and biomes, with maps.json",
                    )
                    .clicked()
                {
                    actions.maps = Some((panel.maps_layout, panel.maps_size));
                }
            });
            ui.horizontal(|ui| {
                if ui.button("screenshot (F12)").clicked() {
                    actions.screenshot = true;
                }
                if ui
                    .button("load planet.toml")
                    .on_hover_text("or drop one on the planet")
                    .clicked()
                {
                    actions.load = true;
                }
            });
        });
}
