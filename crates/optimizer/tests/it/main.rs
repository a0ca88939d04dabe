//! Integration tests of rcpso-optimizer (one test binary for the crate).

mod corridor;
mod published;
mod report;
mod statistics;
