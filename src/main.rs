//! `planet`: the command-line front end. Errors become one message and a non-zero exit
//! here, at the binary's edge.

mod cli;

use std::process::ExitCode;

fn main() -> ExitCode {
    // An interrupted export removes its temporary files: no partial file is left.
    let _ = ctrlc::set_handler(|| {
        little_planet::atomic::remove_pending();
        std::process::exit(130);
    });
    match cli::run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            // 2 for input the user can correct (as clap's usage errors), 1 otherwise.
            if e.downcast_ref::<little_planet::ParamError>().is_some() {
                ExitCode::from(2)
            } else {
                ExitCode::from(1)
            }
        }
    }
}
