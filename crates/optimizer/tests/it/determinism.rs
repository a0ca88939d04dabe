//! Same seed, same bits; parallel runs equal sequential runs; reused solvers equal fresh ones.

use rayon::prelude::*;

use crate::corridor::Corridor;
use rcpso_optimizer::{
    Acs, AcsConfig, Inertia, Outcome, ParticleSwarm, PsoConfig, RandomFactors, Trace, acs, pso, run,
};

/// Every float of an outcome and its trace, as bits.
fn fingerprint(outcome: &Outcome, trace: &Trace) -> Vec<u64> {
    let mut bits: Vec<u64> = outcome.best_position.iter().map(|x| x.to_bits()).collect();
    bits.extend([
        outcome.best_cost.to_bits(),
        outcome.e.to_bits(),
        outcome.d.to_bits(),
        outcome.evaluations,
    ]);
    for series in [&trace.best, &trace.mean, &trace.std, &trace.e, &trace.d] {
        bits.extend(series.iter().map(|x| x.to_bits()));
    }
    bits.extend(&trace.evaluations);
    bits
}

#[derive(Clone, Copy, Debug)]
enum Algo {
    Pso(PsoConfig),
    Acs(AcsConfig),
}

fn algorithms() -> Vec<Algo> {
    let mut short = PsoConfig::rcpso();
    short.iterations = 40;
    let mut basic = PsoConfig::basic();
    basic.iterations = 40;
    let linear = PsoConfig {
        inertia: Inertia::linear(),
        velocity_limit: Some(0.2),
        ..short
    };
    let per_coordinate = PsoConfig {
        random_factors: RandomFactors::PerCoordinate,
        ..short
    };
    let colony = AcsConfig {
        iterations: 40,
        ..AcsConfig::default()
    };
    vec![
        Algo::Pso(short),
        Algo::Pso(basic),
        Algo::Pso(linear),
        Algo::Pso(per_coordinate),
        Algo::Acs(colony),
    ]
}

fn fingerprint_of(algo: Algo, seed: u64) -> Vec<u64> {
    let corridor = Corridor::paper();
    let mut trace = Trace::default();
    let outcome = match algo {
        Algo::Pso(c) => pso(&corridor, &c, seed, &mut trace),
        Algo::Acs(c) => acs(&corridor, &c, seed, &mut trace),
    }
    .unwrap_or_else(|e| panic!("{e}"));
    fingerprint(&outcome, &trace)
}

#[test]
fn same_seed_gives_bit_identical_runs() {
    for algo in algorithms() {
        for seed in [0, 1, u64::MAX] {
            assert_eq!(
                fingerprint_of(algo, seed),
                fingerprint_of(algo, seed),
                "{algo:?}"
            );
        }
    }
}

#[test]
fn different_seeds_give_different_runs() {
    for algo in algorithms() {
        assert_ne!(fingerprint_of(algo, 1), fingerprint_of(algo, 2), "{algo:?}");
    }
}

#[test]
fn parallel_many_seed_runs_equal_sequential_ones() {
    for algo in algorithms() {
        let sequential: Vec<_> = (0..16).map(|s| fingerprint_of(algo, s)).collect();
        let parallel: Vec<_> = (0..16)
            .into_par_iter()
            .map(|s| fingerprint_of(algo, s))
            .collect();
        assert_eq!(sequential, parallel, "{algo:?}");
    }
}

#[test]
fn a_reused_solver_equals_a_fresh_one() {
    let corridor = Corridor::paper();
    let mut config = PsoConfig::rcpso();
    config.iterations = 30;
    let mut swarm = ParticleSwarm::new(config).unwrap_or_else(|e| panic!("{e}"));
    let first = run(&corridor, &mut swarm, 5, &mut ()).unwrap_or_else(|e| panic!("{e}"));
    let _other = run(&corridor, &mut swarm, 6, &mut ()).unwrap_or_else(|e| panic!("{e}"));
    let again = run(&corridor, &mut swarm, 5, &mut ()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(first, again);
    assert_eq!(
        first,
        pso(&corridor, &config, 5, &mut ()).unwrap_or_else(|e| panic!("{e}"))
    );

    let colony_config = AcsConfig {
        iterations: 30,
        ..AcsConfig::default()
    };
    let mut colony = Acs::new(colony_config).unwrap_or_else(|e| panic!("{e}"));
    let first = run(&corridor, &mut colony, 5, &mut ()).unwrap_or_else(|e| panic!("{e}"));
    let _other = run(&corridor, &mut colony, 6, &mut ()).unwrap_or_else(|e| panic!("{e}"));
    let again = run(&corridor, &mut colony, 5, &mut ()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(first, again);
}
