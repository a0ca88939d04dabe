//! MAKLINK decomposition speed on random maps (10, 100, 1,000 obstacles) and on a single
//! obstacle with 20,000 vertices.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use rcpso_geometry::generate::{GenerateOptions, generate};
use rcpso_geometry::map::MapOptions;
use rcpso_geometry::{Bounds, Map, Point, Polygon, maklink};

fn random_map(obstacles: usize) -> Map {
    let options = GenerateOptions {
        obstacles,
        seed: 7,
        size: 36.0 * (obstacles as f64).sqrt().max(10.0),
        concave_share: 0.25,
    };
    let spec = generate(&options).expect("valid generator options");
    Map::from_spec(&spec, "bench", &MapOptions::default())
        .expect("generated maps are valid")
        .map
}

/// A star-shaped obstacle with `n` vertices whose radius wobbles by `spread`.
fn star(n: usize, spread: f64) -> Polygon {
    let ring = (0..n)
        .map(|i| {
            let t = i as f64 / n as f64 * std::f64::consts::TAU;
            // A deterministic wobble: many concave pockets, no randomness needed.
            let r = 400.0 + spread * ((i * 7919 % 1000) as f64 / 1000.0);
            Point::new(500.0 + r * t.cos(), 500.0 + r * t.sin())
        })
        .collect();
    Polygon::new(ring)
}

fn bench_maklink(c: &mut Criterion) {
    let mut group = c.benchmark_group("maklink");
    group.sample_size(20);
    for n in [10, 100, 1000] {
        let map = random_map(n);
        let vertices: usize = map.obstacles.iter().map(|o| o.polygon.len()).sum();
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
