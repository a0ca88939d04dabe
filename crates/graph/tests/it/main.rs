//! Integration tests of rcpso-graph (one test binary for the crate).

mod paper;
