//! `planet view` and the page: one eframe app (`app`) in a window (`native`) and in the
//! browser (`web`, started by src/web/viewer). The UI state is plain data (`state`), the
//! panel is built from the parameter specs (`panel`), the page's link from the table's
//! keys (`link`), and shells are rebuilt off the UI thread with the newest request
//! winning (`worker`).

pub(crate) mod app;
pub(crate) mod link;
#[cfg(not(target_arch = "wasm32"))]
mod native;
pub(crate) mod panel;
pub(crate) mod state;
#[cfg(target_arch = "wasm32")]
pub mod web;
pub(crate) mod worker;

#[cfg(not(target_arch = "wasm32"))]
pub use native::{ViewerOptions, run};
