//! Tracing blocked grid cells into polygons: a random 1024 × 1024 grid, 35 % blocked
//! (the size of a SLAM occupancy grid or a large Moving AI map).
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rcpso_formats::Grid;

fn bench_trace(c: &mut Criterion) {
    let mut group = c.benchmark_group("trace");
    group.sample_size(10);
    let side = 1024;
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let cells = (0..side * side).map(|_| rng.random_bool(0.35)).collect();
    let grid = Grid::new(side, side, cells).expect("a valid grid");
    group.throughput(Throughput::Elements((side * side) as u64));
    group.bench_function("random-1024-35pc", |b| {
        b.iter(|| black_box(&grid).trace().expect("traces"))
    });
    group.finish();
}

criterion_group!(benches, bench_trace);
criterion_main!(benches);
