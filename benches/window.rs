//! The window's frame drawn with no display: the app under egui_kittest, on the adapter
//! wgpu picks (a GPU where there is one, else Mesa's lavapipe), panels hidden, S³
//! spinning so that every frame is built and drawn anew, each frame's picture read back
//! as the harness renders it (a window would present it instead). So a GPU machine
//! with no screen can still give the window's frame rate:
//!
//!     cargo bench --bench window                 (1,000, 10,000 and 100,000 fibers)
//!     cargo bench --bench window -- 100000       (those counts only)
#![allow(missing_docs)]

use egui_kittest::Harness;
use std::time::Instant;
use versor::app::{VersorApp, ViewOptions};
use versor::scene::SceneDoc;

/// Frames drawn before the timing starts (pipelines, first uploads) and timed.
const WARM_UP: usize = 5;
const TIMED: usize = 60;

fn main() {
    versor::process::keep_freed_memory();
    // (cargo passes `--bench`; any number is a count of fibers)
    let asked: Vec<u32> = std::env::args().skip(1).filter_map(|a| a.parse().ok()).collect();
    let counts = if asked.is_empty() { vec![1_000, 10_000, 100_000] } else { asked };
    for count in counts {
        let mut doc = SceneDoc::load("hopf").expect("the hopf scene");
        for s in ["hopf.pattern=random", &format!("hopf.count={count}"), "hopf.spin_deg_per_s=30"] {
            doc.set(s).expect("a valid parameter");
        }
        let opts = ViewOptions {
            doc: Some(doc),
            source: "hopf".into(),
            reset_settings: true,
            hide_panels: true,
            ..Default::default()
        };
        let mut h = Harness::builder()
            .with_size(egui::vec2(1280.0, 720.0))
            .wgpu()
            .build_eframe(move |cc| VersorApp::new(cc, opts));
        let frame = |h: &mut Harness<'_, VersorApp>| {
            h.step();
            h.render().expect("the frame renders");
        };
        for _ in 0..WARM_UP {
            frame(&mut h);
        }
        let mut ms: Vec<f64> = (0..TIMED)
            .map(|_| {
                let t = Instant::now();
                frame(&mut h);
                t.elapsed().as_secs_f64() * 1e3
            })
            .collect();
        ms.sort_by(f64::total_cmp);
        let mean = ms.iter().sum::<f64>() / ms.len() as f64;
        let (full, rough, _) = h.state().picture_draws();
        println!(
            "window frame, {count} spinning fibers at 1280x720, panels hidden: median {:.2} ms, mean {mean:.2} ms \
             ({:.1} fps), p95 {:.2} ms; pictures {full} in full, {rough} rough; {}",
            ms[ms.len() / 2],
            1000.0 / mean,
            ms[ms.len() * 95 / 100],
            h.state().adapter()
        );
    }
}
