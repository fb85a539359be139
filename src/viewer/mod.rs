//! `planet view`: an interactive window over the shared renderer. The UI state is plain
//! data ([`state`]), the panel is built from the parameter specs ([`panel`]), shells are
//! rebuilt off the UI thread with the newest request winning ([`worker`]), and the window
//! loop lives in [`app`].

pub mod app;
pub mod panel;
pub mod state;
pub mod worker;

pub use app::{ViewerOptions, run};
