//! Optimizer benchmarks: one basic PSO, one RCPSO and one ACS run with the paper's
//! settings on the paper's nine-link corridor, the cost of the evaluations alone (the
//! floor), and RCPSO's scaling with the number of links.
//!
//! The corridor is the real one: the Dijkstra corridor of `maps/paper.toml` (the reference
//! doc's nine links, S = (15, 335) to T = (315, 35)), made into an optimizer problem by
//! `rcpso_plan::CorridorProblem`, exactly what `rcpso plan` optimizes.

// criterion_group! defines an undocumented public function.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use rcpso_benches::paper_corridor;
use rcpso_geometry::Point;
use rcpso_graph::Corridor;
use rcpso_optimizer::{AcsConfig, Problem, PsoConfig, RandomFactors, acs, pso};
use rcpso_plan::CorridorProblem;

fn pt([x, y]: [f64; 2]) -> Point {
    Point::new(x, y)
}

/// A zig-zag corridor of `n` vertical links between (0, 0) and (n + 1, 0).
fn zigzag(n: usize) -> Corridor {
    let links = (0..n)
        .map(|i| {
            let x = (i + 1) as f64;
            let shift = if i % 2 == 0 { 0.5 } else { -0.5 };
            (pt([x, shift - 1.0]), pt([x, shift + 1.0]))
        })
        .collect();
    Corridor::new(pt([0.0, 0.0]), pt([(n + 1) as f64, 0.0]), links)
}

/// The same problem with only the scalar `cost` (the trait's default `cost_columns`).
struct Scalar<'a>(CorridorProblem<'a>);

impl Problem for Scalar<'_> {
    fn dimension(&self) -> usize {
        self.0.dimension()
    }
    fn lower_bound(&self, j: usize) -> f64 {
        self.0.lower_bound(j)
    }
    fn upper_bound(&self, j: usize) -> f64 {
        self.0.upper_bound(j)
    }
    fn cost(&self, p: &[f64]) -> f64 {
        self.0.cost(p)
    }
}

fn paper_runs(c: &mut Criterion) {
    let corridor = paper_corridor();
    let problem = CorridorProblem::new(&corridor);
    let scalar = Scalar(problem);
    let mut g = c.benchmark_group("paper_9_links");
    let basic = PsoConfig::basic();
    let rcpso = PsoConfig::rcpso();
    let mut seed = 0u64;
    g.bench_function("basic_pso", |b| {
        b.iter(|| {
            seed += 1;
            pso(&problem, &basic, black_box(seed), &mut ())
        })
    });
    g.bench_function("rcpso", |b| {
        b.iter(|| {
            seed += 1;
            pso(&problem, &rcpso, black_box(seed), &mut ())
        })
    });
    // r1 and r2 per coordinate, as the Python library draws them.
    for (name, base) in [
        ("basic_pso_per_coordinate", basic),
        ("rcpso_per_coordinate", rcpso),
    ] {
        let config = PsoConfig {
            random_factors: RandomFactors::PerCoordinate,
            ..base
        };
        g.bench_function(name, |b| {
            b.iter(|| {
                seed += 1;
                pso(&problem, &config, black_box(seed), &mut ())
            })
        });
    }
    g.bench_function("basic_pso_scalar_cost", |b| {
        b.iter(|| {
            seed += 1;
            pso(&scalar, &basic, black_box(seed), &mut ())
        })
    });
    g.bench_function("rcpso_scalar_cost", |b| {
        b.iter(|| {
            seed += 1;
            pso(&scalar, &rcpso, black_box(seed), &mut ())
        })
    });
    let acs_config = AcsConfig::default();
    g.bench_function("acs", |b| {
        b.iter(|| {
            seed += 1;
            acs(&problem, &acs_config, black_box(seed), &mut ())
        })
    });
    // The floor: the evaluations of a run and nothing else (60 points per batch).
    let xs: Vec<f64> = (0..60 * 9).map(|i| (i as f64 * 0.618_034) % 1.0).collect();
    let (mut out, mut point) = (vec![0.0; 60], vec![0.0; 9]);
    for (name, batches) in [
        ("evaluations_basic_12060", 201),
        ("evaluations_rcpso_24060", 401),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                for _ in 0..batches {
                    problem.cost_columns(black_box(&xs), &mut out, &mut point);
                }
                black_box(&out);
            })
        });
    }
    g.finish();
}

fn dimension_scaling(c: &mut Criterion) {
    let mut g = c.benchmark_group("rcpso_dimension");
    g.sample_size(20);
    let config = PsoConfig::rcpso();
    for n in [9usize, 25, 50, 100] {
        let corridor = zigzag(n);
        let problem = CorridorProblem::new(&corridor);
        g.bench_with_input(BenchmarkId::from_parameter(n), &problem, |b, p| {
            b.iter(|| pso(p, &config, black_box(1), &mut ()))
        });
    }
    g.finish();
}

criterion_group!(benches, paper_runs, dimension_scaling);
criterion_main!(benches);
