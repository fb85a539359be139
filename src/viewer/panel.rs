//! The side panel: every parameter, grouped as the original's panel grouped them (Weather,
//! Planet, Space!, Advanced, then this re-make's Mesh keys), built from the parameter
//! specs so it cannot fall out of step with them; then the view, animation and output
//! controls. Edits go through `Params::set` and `Params::validate`, like every other
//! way in.

use super::state::UiState;
use crate::export::Format;
use crate::params::{Color, NormalMethod, ParamSpec, Params, SphereKind};
use crate::render::{NormalMode, Shell};

/// The largest segment count the panel offers (the command line allows more).
pub const MAX_VIEW_SEGMENTS: u32 = 2048;

/// What the panel asks the window to do this frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Actions {
    pub export: Option<Format>,
    pub screenshot: bool,
    pub reset_camera: bool,
}

/// Timings shown in the panel, milliseconds.
#[derive(Clone, Copy, Debug, Default)]
pub struct Timings {
    pub frame_ms: f64,
    pub cpu_update_ms: f64,
    pub ground_ms: f64,
}

/// The panel's edit state that is not a parameter.
#[derive(Clone, Debug)]
pub struct PanelState {
    pub export_format: Format,
}

impl Default for PanelState {
    fn default() -> Self {
        PanelState {
            export_format: Format::Glb,
        }
    }
}

fn toml_text(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// Applies one edit, keeping the parameters valid; a rejected value becomes the status.
fn apply(state: &mut UiState, key: &str, value: &str) {
    let mut p = state.params.clone();
    match p.set(key, value).and_then(|_| p.validate()) {
        Ok(()) => state.params = p,
        Err(e) => state.status = e.to_string(),
    }
}

/// One parameter's control.
fn param_row(ui: &mut egui::Ui, state: &mut UiState, spec: &ParamSpec, current: &toml::Value) {
    let key = spec.key;
    let label = key.replace('_', " ");
    ui.horizontal(|ui| {
        ui.label(&label).on_hover_text(spec.effect);
        match current {
            toml::Value::Float(v) => {
                let mut x = *v as f32;
                let resp = match (spec.min, spec.max) {
                    (Some(a), Some(b)) if b - a <= 1.0e4 => {
                        ui.add(egui::Slider::new(&mut x, a as f32..=b as f32))
                    }
                    _ => ui.add(egui::DragValue::new(&mut x).speed(0.1)),
                };
                if resp.on_hover_text(spec.effect).changed() {
                    apply(state, key, &x.to_string());
                }
            }
            toml::Value::Integer(v) => {
                let mut x = *v as u32;
                let max = if key == "segments" {
                    MAX_VIEW_SEGMENTS
                } else {
                    spec.max.unwrap_or(u32::MAX as f64) as u32
                };
                let min = spec.min.unwrap_or(0.0) as u32;
                let resp = ui.add(egui::DragValue::new(&mut x).range(min..=max));
                if resp.on_hover_text(spec.effect).changed() {
                    apply(state, key, &x.to_string());
                }
            }
            toml::Value::String(s) if s.starts_with('#') => {
                if let Ok(Color(mut rgb)) = s.parse::<Color>()
                    && ui.color_edit_button_srgb(&mut rgb).changed()
                {
                    apply(state, key, &Color(rgb).to_string());
                }
            }
            toml::Value::String(s) => {
                let names: &[&str] = match key {
                    "sphere" => SphereKind::NAMES,
                    "normals" => NormalMethod::NAMES,
                    _ => &[],
                };
                let mut chosen = s.clone();
                egui::ComboBox::from_id_salt(key)
                    .selected_text(&chosen)
                    .show_ui(ui, |ui| {
                        for n in names {
                            ui.selectable_value(&mut chosen, n.to_string(), *n);
                        }
                    });
                if &chosen != s {
                    apply(state, key, &chosen);
                }
            }
            other => {
                ui.label(toml_text(other));
            }
        }
    });
}

/// The whole panel.
pub fn show(
    ui: &mut egui::Ui,
    state: &mut UiState,
    panel: &mut PanelState,
    timings: &Timings,
) -> Actions {
    let mut actions = Actions::default();
    ui.heading("little planet");
    ui.label(format!(
        "frame {:.1} ms · CPU update {:.2} ms (water + clouds) · ground {:.0} ms",
        timings.frame_ms, timings.cpu_update_ms, timings.ground_ms
    ));
    ui.separator();

    egui::ScrollArea::vertical().show(ui, |ui| {
        let specs = Params::specs();
        let table = state.params.to_toml_table();
        let mut groups: Vec<&str> = Vec::new();
        for s in &specs {
            if !groups.contains(&s.group) {
                groups.push(s.group);
            }
        }
        for group in groups {
            egui::CollapsingHeader::new(group)
                .default_open(group != "Mesh")
                .show(ui, |ui| {
                    for spec in specs.iter().filter(|s| s.group == group) {
                        // Time is the animation clock below.
                        if spec.key == "time" {
                            continue;
                        }
                        if let Some(v) = table.get(spec.key) {
                            param_row(ui, state, spec, v);
                        }
                    }
                });
        }

        egui::CollapsingHeader::new("View")
            .default_open(true)
            .show(ui, |ui| {
                ui.horizontal(|ui| {
                    ui.label("normals");
                    for m in NormalMode::ALL {
                        ui.radio_value(&mut state.view.normals, m, m.name());
                    }
                });
                ui.checkbox(&mut state.view.wireframe, "wireframe (W)");
                ui.horizontal_wrapped(|ui| {
                    for s in Shell::ALL {
                        ui.checkbox(&mut state.view.visible[s as usize], s.name());
                    }
                });
                if ui.button("reset camera").clicked() {
                    actions.reset_camera = true;
                }
            });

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
                        state.time_s * 4.0
                    ));
                });
                ui.add(egui::Slider::new(&mut state.speed, 0.0..=8.0).text("speed"));
            });

        egui::CollapsingHeader::new("Output")
            .default_open(true)
            .show(ui, |ui| {
                ui.horizontal(|ui| {
                    egui::ComboBox::from_id_salt("format")
                        .selected_text(panel.export_format.name())
                        .show_ui(ui, |ui| {
                            for f in Format::ALL {
                                ui.selectable_value(&mut panel.export_format, f, f.name());
                            }
                        });
                    if ui.button("export to out/").clicked() {
                        actions.export = Some(panel.export_format);
                    }
                });
                if ui.button("screenshot (F12)").clicked() {
                    actions.screenshot = true;
                }
            });
        if !state.status.is_empty() {
            ui.separator();
            ui.label(&state.status);
        }
    });
    actions
}
