//! Integration tests of rcpso-optimizer (one test binary for the crate).

mod allocations;
mod corridor;
mod determinism;
mod errors;
mod observers;
mod properties;
mod published;
mod statistics;
