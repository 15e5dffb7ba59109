//! The `versor` binary: parse arguments, run, map errors to exit codes.

use clap::Parser;
use std::process::ExitCode;
use versor::cli::{Cli, UserError, run};

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            // A closed pipe (e.g. `| head`) is not a failure of ours.
            if let Some(io) = err.downcast_ref::<std::io::Error>()
                && io.kind() == std::io::ErrorKind::BrokenPipe
            {
                return ExitCode::SUCCESS;
            }
            eprintln!("error: {err:#}");
            if err.downcast_ref::<UserError>().is_some() { ExitCode::from(2) } else { ExitCode::FAILURE }
        }
    }
}
