//! What a planning run found, as records ready to print as JSON.

use rcpso_geometry::Point;
use rcpso_graph::Corridor;
use rcpso_optimizer::{AcsConfig, PsoConfig};
use serde::{Deserialize, Serialize};

use crate::settings::{Algorithm, CorridorChoice};

/// A link of a corridor, as `from -> to`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LinkRecord {
    /// Where p = 0.
    pub from: Point,
    /// Where p = 1.
    pub to: Point,
}

/// A path with the links it crosses.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PathRecord {
    /// Its length.
    pub length: f64,
    /// The corridor's links, in path order.
    pub links: Vec<LinkRecord>,
    /// The path, from start to goal.
    pub points: Vec<Point>,
}

impl PathRecord {
    pub(crate) fn new(length: f64, corridor: &Corridor, points: Vec<Point>) -> Self {
        PathRecord {
            length,
            links: corridor
                .links
                .iter()
                .map(|&(from, to)| LinkRecord { from, to })
                .collect(),
            points,
        }
    }
}

/// The optimizer's answer.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ResultRecord {
    /// The path length at `p`.
    pub length: f64,
    /// The parameter on each link of the corridor.
    pub p: Vec<f64>,
    /// The path, from start to goal.
    pub points: Vec<Point>,
    /// Cost evaluations (0 for the exact optimum).
    pub evaluations: u64,
    /// Wall-clock time of the optimizer alone, in milliseconds.
    pub elapsed_ms: f64,
}

/// The paper's E and D (Eq. 6 and 7) after each iteration.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Statistics {
    /// Running mean of the per-iteration best length.
    #[serde(rename = "E")]
    pub e: Vec<f64>,
    /// Running standard deviation of the per-iteration best length.
    #[serde(rename = "D")]
    pub d: Vec<f64>,
}

/// Everything a planning run found.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlanRecord {
    /// The map's name.
    pub map: Option<String>,
    /// The Dijkstra path through link midpoints, and its corridor.
    pub dijkstra: PathRecord,
    /// The corridor optimized.
    pub corridor: CorridorChoice,
    /// The optimizer.
    pub optimizer: Algorithm,
    /// The seed (unused by the exact optimizer).
    pub seed: u64,
    /// The swarm's complete settings, for RCPSO and basic PSO.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pso: Option<PsoConfig>,
    /// The colony's complete settings, for ACS.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub acs: Option<AcsConfig>,
    /// The exact optimum of the corridor optimized, the yardstick for `result`.
    pub corridor_optimum: f64,
    /// The optimizer's path.
    pub result: ResultRecord,
    /// The best length so far after each iteration (empty for the exact optimizer).
    pub convergence: Vec<f64>,
    /// E and D after each iteration (empty for the exact optimizer).
    pub statistics: Statistics,
    /// The global shortest path, if computed.
    pub global: Option<PathRecord>,
}
