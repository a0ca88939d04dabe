//! Scenarios, records and figures for reproducing the RCPSO paper's experiments.
//!
//! The experiments issue fills in scenarios and records; [`figure`] draws maps with their
//! MAKLINK links and paths as SVG text (the paper's Figs. 1, 2 and 4), for the command
//! line and `cargo xtask reproduce` to write.

pub mod figure;
