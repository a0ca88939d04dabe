//! No allocation inside the iteration loop: solvers size their buffers in `init`.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::corridor::Corridor;
use rcpso_optimizer::{
    Acs, AcsConfig, Inertia, ParticleSwarm, PsoConfig, RandomFactors, Solver, Trace, run,
};

/// The allocations of `iterations` calls of `next_iter` after `init`.
fn allocations_of_iterations<S: Solver<Corridor>>(solver: &mut S, seed: u64) -> u64 {
    let corridor = Corridor::paper();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    solver
        .init(&corridor, &mut rng)
        .unwrap_or_else(|e| panic!("{e}"));
    let iterations = solver.iterations();
    allocation_counter::measure(|| {
        for t in 1..=iterations {
            solver.next_iter(&corridor, t, &mut rng);
        }
    })
    .count_total
}

#[test]
fn iterations_allocate_nothing() {
    let swarms = [
        PsoConfig::rcpso(),
        PsoConfig::basic(),
        PsoConfig {
            random_factors: RandomFactors::PerCoordinate,
            velocity_limit: Some(0.1),
            inertia: Inertia::exponential(),
            ..PsoConfig::rcpso()
        },
    ];
    for config in swarms {
        let mut swarm = ParticleSwarm::new(config).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(allocations_of_iterations(&mut swarm, 3), 0, "{config:?}");
    }
    let mut colony = Acs::new(AcsConfig::default()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(allocations_of_iterations(&mut colony, 3), 0);
}

#[test]
fn a_reused_swarm_runs_with_one_allocation_for_the_answer() {
    let corridor = Corridor::paper();
    let mut swarm = ParticleSwarm::new(PsoConfig::rcpso()).unwrap_or_else(|e| panic!("{e}"));
    let mut trace = Trace::with_capacity(200);
    run(&corridor, &mut swarm, 1, &mut ()).unwrap_or_else(|e| panic!("{e}"));
    let info = allocation_counter::measure(|| {
        run(&corridor, &mut swarm, 2, &mut trace).unwrap_or_else(|e| panic!("{e}"));
    });
    // The outcome's best position; the trace was sized beforehand.
    assert_eq!(info.count_total, 1);
}
