//! Criterion benches for scene building.
#![allow(missing_docs)] // criterion_group! generates undocumented items

use criterion::{Criterion, criterion_group};
use std::hint::black_box;
use versor::scene::{self, SceneDoc};

fn hopf(c: &mut Criterion) {
    for count in [1_000u32, 10_000, 100_000] {
        let mut doc = SceneDoc::load("hopf").unwrap();
        doc.set("hopf.pattern=random").unwrap();
        doc.set(&format!("hopf.count={count}")).unwrap();
        doc.set("hopf.spin_deg_per_s=30").unwrap();
        c.bench_function(&format!("build hopf random {count} fibers"), |b| {
            b.iter(|| scene::build(black_box(&doc), black_box(1.25)).circle_count())
        });
        // what the window does on each frame of the spin: the base points kept
        let bases = scene::HopfBases::new(&doc.hopf);
        c.bench_function(&format!("build hopf random {count} fibers from kept base points"), |b| {
            b.iter(|| scene::build_reusing(black_box(&doc), black_box(1.25), Some(&bases)).circle_count())
        });
    }
    let doc = SceneDoc::load("gimbal-lock-ypr").unwrap();
    c.bench_function("build gimbal frame", |b| b.iter(|| scene::build(black_box(&doc), 2.0).layers.len()));
}

/// The CPU half of a window frame: the records of every circle and sphere, their
/// level of detail and order, uploaded (`Renderer::prepare`). It bounds the frame
/// rate on any GPU. Needs an adapter (lavapipe will do); skipped without one.
fn prepare(c: &mut Criterion) {
    use versor::render::{Camera, Gpu, Renderer, offscreen};
    let Ok(gpu) = Gpu::new(false) else {
        eprintln!("prepare benches skipped: no graphics adapter");
        return;
    };
    let r = Renderer::new(&gpu.device, offscreen::FORMAT, offscreen::SAMPLES);
    for count in [1_000u32, 10_000, 100_000] {
        let mut doc = SceneDoc::load("hopf").unwrap();
        doc.set("hopf.pattern=random").unwrap();
        doc.set(&format!("hopf.count={count}")).unwrap();
        let s = scene::build(&doc, 0.0);
        let cam = Camera::for_view(&s.views[0]);
        c.bench_function(&format!("prepare hopf random {count} fibers 1920x1080"), |b| {
            b.iter(|| {
                let n = r.prepare(&gpu.device, black_box(&s), &cam, 1920, 1080).circle_count;
                // a submission, as every window frame makes: the uploads wait in the
                // queue for one (without it the 100k bench grew to 24 GB and was
                // killed), and the dropped frames' buffers are freed after it
                gpu.queue.submit([]);
                let _ = gpu.device.poll(wgpu::PollType::Poll);
                n
            })
        });
    }
}

/// Placing a frame's labels, as the window does on every frame: Euler vs slerp, whose
/// path and angle labels slide to where the fewest drawn lines run under them.
fn labels(c: &mut Criterion) {
    use versor::render::{Camera, Layout, labels};
    for name in ["euler-vs-slerp", "gimbal-lock-ypr"] {
        let s = scene::build(&SceneDoc::load(name).unwrap(), 2.0);
        let layout = Layout::new(&s.views, 1280, 720);
        let cam = Camera::for_view(&s.views[0]);
        let width = |t: &str| 9.0 * t.chars().count() as f32;
        c.bench_function(&format!("place the labels of {name} 1280x720"), |b| {
            b.iter(|| labels::placed(black_box(&s), &cam, &layout, width, 20.7, &[], None).len())
        });
    }
}

criterion_group!(benches, hopf, prepare, labels);

// criterion_main!, with the allocator set as the `versor` binary sets it first
fn main() {
    versor::process::keep_freed_memory();
    benches();
    Criterion::default().configure_from_args().final_summary();
}
