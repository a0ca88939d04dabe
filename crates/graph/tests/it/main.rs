//! Integration tests of rcpso-graph (one test binary for the crate).

mod common;
mod paper;
mod random;
mod star;
