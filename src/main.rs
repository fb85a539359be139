//! `planet`: the command-line front end. Errors become one message and a non-zero exit
//! here, at the binary's edge.

mod cli;

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = cli::Cli::parse();
    if cli.uses_gpu() {
        quiet_headless_wayland();
    }
    // An interrupted export removes its temporary files: no partial file is left.
    let _ = ctrlc::set_handler(|| {
        little_planet::atomic::remove_pending();
        std::process::exit(130);
    });
    match cli::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(exit_status(&e))
        }
    }
}

/// 2 for input the user can correct (as clap's usage errors): a parameter, an option's
/// value, an image size; 1 for everything else (I/O, a missing Blender, the GPU).
fn exit_status(e: &anyhow::Error) -> u8 {
    let usage = e.chain().any(|cause| {
        cause.is::<little_planet::ParamError>()
            || matches!(
                cause.downcast_ref::<little_planet::RenderError>(),
                Some(little_planet::RenderError::Size { .. })
            )
    });
    if usage { 2 } else { 1 }
}

/// Without a session runtime folder (a headless machine, CI), the Vulkan loader's
/// Wayland probe prints "error: XDG_RUNTIME_DIR is invalid or not set" once per adapter
/// query, on every `planet render`. A private empty folder in its place makes the probe
/// find no compositor, silently; X11 and headless rendering are unaffected.
fn quiet_headless_wayland() {
    #[cfg(all(unix, feature = "gpu"))]
    {
        use std::os::unix::fs::DirBuilderExt;
        let valid =
            std::env::var_os("XDG_RUNTIME_DIR").is_some_and(|d| std::path::Path::new(&d).is_dir());
        if valid {
            return;
        }
        // SAFETY: getuid(2) has no preconditions.
        let uid = unsafe { libc::getuid() };
        let dir = std::env::temp_dir().join(format!("little-planet-runtime-{uid}"));
        let made = std::fs::DirBuilder::new().mode(0o700).create(&dir);
        if made.is_ok() || dir.is_dir() {
            // SAFETY: called from `main` before the interrupt handler's thread or any other
            // thread exists.
            unsafe { std::env::set_var("XDG_RUNTIME_DIR", &dir) };
        }
    }
}
