//! Scenarios, records and figures for planning runs and for reproducing the RCPSO
//! paper's experiments.
//!
//! - [`plan`]: one planning run (Dijkstra corridor or the global one, then an optimizer)
//!   and its [`plan::PlanRecord`];
//! - [`problem`]: a corridor as an optimizer problem;
//! - [`figure`]: maps with their links and paths as SVG text (the paper's Figs. 1, 2, 4);
//! - [`scenario`]: a corridor, an algorithm, settings and seeds, run in parallel with
//!   rayon (bit-identical to sequential runs);
//! - [`record`]: per-seed records, statistics over seeds and per-iteration curves;
//! - [`reproduce`]: the paper's experiments (Tables I and II, Figs. 5–8) with the
//!   published numbers;
//! - [`report`]: a reproduction as files (`REPORT.md`, CSV, JSON, SVG) and the
//!   comparison behind `cargo xtask reproduce --check`;
//! - [`chart`]: line charts with plotters' SVG backend (Figs. 5–8);
//! - [`study`]: beyond the paper, RCPSO against the exact optimum on the Dijkstra
//!   corridors of random maps, by corridor size.
//!
//! Nothing here writes files or prints: the command line and `cargo xtask` do.
//!
//! # The crates together
//! ```
//! use rcpso_experiments::problem::CorridorProblem;
//! use rcpso_geometry::{Map, maklink, map::MapOptions};
//! use rcpso_graph::{dijkstra_path, exact_corridor, global_shortest_path};
//! use rcpso_optimizer::{PsoConfig, pso};
//!
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../maps/paper.toml");
//! let text = std::fs::read_to_string(path)?;
//! let map = Map::from_toml_str(&text, "maps/paper.toml", &MapOptions::default())?.map;
//! let decomposition = maklink::maklink(&map)?;
//! assert_eq!(decomposition.links.len(), 25);
//!
//! let dijkstra = dijkstra_path(&decomposition, map.start(), map.goal())?;
//! assert!((dijkstra.length - 507.6919).abs() < 1e-4);
//! let exact = exact_corridor(&dijkstra.corridor)?;
//! assert!((exact.length - 439.0011).abs() < 1e-4);
//! let global = global_shortest_path(&decomposition, map.start(), map.goal())?;
//! assert!((global.length - 437.7698).abs() < 1e-4);
//!
//! let problem = CorridorProblem::new(&dijkstra.corridor);
//! let rcpso = pso(&problem, &PsoConfig::rcpso(), 0, &mut ())?;
//! assert!(rcpso.best_cost - exact.length < 1e-3);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![cfg_attr(
    not(test),
    warn(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod chart;
pub mod error;
pub mod figure;
pub mod plan;
pub mod problem;
pub mod record;
pub mod report;
pub mod reproduce;
pub mod scenario;
pub mod study;

pub use error::ExperimentError;
