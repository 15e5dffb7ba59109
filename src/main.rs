//! The `versor` binary: parse arguments, run, map errors to exit codes.

// (stderr through `versor::say!`, which cannot panic on a closed pipe)
#![deny(clippy::print_stderr)]

use clap::Parser;
use std::process::ExitCode;
use versor::cli::{Cli, Interrupted, UserError, run};

/// Mesa's Vulkan device-select layer connects to Wayland while it lists the GPUs
/// whenever the instance enables the Wayland surface extension (wgpu always does),
/// and with no Wayland session it prints "error: XDG_RUNTIME_DIR is invalid" twice
/// — on every `versor render` over ssh or in CI. versor orders the adapters itself,
/// so with no Wayland display, and no device choice asked of the layer, it is
/// switched off through its documented `NODEVICE_SELECT`.
fn quiet_vulkan_layers() {
    use versor::process::env_is_set;
    if !env_is_set("WAYLAND_DISPLAY") && !env_is_set("MESA_VK_DEVICE_SELECT") && !env_is_set("NODEVICE_SELECT") {
        // SAFETY: the first thing main does, while this is the only thread.
        #[allow(unsafe_code)]
        unsafe {
            std::env::set_var("NODEVICE_SELECT", "1");
        }
    }
}

fn main() -> ExitCode {
    versor::process::keep_freed_memory();
    quiet_vulkan_layers();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        // help and version to stdout as clap writes them; a usage error as one line,
        // through the same clipping as every other message (a pasted megabyte stays
        // one short line)
        Err(e) if !e.use_stderr() => e.exit(),
        Err(e) => {
            let args: Vec<String> = std::env::args_os().map(|a| a.to_string_lossy().into_owned()).collect();
            versor::say!("{}", versor::text::clip_long_words(&versor::cli::usage_error(&e, &args)));
            return ExitCode::from(u8::try_from(e.exit_code()).unwrap_or(2));
        }
    };
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            // A closed pipe (e.g. `| head`) is not a failure of ours.
            if let Some(io) = err.downcast_ref::<std::io::Error>()
                && io.kind() == std::io::ErrorKind::BrokenPipe
            {
                return ExitCode::SUCCESS;
            }
            if err.downcast_ref::<Interrupted>().is_some() {
                versor::say!("{err}");
                return ExitCode::from(130);
            }
            let message = versor::text::without_source_locations(&format!("error: {err:#}"));
            versor::say!("{}", versor::text::clip_long_words(&message));
            if err.downcast_ref::<UserError>().is_some() { ExitCode::from(2) } else { ExitCode::FAILURE }
        }
    }
}
