//! Integration tests of rcpso-graph (one test binary for the crate).

mod budget;
mod cells;
mod common;
mod grid_peer;
mod mesh_peer;
mod paper;
mod peer;
mod random;
mod reference;
mod star;
