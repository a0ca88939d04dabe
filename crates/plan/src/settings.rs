//! What decides a planning run: the corridor, the optimizer and their settings.

use rcpso_optimizer::{AcsConfig, PsoConfig};
use serde::{Deserialize, Serialize};

use crate::budget::DEFAULT_MAX_WORK;

/// Which corridor the optimizer works in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CorridorChoice {
    /// The links of the Dijkstra path on the network graph (the paper's).
    #[default]
    Dijkstra,
    /// The links crossed by the global shortest path.
    Global,
}

/// Which algorithm optimizes the corridor.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Algorithm {
    /// The exact corridor optimum (funnel algorithm).
    Exact,
    /// Random coding PSO (the paper's).
    #[default]
    Rcpso,
    /// Basic PSO.
    Pso,
    /// Ant Colony System on the 0.1 grid.
    Acs,
}

impl Algorithm {
    /// The name in tables and legends: "RCPSO", "basic PSO", "ACS", "exact".
    pub fn label(self) -> &'static str {
        match self {
            Algorithm::Exact => "exact",
            Algorithm::Rcpso => "RCPSO",
            Algorithm::Pso => "basic PSO",
            Algorithm::Acs => "ACS",
        }
    }
}

impl CorridorChoice {
    /// The name in tables and legends: "Dijkstra", "global".
    pub fn label(self) -> &'static str {
        match self {
            CorridorChoice::Dijkstra => "Dijkstra",
            CorridorChoice::Global => "global",
        }
    }
}

/// Everything that decides a planning run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlanSettings {
    /// The corridor.
    pub corridor: CorridorChoice,
    /// The optimizer.
    pub algorithm: Algorithm,
    /// The seed of the optimizer's random generator.
    pub seed: u64,
    /// Swarm settings, for RCPSO and basic PSO. The variant's own parts (crossover and
    /// boundary handling) are set from [`PlanSettings::algorithm`], so only the shared
    /// settings (particles, iterations, c1, c2, inertia, random factors, velocity limit)
    /// matter here.
    pub pso: PsoConfig,
    /// ACS settings.
    pub acs: AcsConfig,
    /// Whether to compute the global optimum even when the corridor is Dijkstra's.
    pub with_global: bool,
    /// The most work units the optimizer may do ([`crate::budget`]); a run over it is
    /// refused before it starts. The global search, when there is one, has the same
    /// budget in its own units (search nodes and view cones,
    /// [`rcpso_graph::Navigator::with_max_work`]) and stops when it is spent. Default
    /// [`DEFAULT_MAX_WORK`]. Left out of the
    /// serialized settings when it is the default (and read as the default when absent).
    #[serde(
        default = "default_max_work",
        skip_serializing_if = "is_default_max_work"
    )]
    pub max_work: u64,
}

fn default_max_work() -> u64 {
    DEFAULT_MAX_WORK
}

fn is_default_max_work(budget: &u64) -> bool {
    *budget == DEFAULT_MAX_WORK
}

impl Default for PlanSettings {
    /// The paper's settings: RCPSO in the Dijkstra corridor, seed 0; the default work
    /// budget.
    fn default() -> Self {
        PlanSettings {
            corridor: CorridorChoice::Dijkstra,
            algorithm: Algorithm::Rcpso,
            seed: 0,
            pso: PsoConfig::rcpso(),
            acs: AcsConfig::default(),
            with_global: false,
            max_work: DEFAULT_MAX_WORK,
        }
    }
}

impl PlanSettings {
    /// The swarm configuration the algorithm runs with: RCPSO's crossover and
    /// re-sampling, or basic PSO's clamping, over the shared settings.
    pub fn swarm(&self) -> PsoConfig {
        let variant = match self.algorithm {
            Algorithm::Pso => PsoConfig::basic(),
            _ => PsoConfig::rcpso(),
        };
        PsoConfig {
            boundary: variant.boundary,
            crossover: variant.crossover,
            ..self.pso
        }
    }
}
