//! The integration tests, one binary: each module tests one part of the crate from
//! outside, as a user of the library or of `planet` would. One binary links the crate
//! once (a binary per file linked it 15 times, which was most of CI's time).
//!
//! Run one module with `cargo test --release --test suite MODULE::`, for example
//! `cargo test --release --test suite noise_reference::`.

mod common;
mod measure;
mod tools;

mod animation;
mod atomic;
mod bake;
mod bindings;
mod blender;
mod blender_addon;
mod cli;
mod clip;
mod color;
mod export_files;
mod external_tools;
mod figures;
mod maps;
mod noise_batch;
mod noise_reference;
mod normals;
mod paper_bytes;
mod params_parse;
mod python;
mod random_planets;
mod render;
mod render_cli;
mod shaders;
mod shells;
mod sphere;
mod usd;
mod web;
mod web_core;
mod web_viewer;
mod workflows;
mod worlds;
