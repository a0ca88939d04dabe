//! Loading and validating maps: 1,000 generated obstacles, one 20,000-vertex obstacle
//! (kept as it is) and the same grown by a robot radius (one union through the polygon
//! boolean library).
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use rcpso_benches::star;
use rcpso_geometry::generate::{GenerateOptions, generate};
use rcpso_geometry::map::{MapOptions, MapSpec};
use rcpso_geometry::{Bounds, Map, Point};

fn spec(obstacle: Vec<Point>, robot_radius: f64) -> MapSpec {
    MapSpec {
        name: None,
        start: Point::new(1.0, 1.0),
        goal: Point::new(999.0, 999.0),
        robot_radius,
        bounds: Bounds {
            min: Point::new(0.0, 0.0),
            max: Point::new(1000.0, 1000.0),
        },
        boundary: None,
        obstacles: vec![obstacle],
        pinned_links: vec![],
    }
}

fn bench_load(c: &mut Criterion) {
    let mut group = c.benchmark_group("load");
    group.sample_size(10);
    let generated = generate(&GenerateOptions {
        obstacles: 1000,
        seed: 1,
        ..Default::default()
    })
    .expect("valid generator options");
    group.bench_function("generated-1000", |b| {
        b.iter(|| Map::from_spec(black_box(&generated), "gen", &MapOptions::default()))
    });
    let ring = star(20_000, 50.0).vertices().to_vec();
    for (name, radius) in [("star-20000", 0.0), ("star-20000-grown", 1.0)] {
        let s = spec(ring.clone(), radius);
        group.bench_function(name, |b| {
            b.iter(|| Map::from_spec(black_box(&s), "star", &MapOptions::default()))
        });
    }
    group.finish();
}

criterion_group!(benches, bench_load);
criterion_main!(benches);
