//! Optimizer benchmarks: one basic PSO, one RCPSO and one ACS run with the paper's
//! settings on the paper's nine-link corridor, the cost of the evaluations alone (the
//! floor), and RCPSO's scaling with the number of links.
//!
//! The corridor is defined here with plain endpoints, like the optimizer's own tests, so
//! that these figures measure the optimizer and not the planning crates.

// criterion_group! defines an undocumented public function.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use rcpso_optimizer::{AcsConfig, LegProblem, Problem, PsoConfig, acs, pso};

const START: [f64; 2] = [15.0, 335.0];
const GOAL: [f64; 2] = [315.0, 35.0];
const LINKS: [([f64; 2], [f64; 2]); 9] = [
    ([40.0, 288.0], [238.0, 311.0]),
    ([66.0, 288.0], [238.0, 311.0]),
    ([115.0, 275.0], [238.0, 311.0]),
    ([170.0, 245.0], [212.0, 248.0]),
    ([212.0, 248.0], [170.0, 170.0]),
    ([234.0, 190.0], [170.0, 170.0]),
    ([234.0, 190.0], [210.0, 170.0]),
    ([183.0, 106.0], [234.0, 111.0]),
    ([183.0, 45.0], [296.0, 111.0]),
];

/// Length of S -> from_i + (to_i - from_i) p_i -> ... -> T.
struct Corridor {
    start: [f64; 2],
    goal: [f64; 2],
    from: Vec<[f64; 2]>,
    dir: Vec<[f64; 2]>,
}

/// Points evaluated together by `cost_batch` (the compiler packs their arithmetic into
/// vector instructions).
const LANES: usize = 4;

impl Corridor {
    fn new(start: [f64; 2], goal: [f64; 2], links: &[([f64; 2], [f64; 2])]) -> Self {
        Self {
            start,
            goal,
            from: links.iter().map(|l| l.0).collect(),
            dir: links
                .iter()
                .map(|(f, t)| [t[0] - f[0], t[1] - f[1]])
                .collect(),
        }
    }

    fn paper() -> Self {
        Self::new(START, GOAL, &LINKS)
    }

    /// A zig-zag corridor of `n` vertical links between (0, 0) and (n + 1, 0).
    fn zigzag(n: usize) -> Self {
        let links: Vec<_> = (0..n)
            .map(|i| {
                let x = (i + 1) as f64;
                let shift = if i % 2 == 0 { 0.5 } else { -0.5 };
                ([x, shift - 1.0], [x, shift + 1.0])
            })
            .collect();
        Self::new([0.0, 0.0], [(n + 1) as f64, 0.0], &links)
    }

    fn point(&self, i: usize, p: f64) -> [f64; 2] {
        [
            self.from[i][0] + self.dir[i][0] * p,
            self.from[i][1] + self.dir[i][1] * p,
        ]
    }
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (a[0] - b[0], a[1] - b[1]);
    (dx * dx + dy * dy).sqrt()
}

impl Problem for Corridor {
    fn dimension(&self) -> usize {
        self.from.len()
    }
    fn lower_bound(&self, _: usize) -> f64 {
        0.0
    }
    fn upper_bound(&self, _: usize) -> f64 {
        1.0
    }
    fn cost(&self, p: &[f64]) -> f64 {
        let mut prev = self.start;
        let mut len = 0.0;
        for (i, &pi) in p.iter().enumerate() {
            let q = self.point(i, pi);
            len += dist(prev, q);
            prev = q;
        }
        len + dist(prev, self.goal)
    }
    /// Same sums in the same order as `cost`, `LANES` points at a time.
    fn cost_batch(&self, xs: &[f64], costs: &mut [f64]) {
        let d = self.from.len();
        let mut blocks = xs.chunks_exact(LANES * d).zip(costs.chunks_exact_mut(LANES));
        for (block, out) in &mut blocks {
            let mut px = [self.start[0]; LANES];
            let mut py = [self.start[1]; LANES];
            let mut len = [0.0; LANES];
            for (j, (f, dv)) in self.from.iter().zip(&self.dir).enumerate() {
                for l in 0..LANES {
                    let p = block[l * d + j];
                    let (qx, qy) = (f[0] + dv[0] * p, f[1] + dv[1] * p);
                    let (dx, dy) = (px[l] - qx, py[l] - qy);
                    len[l] += (dx * dx + dy * dy).sqrt();
                    px[l] = qx;
                    py[l] = qy;
                }
            }
            for l in 0..LANES {
                let (dx, dy) = (px[l] - self.goal[0], py[l] - self.goal[1]);
                out[l] = len[l] + (dx * dx + dy * dy).sqrt();
            }
        }
        let done = costs.len() / LANES * LANES;
        for (x, c) in xs[done * d..].chunks_exact(d).zip(&mut costs[done..]) {
            *c = self.cost(x);
        }
    }
}

impl LegProblem for Corridor {
    fn leg_cost(&self, leg: usize, from: Option<f64>, to: Option<f64>) -> f64 {
        let a = from.map_or(self.start, |p| self.point(leg - 1, p));
        let b = to.map_or(self.goal, |p| self.point(leg, p));
        dist(a, b)
    }
}

/// The same corridor with only the scalar `cost` (the default `cost_batch`).
struct Scalar(Corridor);

impl Problem for Scalar {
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
    let corridor = Corridor::paper();
    let scalar = Scalar(Corridor::paper());
    let mut g = c.benchmark_group("paper_9_links");
    let basic = PsoConfig::basic();
    let rcpso = PsoConfig::rcpso();
    let mut seed = 0u64;
    g.bench_function("basic_pso", |b| {
        b.iter(|| {
            seed += 1;
            pso(&corridor, &basic, black_box(seed), &mut ())
        })
    });
    g.bench_function("rcpso", |b| {
        b.iter(|| {
            seed += 1;
            pso(&corridor, &rcpso, black_box(seed), &mut ())
        })
    });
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
            acs(&corridor, &acs_config, black_box(seed), &mut ())
        })
    });
    // The floor: the evaluations of a run and nothing else (60 points per batch).
    let xs: Vec<f64> = (0..60 * 9).map(|i| (i as f64 * 0.618_034) % 1.0).collect();
    let mut out = vec![0.0; 60];
    for (name, batches) in [("evaluations_basic_12060", 201), ("evaluations_rcpso_24060", 401)] {
        g.bench_function(name, |b| {
            b.iter(|| {
                for _ in 0..batches {
                    corridor.cost_batch(black_box(&xs), &mut out);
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
        let corridor = Corridor::zigzag(n);
        g.bench_with_input(BenchmarkId::from_parameter(n), &corridor, |b, p| {
            b.iter(|| pso(p, &config, black_box(1), &mut ()))
        });
    }
    g.finish();
}

criterion_group!(benches, paper_runs, dimension_scaling);
criterion_main!(benches);
