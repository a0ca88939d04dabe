//! Network graph over MAKLINK free links, Dijkstra corridors, and exact shortest paths.
//!
//! - [`network`]: the paper's network graph (a node per free-link midpoint, plus start
//!   and goal) and its Dijkstra path, the sub-optimal path whose links make the
//!   optimizers' [`Corridor`].
//! - [`exact`]: the exact optimum of a corridor (the funnel algorithm), the yardstick
//!   for every optimizer.
//! - [`global`]: the shortest collision-free path over all corridors (A* over the
//!   reduced visibility graph, visibility found by expanding view cones through the
//!   convex cells), with the corridor of links it crosses.
//!
//! Nothing here prints or touches files; every failure is a typed error.
#![cfg_attr(
    not(test),
    warn(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod corridor;
pub mod error;
pub mod exact;
pub mod global;
mod mesh;
pub mod network;
mod visibility;

pub use corridor::Corridor;
pub use error::{CorridorError, DecompositionError, PlanError};
pub use exact::{CorridorOptimum, exact_corridor};
pub use global::{GlobalPath, global_shortest_path};
pub use network::{NetworkGraph, NetworkNode, NetworkPath, dijkstra_path, network_shortest_path};
