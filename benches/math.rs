//! Criterion benches for the hot conversions and the `convert` row pipeline.
#![allow(missing_docs)] // criterion_group! generates undocumented items

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use versor::convert::{Converter, convert_stream};
use versor::math::{euler, quat};

fn rotations(n: usize) -> Vec<glam::DQuat> {
    // A deterministic spread of rotations (no RNG needed for a bench).
    (0..n)
        .map(|i| {
            let t = i as f64 * 0.618_033_988_749_895;
            euler::from_euler("ZYX".parse().unwrap(), [t.sin() * 3.0, (t * 1.3).cos() * 1.5, (t * 0.7).sin() * 3.0])
        })
        .collect()
}

fn conversions(c: &mut Criterion) {
    let qs = rotations(1024);
    let zyx: euler::EulerSequence = "ZYX".parse().unwrap();
    let ms: Vec<_> = qs.iter().map(|q| quat::to_matrix(*q)).collect();
    c.bench_function("quat_to_euler_ZYX x1024", |b| {
        b.iter(|| qs.iter().map(|q| euler::to_euler(zyx, black_box(*q)).angles[0]).sum::<f64>())
    });
    c.bench_function("matrix_to_euler_ZYX x1024", |b| {
        b.iter(|| ms.iter().map(|m| euler::matrix_to_euler(zyx, black_box(*m)).angles[0]).sum::<f64>())
    });
    c.bench_function("euler_to_quat_ZYX x1024", |b| {
        b.iter(|| qs.iter().map(|q| euler::from_euler(zyx, black_box([q.x, q.y, q.z])).w).sum::<f64>())
    });
    c.bench_function("matrix_to_quat x1024", |b| {
        b.iter(|| ms.iter().map(|m| quat::from_matrix(black_box(*m)).w).sum::<f64>())
    });
    c.bench_function("quat_to_rotvec x1024", |b| {
        b.iter(|| qs.iter().map(|q| quat::to_rotvec(black_box(*q)).x).sum::<f64>())
    });
}

fn stream(c: &mut Criterion) {
    let mut csv = String::new();
    for q in rotations(10_000) {
        let m = quat::to_matrix(q).transpose().to_cols_array();
        let row: Vec<String> = m.iter().map(|x| format!("{x}")).collect();
        csv.push_str(&row.join(","));
        csv.push('\n');
    }
    let conv = Converter { from: "matrix".parse().unwrap(), to: "euler:ZYX".parse().unwrap(), degrees: false };
    let mut out = Vec::with_capacity(csv.len());
    c.bench_function("convert_stream matrix->euler:ZYX 10k rows", |b| {
        b.iter(|| {
            out.clear();
            convert_stream(black_box(csv.as_bytes()), &mut out, &conv, None).unwrap().rows
        })
    });
}

criterion_group!(benches, conversions, stream);
criterion_main!(benches);
