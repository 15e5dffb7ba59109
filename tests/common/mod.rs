//! What several test binaries share (each uses its own part of it).
#![allow(dead_code)]

use glam::DVec3;
use std::path::PathBuf;
use std::process::{Command, Output};

/// A scratch folder for this test process, `versor-{name}-{pid}` in the build
/// folder's scratch space (Cargo's `CARGO_TARGET_TMPDIR`, which `cargo clean`
/// empties), made if new: not in the system's temporary folder, where every run's
/// pictures and settings were left behind.
pub fn scratch_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("versor-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A lecture of two slides in `dir/lecture`, copies of two presets' files: a still
/// one (`01-link.toml`, the Hopf link) and one that moves (`02-lock.toml`, the
/// gimbal lock). Returns the folder.
pub fn two_slides(dir: &std::path::Path) -> PathBuf {
    let slides = dir.join("lecture");
    std::fs::create_dir_all(&slides).unwrap();
    std::fs::copy("assets/hopf-link.toml", slides.join("01-link.toml")).unwrap();
    std::fs::copy("assets/gimbal-lock-ypr.toml", slides.join("02-lock.toml")).unwrap();
    slides
}

/// The names of the files in `dir`, sorted.
pub fn file_names(dir: &std::path::Path) -> Vec<String> {
    let mut names: Vec<String> =
        std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
    names.sort();
    names
}

/// Runs the versor binary with `args` to completion, capturing its output.
pub fn versor(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_versor")).args(args).output().unwrap()
}

/// The Gauss linking integral (1/4π) ∮∮ (da × db)·(a − b) / |a − b|³ of two closed
/// polygons (each point joined to the next and the last to the first; a repeated
/// closing point adds nothing), by the midpoint rule: the independent reference for
/// the linking number.
pub fn gauss_linking_integral(a: &[DVec3], b: &[DVec3]) -> f64 {
    let mut sum = 0.0;
    for i in 0..a.len() {
        let (a0, a1) = (a[i], a[(i + 1) % a.len()]);
        for j in 0..b.len() {
            let (b0, b1) = (b[j], b[(j + 1) % b.len()]);
            let (da, db) = (a1 - a0, b1 - b0);
            let rr = (a0 + a1) * 0.5 - (b0 + b1) * 0.5;
            sum += da.cross(db).dot(rr) / rr.length().powi(3);
        }
    }
    sum / (4.0 * std::f64::consts::PI)
}
