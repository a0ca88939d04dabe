//! Particle swarm optimization (Eq. 1) with the paper's two variants: RCPSO and basic PSO.
//!
//! - [`config`]: the settings ([`PsoConfig`] and its parts) and their checks;
//! - [`swarm`]: the state machine ([`ParticleSwarm`]: `init`, `next_iter`) and the
//!   crossover, moving and evaluation steps of an iteration;
//! - `kernels`: the hot loops over the whole swarm (Eq. 1, the personal-best select,
//!   BLX-α with the global best), compiled for several instruction sets.

pub mod config;
mod kernels;
pub mod swarm;

pub use config::{
    Boundary, Crossover, CrossoverOperator, CrossoverPartner, PsoConfig, RandomFactors,
};
pub use swarm::ParticleSwarm;

/// The SIMD clone the swarm's kernels run on this processor: `"avx512"`, `"avx2"` or
/// `"sse2"` (with the `static-dispatch` feature, the one the build's target features
/// enable). Every clone gives the same bits.
///
/// The first call in a process, this or a swarm's first kernel, detects the
/// processor's features once: CPUID, which traps to the hypervisor in a virtual
/// machine (about 35 µs on the development machine). Calling this before timing a run
/// leaves that one-time cost out of the run.
pub fn simd_clone() -> &'static str {
    kernels::selected_clone()
}

use crate::error::OptimizerError;
use crate::executor::{Outcome, run};
use crate::observer::Observer;
use crate::problem::Problem;

/// Runs a particle swarm ([`PsoConfig::rcpso`], [`PsoConfig::basic`] or any other
/// configuration) on `problem` from `seed`.
///
/// # Errors
/// A bad configuration or problem (see [`PsoConfig::validate`] and [`Problem`]).
///
/// # Complexity
/// `n·(iterations + 1)` evaluations for basic PSO, `n·(2·iterations + 1)` for RCPSO, and
/// `O(n·d·iterations)` other work; allocates only when the run starts and ends.
pub fn pso<P, O>(
    problem: &P,
    config: &PsoConfig,
    seed: u64,
    observer: &mut O,
) -> Result<Outcome, OptimizerError>
where
    P: Problem + ?Sized,
    O: Observer + ?Sized,
{
    let mut swarm = ParticleSwarm::new(*config)?;
    run(problem, &mut swarm, seed, observer)
}
