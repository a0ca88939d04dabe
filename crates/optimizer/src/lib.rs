//! Particle swarm optimization (generic PSO, RCPSO, basic PSO) and an Ant Colony System
//! baseline, over box-bounded problems.
#![cfg_attr(
    not(test),
    warn(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod acs;
pub mod error;
pub mod executor;
pub mod inertia;
pub mod observer;
pub mod problem;
pub mod pso;

pub use acs::{Acs, AcsConfig, Pheromone, acs};
pub use error::OptimizerError;
pub use executor::{Outcome, Solver, Step, run};
pub use inertia::Inertia;
pub use observer::{Iteration, Observer, Trace};
pub use problem::{FnProblem, LegProblem, Problem};
pub use pso::{
    Boundary, Crossover, CrossoverOperator, CrossoverPartner, ParticleSwarm, PsoConfig, pso,
};
