//! The page's link: the parameters that differ from the defaults, as the table's keys, and
//! the view's own keys (`shading`, `wireframe`, `play`), in a URL fragment such as
//! `#seed=7&sea_level=10&shading=pixel`. Reading one applies each assignment by the table's
//! rules; a refused one keeps the default and gives the table's message.

use super::state::UiState;
use crate::params::Params;
use crate::render::{Shading, View};

/// The view's keys beside the table's.
const VIEW_KEYS: [&str; 3] = ["shading", "wireframe", "play"];

/// The fragment (without `#`) for what `state` shows.
// The page writes its link; the window only reads one.
#[cfg_attr(not(any(target_arch = "wasm32", test)), allow(dead_code))]
pub(crate) fn write(state: &UiState) -> String {
    let mut parts = crate::link::write(&state.params);
    let view = View::default();
    if state.view.shading != view.shading {
        parts.push(format!("shading={}", state.view.shading.name()));
    }
    if state.view.wireframe {
        parts.push("wireframe=on".into());
    }
    if !state.playing {
        parts.push("play=off".into());
    }
    parts.join("&")
}

/// `on` / `off` (also `true` / `false`, `1` / `0`).
fn switch(key: &str, value: &str) -> Result<bool, String> {
    match value {
        "on" | "true" | "1" => Ok(true),
        "off" | "false" | "0" => Ok(false),
        _ => Err(format!(
            "`{key}` = `{value}` is not allowed: expected on or off"
        )),
    }
}

/// Applies the fragment `link` (with or without `#`) to the defaults: `state`'s parameters
/// and view become the link's. Each refused assignment keeps its default; their messages,
/// in the link's order.
pub(crate) fn read(state: &mut UiState, link: &str) -> Vec<String> {
    let fragment = crate::link::read(link, &VIEW_KEYS);
    let mut view = View {
        camera: state.view.camera,
        ..View::default()
    };
    let mut playing = true;
    let mut errors = fragment.errors;
    for (key, value) in &fragment.other {
        let done = match key.as_str() {
            "shading" => value
                .parse::<Shading>()
                .map(|s| view.shading = s)
                .map_err(|_| {
                    format!(
                        "`shading` = `{value}` is not allowed: expected {}",
                        Shading::NAMES.join(", ")
                    )
                }),
            "wireframe" => switch(key, value).map(|on| view.wireframe = on),
            "play" => switch(key, value).map(|on| playing = on),
            _ => unreachable!("crate::link::read hands back only VIEW_KEYS"),
        };
        if let Err(e) = done {
            errors.push(e);
        }
    }
    debug_assert!(VIEW_KEYS.iter().all(|k| Params::spec(k).is_err()));
    state.params = fragment.params;
    state.view = view;
    state.playing = playing;
    state.time_s = state.params.time / crate::scene::TAU_PER_SECOND;
    errors
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state() -> UiState {
        UiState::new(Params::default(), View::default())
    }

    #[test]
    fn a_link_carries_what_differs_and_comes_back_unchanged() {
        let mut s = state();
        assert_eq!(write(&s), "");
        s.params.set("seed", "7").unwrap();
        s.params.set("sea_level", "10").unwrap();
        s.params.set("cloud_color", "#102030").unwrap();
        s.view.shading = Shading::Pixel;
        s.playing = false;
        let link = write(&s);
        for key in [
            "seed=7",
            "sea_level=10",
            "cloud_color=%23102030",
            "shading=pixel",
            "play=off",
        ] {
            assert!(link.contains(key), "{link}");
        }
        let mut t = state();
        assert!(read(&mut t, &format!("#{link}")).is_empty());
        assert_eq!(t.params, s.params);
        assert_eq!(t.view, s.view);
        assert!(!t.playing);
    }

    #[test]
    fn a_refused_value_keeps_its_default_with_the_tables_message() {
        let mut s = state();
        let errors = read(&mut s, "#seed=7&sea_level=1e9&shading=x&wireframe=on");
        assert_eq!(s.params.seed, 7);
        assert_eq!(s.params.sea_level, Params::default().sea_level);
        assert!(s.view.wireframe);
        assert_eq!(s.view.shading, Shading::Cpu);
        let mut p = Params::default();
        let want = p
            .set("sea_level", "1e9")
            .and_then(|_| p.validate())
            .unwrap_err()
            .to_string();
        assert_eq!(errors[0], want);
        assert!(
            errors[1].starts_with("`shading` = `x` is not allowed"),
            "{errors:?}"
        );
        assert_eq!(errors.len(), 2);
    }
}
