//! Bad configurations and problems are typed errors, never panics.

use crate::corridor::Corridor;
use rcpso_optimizer::{
    AcsConfig, Crossover, CrossoverOperator, CrossoverPartner, FnProblem, Inertia, LegProblem,
    OptimizerError, Problem, PsoConfig, acs, pso,
};

/// A problem with arbitrary bounds, to feed bad ones to the solvers directly.
struct Bounds(Vec<(f64, f64)>);

impl Problem for Bounds {
    fn dimension(&self) -> usize {
        self.0.len()
    }
    fn lower_bound(&self, j: usize) -> f64 {
        self.0[j].0
    }
    fn upper_bound(&self, j: usize) -> f64 {
        self.0[j].1
    }
    fn cost(&self, x: &[f64]) -> f64 {
        x.iter().map(|v| v * v).sum()
    }
}

impl LegProblem for Bounds {
    fn leg_cost(&self, _: usize, from: Option<f64>, to: Option<f64>) -> f64 {
        (from.unwrap_or(0.0) - to.unwrap_or(0.0)).abs()
    }
}

#[test]
fn bad_pso_configurations() {
    let p = Corridor::paper();
    let cases: Vec<(PsoConfig, &str)> = vec![
        (
            PsoConfig {
                particles: 0,
                ..PsoConfig::rcpso()
            },
            "particles",
        ),
        (
            PsoConfig {
                iterations: 0,
                ..PsoConfig::rcpso()
            },
            "iterations",
        ),
        (
            PsoConfig {
                c1: f64::NAN,
                ..PsoConfig::rcpso()
            },
            "c1",
        ),
        (
            PsoConfig {
                c2: -1.0,
                ..PsoConfig::rcpso()
            },
            "c2",
        ),
        (
            PsoConfig {
                inertia: Inertia::Constant { w: f64::INFINITY },
                ..PsoConfig::rcpso()
            },
            "w",
        ),
        (
            PsoConfig {
                inertia: Inertia::Exponential {
                    w_min: 0.0,
                    w_max: 0.9,
                },
                ..PsoConfig::rcpso()
            },
            "w_min",
        ),
        (
            PsoConfig {
                velocity_limit: Some(0.0),
                ..PsoConfig::rcpso()
            },
            "velocity_limit",
        ),
        (
            PsoConfig {
                velocity_limit: Some(f64::NAN),
                ..PsoConfig::rcpso()
            },
            "velocity_limit",
        ),
        (
            PsoConfig {
                crossover: Some(Crossover {
                    operator: CrossoverOperator::Blend { alpha: -0.5 },
                    partner: CrossoverPartner::GlobalBest,
                }),
                ..PsoConfig::rcpso()
            },
            "alpha",
        ),
    ];
    for (config, name) in cases {
        let err = pso(&p, &config, 0, &mut ()).err();
        let named = match &err {
            Some(OptimizerError::ZeroCount { name: n })
            | Some(OptimizerError::InvalidParameter { name: n, .. }) => *n,
            other => panic!("{name}: unexpected {other:?}"),
        };
        assert_eq!(named, name);
        // Every error has a message.
        assert!(!err.map(|e| e.to_string()).unwrap_or_default().is_empty());
    }
}

#[test]
fn bad_acs_configurations() {
    let p = Corridor::paper();
    let d = AcsConfig::default();
    let cases = [
        AcsConfig { ants: 0, ..d },
        AcsConfig { iterations: 0, ..d },
        AcsConfig { points: 1, ..d },
        AcsConfig { q0: 1.5, ..d },
        AcsConfig {
            alpha: f64::NAN,
            ..d
        },
        AcsConfig { rho: -0.1, ..d },
        AcsConfig {
            beta: f64::INFINITY,
            ..d
        },
        AcsConfig {
            tau0: Some(0.0),
            ..d
        },
        AcsConfig {
            min_leg_fraction: f64::NAN,
            ..d
        },
    ];
    for config in cases {
        assert!(acs(&p, &config, 0, &mut ()).is_err(), "{config:?}");
    }
    assert_eq!(
        acs(&p, &AcsConfig { points: 1, ..d }, 0, &mut ()).err(),
        Some(OptimizerError::TooFewPoints { points: 1 })
    );
}

#[test]
fn bad_bounds_are_rejected_by_every_solver() {
    let bad = [
        (Bounds(vec![]), None),
        (Bounds(vec![(0.0, 1.0), (2.0, 1.0)]), Some(1)),
        (Bounds(vec![(f64::NAN, 1.0)]), Some(0)),
        (Bounds(vec![(0.0, 1.0), (0.0, f64::NAN)]), Some(1)),
        (Bounds(vec![(f64::NEG_INFINITY, 1.0)]), Some(0)),
    ];
    for (problem, coordinate) in &bad {
        for err in [
            pso(problem, &PsoConfig::rcpso(), 0, &mut ()).err(),
            pso(problem, &PsoConfig::basic(), 0, &mut ()).err(),
            acs(problem, &AcsConfig::default(), 0, &mut ()).err(),
        ] {
            match (err, coordinate) {
                (Some(OptimizerError::ZeroDimension), None) => {}
                (Some(OptimizerError::InvalidBounds { coordinate: c, .. }), Some(k)) => {
                    assert_eq!(c, *k)
                }
                (other, _) => panic!("unexpected {other:?}"),
            }
        }
    }
}

#[test]
fn degenerate_but_valid_inputs_run() {
    // A coordinate with lower == upper, one particle, one ant, NaN costs: no panic.
    let flat = Bounds(vec![(0.5, 0.5), (-1.0, 1.0)]);
    let one = PsoConfig {
        particles: 1,
        iterations: 5,
        ..PsoConfig::rcpso()
    };
    let out = pso(&flat, &one, 0, &mut ()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(out.best_position[0], 0.5);
    let ant = AcsConfig {
        ants: 1,
        iterations: 5,
        points: 2,
        ..AcsConfig::default()
    };
    assert!(acs(&flat, &ant, 0, &mut ()).is_ok());
    let nan = FnProblem::new(vec![0.0; 3], vec![1.0; 3], |_: &[f64]| f64::NAN)
        .unwrap_or_else(|e| panic!("{e}"));
    let out = pso(
        &nan,
        &PsoConfig {
            iterations: 5,
            ..PsoConfig::rcpso()
        },
        0,
        &mut (),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert!(out.best_cost.is_nan());
    // NaN is worse than anything: a problem that is NaN on half the box still optimizes.
    let half = FnProblem::new(vec![0.0; 2], vec![1.0; 2], |x: &[f64]| {
        if x[0] > 0.5 { f64::NAN } else { x[0] + x[1] }
    })
    .unwrap_or_else(|e| panic!("{e}"));
    let out = pso(&half, &PsoConfig::rcpso(), 0, &mut ()).unwrap_or_else(|e| panic!("{e}"));
    assert!(out.best_cost < 1e-6, "{out:?}");
}
