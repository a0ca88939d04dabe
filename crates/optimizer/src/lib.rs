//! Particle swarm optimization (generic PSO, RCPSO, basic PSO) and an Ant Colony System
//! baseline, over box-bounded problems.
//!
//! Filled by the optimizer issue. This crate knows nothing of geometry.
