//! Criterion benches for scene building.
#![allow(missing_docs)] // criterion_group! generates undocumented items

use criterion::{Criterion, criterion_group, criterion_main};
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
    }
    let doc = SceneDoc::load("gimbal-lock-ypr").unwrap();
    c.bench_function("build gimbal frame", |b| b.iter(|| scene::build(black_box(&doc), 2.0).layers.len()));
}

criterion_group!(benches, hopf);
criterion_main!(benches);
