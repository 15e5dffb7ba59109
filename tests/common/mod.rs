//! What several test binaries share (each uses its own part of it).
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::{Command, Output};

/// An empty-or-new scratch folder for this test process, `versor-{name}-{pid}` in
/// the system's temporary folder.
pub fn scratch_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("versor-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs the versor binary with `args` to completion, capturing its output.
pub fn versor(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_versor")).args(args).output().unwrap()
}
