//! One planning run: map → decomposition → Dijkstra corridor (or the global optimum's
//! corridor) → an optimizer → a record of everything, ready to print as JSON.

use std::time::Instant;

use rcpso_geometry::{Decomposition, Map, Point};
use rcpso_graph::{
    Corridor, GlobalPath, NetworkPath, dijkstra_path, exact_corridor, global_shortest_path,
};
use rcpso_optimizer::{AcsConfig, PsoConfig, Trace, acs, pso};
use serde::{Deserialize, Serialize};

use crate::error::ExperimentError;
use crate::problem::CorridorProblem;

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
}

impl Default for PlanSettings {
    /// The paper's settings: RCPSO in the Dijkstra corridor, seed 0.
    fn default() -> Self {
        PlanSettings {
            corridor: CorridorChoice::Dijkstra,
            algorithm: Algorithm::Rcpso,
            seed: 0,
            pso: PsoConfig::rcpso(),
            acs: AcsConfig::default(),
            with_global: false,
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
    fn new(length: f64, corridor: &Corridor, points: Vec<Point>) -> Self {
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

/// Plans on `map` with its `decomposition` as `settings` say.
///
/// # Errors
/// [`ExperimentError::Plan`] when there is no collision-free path (or start or goal is
/// not free); [`ExperimentError::Optimizer`] for invalid optimizer settings.
pub fn plan(
    map: &Map,
    decomposition: &Decomposition,
    settings: &PlanSettings,
) -> Result<PlanRecord, ExperimentError> {
    let dijkstra: NetworkPath = dijkstra_path(decomposition, map.start(), map.goal())?;
    let global: Option<GlobalPath> =
        if settings.with_global || settings.corridor == CorridorChoice::Global {
            Some(global_shortest_path(
                decomposition,
                map.start(),
                map.goal(),
            )?)
        } else {
            None
        };
    let corridor = match (&global, settings.corridor) {
        (Some(g), CorridorChoice::Global) => &g.corridor,
        _ => &dijkstra.corridor,
    };
    let optimum = exact_corridor(corridor)?;
    let (result, convergence, statistics) = optimize(corridor, settings)?;
    Ok(PlanRecord {
        map: map.name().map(str::to_string),
        dijkstra: PathRecord::new(dijkstra.length, &dijkstra.corridor, dijkstra.points.clone()),
        corridor: settings.corridor,
        optimizer: settings.algorithm,
        seed: settings.seed,
        pso: matches!(settings.algorithm, Algorithm::Rcpso | Algorithm::Pso)
            .then(|| settings.swarm()),
        acs: (settings.algorithm == Algorithm::Acs).then_some(settings.acs),
        corridor_optimum: optimum.length,
        result,
        convergence,
        statistics,
        global: global.map(|g| PathRecord::new(g.length, &g.corridor, g.points)),
    })
}

/// Runs the chosen optimizer on a corridor: its result, convergence and E/D. A corridor
/// without links (start and goal in one cell) needs no optimizer: the result is the
/// straight segment, with no evaluations and empty curves.
///
/// # Errors
/// [`ExperimentError::Optimizer`] for invalid settings; [`ExperimentError::Corridor`]
/// for a corridor the exact solver cannot take.
pub fn optimize(
    corridor: &Corridor,
    settings: &PlanSettings,
) -> Result<(ResultRecord, Vec<f64>, Statistics), ExperimentError> {
    // Settings are checked first, also when there is nothing to optimize, and before
    // anything is sized by them.
    match settings.algorithm {
        Algorithm::Exact => {}
        Algorithm::Rcpso | Algorithm::Pso => settings.swarm().validate()?,
        Algorithm::Acs => settings.acs.validate()?,
    }
    let problem = CorridorProblem::new(corridor);
    let started = Instant::now();
    let (p, evaluations, trace) = match settings.algorithm {
        // Start and goal share a cell: the straight segment is the answer, nothing to
        // optimize.
        _ if corridor.dimension() == 0 => (Vec::new(), 0, Trace::default()),
        Algorithm::Exact => {
            let optimum = exact_corridor(corridor)?;
            (optimum.p, 0, Trace::default())
        }
        Algorithm::Rcpso | Algorithm::Pso => {
            let mut trace = Trace::with_capacity(settings.pso.iterations);
            let outcome = pso(&problem, &settings.swarm(), settings.seed, &mut trace)?;
            (outcome.best_position, outcome.evaluations, trace)
        }
        Algorithm::Acs => {
            let mut trace = Trace::with_capacity(settings.acs.iterations);
            let outcome = acs(&problem, &settings.acs, settings.seed, &mut trace)?;
            (outcome.best_position, outcome.evaluations, trace)
        }
    };
    let elapsed_ms = started.elapsed().as_secs_f64() * 1e3;
    let length = corridor.length_at(&p)?;
    let points = corridor.points_at(&p)?;
    Ok((
        ResultRecord {
            length,
            p,
            points,
            evaluations,
            elapsed_ms,
        },
        trace.best,
        Statistics {
            e: trace.e,
            d: trace.d,
        },
    ))
}
