//! MAKLINK decomposition speed on random maps (10, 100, 1,000 obstacles) and on a single
//! obstacle with 20,000 vertices.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use rcpso_benches::{random_map, star};
use rcpso_geometry::{Bounds, Point, maklink};

fn bench_maklink(c: &mut Criterion) {
    let mut group = c.benchmark_group("maklink");
    group.sample_size(20);
    for n in [10, 100, 1000] {
        let map = random_map(n);
        let vertices: usize = map.obstacles().iter().map(|o| o.polygon.len()).sum();
        group.throughput(Throughput::Elements(vertices as u64));
        group.bench_with_input(BenchmarkId::new("random", n), &map, |b, map| {
            b.iter(|| maklink::maklink(black_box(map)).expect("decomposes"))
        });
    }
    let bounds = Bounds {
        min: Point::new(0.0, 0.0),
        max: Point::new(1000.0, 1000.0),
    };
    group.sample_size(10);
    for spread in [5.0, 50.0] {
        let obstacle = [star(20_000, spread)];
        group.bench_with_input(
            BenchmarkId::new("star-20000", spread),
            &obstacle,
            |b, obstacle| {
                b.iter(|| {
                    maklink::decompose(&bounds, black_box(obstacle), &[]).expect("decomposes")
                })
            },
        );
    }
    group.finish();
}

criterion_group!(benches, bench_maklink);
criterion_main!(benches);
