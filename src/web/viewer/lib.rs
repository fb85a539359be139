//! The viewer's WebAssembly entry: `start(canvas)` and the page's calls, from
//! `little_planet::viewer::web`, which the same code as `planet view` serves.

#[cfg(target_arch = "wasm32")]
pub use little_planet::viewer::web::{download, load_toml, open_link, start};
