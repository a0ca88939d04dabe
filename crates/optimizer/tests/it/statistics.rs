//! The paper's settings over 30 seeds: what RCPSO, basic PSO and ACS reach.

use rayon::prelude::*;

use crate::corridor::{Corridor, EXACT_OPTIMUM, GRID_OPTIMUM};
use rcpso_optimizer::{AcsConfig, Inertia, PsoConfig, RandomFactors, acs, pso};

/// Seeds 0..30.
pub const SEEDS: u64 = 30;
/// The published RCPSO length, as the abstract rounds it.
const PUBLISHED_RCPSO: f64 = rcpso_reference::published::RCPSO_ABSTRACT;

/// Median, min and max of a sample.
#[derive(Debug, Clone, Copy)]
pub struct Summary {
    pub median: f64,
    pub min: f64,
    pub max: f64,
}

impl Summary {
    pub fn of(mut xs: Vec<f64>) -> Self {
        assert!(!xs.is_empty());
        xs.sort_by(f64::total_cmp);
        let n = xs.len();
        let median = if n % 2 == 1 {
            xs[n / 2]
        } else {
            0.5 * (xs[n / 2 - 1] + xs[n / 2])
        };
        Summary {
            median,
            min: xs[0],
            max: xs[n - 1],
        }
    }
}

/// Best length of each of the 30 seeds (in parallel; the results do not depend on it).
pub fn pso_bests(corridor: &Corridor, config: &PsoConfig) -> Vec<f64> {
    (0..SEEDS)
        .into_par_iter()
        .map(|seed| {
            pso(corridor, config, seed, &mut ())
                .map(|o| o.best_cost)
                .unwrap_or_else(|e| panic!("seed {seed}: {e}"))
        })
        .collect()
}

/// Best length of each of the 30 seeds.
pub fn acs_bests(corridor: &Corridor, config: &AcsConfig) -> Vec<f64> {
    (0..SEEDS)
        .into_par_iter()
        .map(|seed| {
            acs(corridor, config, seed, &mut ())
                .map(|o| o.best_cost)
                .unwrap_or_else(|e| panic!("seed {seed}: {e}"))
        })
        .collect()
}

fn assert_rcpso_reaches_optimum(inertia: Inertia) {
    let corridor = Corridor::paper();
    let config = PsoConfig {
        inertia,
        ..PsoConfig::rcpso()
    };
    let s = Summary::of(pso_bests(&corridor, &config));
    assert!(
        s.median <= PUBLISHED_RCPSO,
        "{inertia:?}: median {} above the published {PUBLISHED_RCPSO}",
        s.median
    );
    assert!(
        (s.median - EXACT_OPTIMUM).abs() <= 0.01,
        "{inertia:?}: median {} not within 0.01 of {EXACT_OPTIMUM}",
        s.median
    );
    // No run can beat the exact optimum (it is rounded to 4 decimals).
    assert!(s.min >= EXACT_OPTIMUM - 1e-4, "{s:?}");
}

#[test]
fn rcpso_constant_median_beats_published_439_25_and_is_exact_optimum() {
    assert_rcpso_reaches_optimum(Inertia::default());
}

#[test]
fn rcpso_linear_median_is_exact_optimum() {
    assert_rcpso_reaches_optimum(Inertia::linear());
}

#[test]
fn rcpso_exponential_median_is_exact_optimum() {
    assert_rcpso_reaches_optimum(Inertia::exponential());
}

#[test]
fn rcpso_with_factors_per_coordinate_also_reaches_439_0011() {
    let corridor = Corridor::paper();
    let config = PsoConfig {
        random_factors: RandomFactors::PerCoordinate,
        ..PsoConfig::rcpso()
    };
    let s = Summary::of(pso_bests(&corridor, &config));
    assert!((s.median - EXACT_OPTIMUM).abs() <= 0.01, "{s:?}");
    assert!(s.min >= EXACT_OPTIMUM - 1e-4, "{s:?}");
    let basic = PsoConfig {
        random_factors: RandomFactors::PerCoordinate,
        ..PsoConfig::basic()
    };
    let b = Summary::of(pso_bests(&corridor, &basic));
    assert!(b.median > s.median + 1.0, "basic {b:?} vs RCPSO {s:?}");
}

#[test]
fn basic_pso_median_is_worse_than_rcpso() {
    let corridor = Corridor::paper();
    let basic = Summary::of(pso_bests(&corridor, &PsoConfig::basic()));
    let rcpso = Summary::of(pso_bests(&corridor, &PsoConfig::rcpso()));
    assert!(
        basic.median > rcpso.median,
        "basic {basic:?} vs RCPSO {rcpso:?}"
    );
    // Premature convergence, like the paper's 460.18: clearly above the optimum.
    assert!(basic.median > EXACT_OPTIMUM + 1.0, "{basic:?}");
    // Still an optimization: better than the Dijkstra path (all p = 0.5).
    assert!(
        basic.max < rcpso_reference::reconstructed::DIJKSTRA_LENGTH,
        "{basic:?}"
    );
}

#[test]
fn acs_best_of_run_is_grid_optimum_440_233_in_90_percent_of_seeds() {
    let corridor = Corridor::paper();
    let bests = acs_bests(&corridor, &AcsConfig::default());
    let hits = bests
        .iter()
        .filter(|b| (**b - GRID_OPTIMUM).abs() <= 1e-3)
        .count();
    assert!(hits * 10 >= 9 * bests.len(), "{hits}/30 hits: {bests:?}");
    // Nothing on the grid is shorter than its optimum.
    assert!(bests.iter().all(|b| *b >= GRID_OPTIMUM - 1e-4), "{bests:?}");
}
