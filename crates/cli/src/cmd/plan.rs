//! `rcpso plan MAP [--corridor dijkstra|global] [--optimizer rcpso|pso|acs|exact] ...`.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::parser::ValueSource;
use clap::{ArgMatches, ValueEnum};
use rcpso_plan::MapFigure;
use rcpso_plan::PlanningError;
use rcpso_plan::graph::PlanError;
use rcpso_plan::optimizer::inertia::{DEFAULT_W_MAX, DEFAULT_W_MIN, PAPER_W};
use rcpso_plan::optimizer::{Inertia, RandomFactors};
use rcpso_plan::{Algorithm, CorridorChoice, DEFAULT_MAX_WORK, PlanRecord, PlanSettings, plan};

use crate::load::{self, DecompositionOpt, Endpoints, MapInput};
use crate::output::Decimals;
use crate::{Failure, bad_input, emit};

#[derive(Clone, Copy, ValueEnum)]
enum CorridorArg {
    /// The links of the Dijkstra path on the network graph (the paper's).
    Dijkstra,
    /// The links crossed by the global shortest path.
    Global,
}

#[derive(Clone, Copy, ValueEnum)]
enum OptimizerArg {
    /// Random coding PSO (the paper's).
    Rcpso,
    /// Basic PSO.
    Pso,
    /// Ant Colony System on the 0.1 grid.
    Acs,
    /// The exact corridor optimum.
    Exact,
}

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum InertiaArg {
    /// ω = --w (the paper's ω1 = 0.28).
    Constant,
    /// Eq. 10: ω_min + (ω_max − ω_min) t / iter_max.
    Linear,
    /// Eq. 11: ω_min (ω_max / ω_min)^(1 / (1 + 10 t / iter_max)).
    Exponential,
}

#[derive(Clone, Copy, ValueEnum)]
enum FactorsArg {
    /// One pair r1, r2 per particle and iteration (Eq. 1 as printed; the paper's).
    PerParticle,
    /// A pair per particle and coordinate (Kennedy and Eberhart's reading).
    PerCoordinate,
}

/// The arguments of `rcpso plan` (its help is the `Plan` command's, in main.rs).
#[derive(clap::Args)]
pub(crate) struct Args {
    #[command(flatten)]
    input: MapInput,
    #[command(flatten)]
    ends: Endpoints,
    #[command(flatten)]
    decomposition: DecompositionOpt,
    /// Which corridor to optimize.
    #[arg(long, value_enum, default_value = "dijkstra")]
    corridor: CorridorArg,
    /// Which optimizer.
    #[arg(long, value_enum, default_value = "rcpso")]
    optimizer: OptimizerArg,
    /// Seed of the optimizer's random generator.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Swarm size (PSO; default 60) or number of ants (ACS; default 10).
    #[arg(long)]
    particles: Option<usize>,
    /// Iterations.
    #[arg(long, default_value_t = 200)]
    iterations: usize,
    /// Cognitive coefficient c1.
    #[arg(long, default_value_t = 0.2)]
    c1: f64,
    /// Social coefficient c2.
    #[arg(long, default_value_t = 0.2)]
    c2: f64,
    /// Inertia schedule.
    #[arg(long, value_enum, default_value = "constant")]
    inertia: InertiaArg,
    /// How many random factors r1, r2 Eq. 1 draws.
    #[arg(long, value_enum, default_value = "per-particle")]
    random_factors: FactorsArg,
    /// Constant inertia weight.
    #[arg(long, default_value_t = PAPER_W)]
    w: f64,
    /// ω_min of the linear and exponential schedules (our assumption; the paper gives none).
    #[arg(long, default_value_t = DEFAULT_W_MIN)]
    w_min: f64,
    /// ω_max of the linear and exponential schedules (our assumption; the paper gives none).
    #[arg(long, default_value_t = DEFAULT_W_MAX)]
    w_max: f64,
    /// The most work units the optimizer may do (RCPSO, PSO: particles × iterations ×
    /// links; ACS: links × 11 × (ants × iterations + 11) + ants × iterations × links ×
    /// 136);
    /// a run over it is refused before it starts (exit 2). The global search has the
    /// same budget in search nodes and view cones, and stops with exit 2 past it.
    #[arg(long, value_name = "N", default_value_t = DEFAULT_MAX_WORK)]
    max_work: u64,
    /// Also compute the global shortest path (always done with --corridor global).
    #[arg(long)]
    global: bool,
    /// Print the result as JSON on stdout (coordinates with full f64 precision).
    #[arg(long)]
    json: bool,
    /// Draw map, links, Dijkstra path (dashed), result (solid) and global path into FILE
    /// (the paper's Fig. 4).
    #[arg(long, value_name = "FILE")]
    svg: Option<PathBuf>,
}

impl Args {
    fn settings(&self) -> PlanSettings {
        let mut s = PlanSettings {
            corridor: match self.corridor {
                CorridorArg::Dijkstra => CorridorChoice::Dijkstra,
                CorridorArg::Global => CorridorChoice::Global,
            },
            algorithm: match self.optimizer {
                OptimizerArg::Rcpso => Algorithm::Rcpso,
                OptimizerArg::Pso => Algorithm::Pso,
                OptimizerArg::Acs => Algorithm::Acs,
                OptimizerArg::Exact => Algorithm::Exact,
            },
            seed: self.seed,
            with_global: self.global,
            max_work: self.max_work,
            ..PlanSettings::default()
        };
        s.pso.iterations = self.iterations;
        s.pso.c1 = self.c1;
        s.pso.c2 = self.c2;
        s.pso.inertia = match self.inertia {
            InertiaArg::Constant => Inertia::Constant { w: self.w },
            InertiaArg::Linear => Inertia::Linear {
                w_min: self.w_min,
                w_max: self.w_max,
            },
            InertiaArg::Exponential => Inertia::Exponential {
                w_min: self.w_min,
                w_max: self.w_max,
            },
        };
        s.pso.random_factors = match self.random_factors {
            FactorsArg::PerParticle => RandomFactors::PerParticle,
            FactorsArg::PerCoordinate => RandomFactors::PerCoordinate,
        };
        s.acs.iterations = self.iterations;
        if let Some(n) = self.particles {
            s.pso.particles = n;
            s.acs.ants = n;
        }
        s
    }
}

/// The clap ids (field names) of the settings every stochastic optimizer takes.
const SEED: &[&str] = &["seed", "particles", "iterations"];
/// The clap ids of the particle swarm's own settings.
const SWARM: &[&str] = &[
    "c1",
    "c2",
    "inertia",
    "random_factors",
    "w",
    "w_min",
    "w_max",
];

/// Refuses flags the user gave that the chosen optimizer (or inertia) would ignore;
/// defaults are never refused.
fn refuse_ignored_flags(args: &Args, given: &ArgMatches) -> Result<(), Failure> {
    let was_given = |id: &&str| given.value_source(id) == Some(ValueSource::CommandLine);
    let given_of = |ids: &[&'static str]| -> Vec<&'static str> {
        ids.iter().copied().filter(|id| was_given(id)).collect()
    };
    let (ignored, why) = match args.optimizer {
        OptimizerArg::Exact => (
            given_of(&[SEED, SWARM].concat()),
            "with --optimizer exact (the exact optimum is deterministic and has no settings)"
                .to_owned(),
        ),
        OptimizerArg::Acs => (
            given_of(SWARM),
            "with --optimizer acs (they are the particle swarm's settings)".to_owned(),
        ),
        OptimizerArg::Rcpso | OptimizerArg::Pso => match args.inertia {
            InertiaArg::Constant => (
                given_of(&["w_min", "w_max"]),
                format!(
                    "with --inertia constant ({}--w-min and --w-max bound the linear and \
                     exponential schedules; constant inertia is --w)",
                    if was_given(&"inertia") {
                        ""
                    } else {
                        "the default; "
                    }
                ),
            ),
            InertiaArg::Linear | InertiaArg::Exponential => (
                given_of(&["w"]),
                format!(
                    "with --inertia {} (its ω runs between --w-min and --w-max; --w is the \
                     constant inertia)",
                    if args.inertia == InertiaArg::Linear {
                        "linear"
                    } else {
                        "exponential"
                    }
                ),
            ),
        },
    };
    if ignored.is_empty() {
        return Ok(());
    }
    let flags: Vec<String> = ignored
        .iter()
        .map(|id| format!("--{}", id.replace('_', "-")))
        .collect();
    let verb = if flags.len() == 1 { "does" } else { "do" };
    Err(bad_input(anyhow::anyhow!(
        "{} {verb} nothing {why}",
        flags.join(", ")
    )))
}

pub(crate) fn run(args: Args, given: &ArgMatches) -> Result<(), Failure> {
    refuse_ignored_flags(&args, given)?;
    if let Some(svg) = &args.svg {
        super::refuse_overwriting_inputs(svg, &[&args.input.map])?;
    }
    let source = load::read(&args.input)?;
    let map = source.map(&args.ends, true)?;
    let d = source.decomposition(args.decomposition.decomposition)?;
    let record = plan(&map, &d, &args.settings()).map_err(|e| match e {
        // Bad settings and unreachable goals are the input's fault.
        PlanningError::Plan(PlanError::Unreachable) => bad_input(anyhow::anyhow!(
            "{}: no collision-free path from start to goal: they lie in different connected \
             parts of the free space",
            args.input.map.display()
        )),
        PlanningError::Plan(PlanError::SearchBudget { budget, .. }) => {
            bad_input(super::search_budget(&args.input.map.display(), &e, budget))
        }
        PlanningError::Plan(_) | PlanningError::Optimizer(_) | PlanningError::Map(_) => {
            bad_input(e)
        }
        PlanningError::OverBudget { work, .. } => bad_input(anyhow::anyhow!(
            "{e}; to run it anyway, raise the budget with --max-work {work}"
        )),
        _ => Failure::Internal(e.into()),
    })?;
    if let Some(svg) = &args.svg {
        let what = format!(
            "Fig. 4: the map, its links, the Dijkstra path dashed, {} solid{}",
            record.optimizer.label(),
            if record.global.is_some() {
                ", the global optimum"
            } else {
                ""
            }
        );
        super::write_file(svg, &MapFigure::of_plan(&map, &d, &record).to_svg(), &what)?;
    }
    if args.json {
        let mut text = serde_json::to_string(&record)?;
        text.push('\n');
        emit(&text)
    } else {
        emit(&summary(&record, &Decimals::new(&map.bounds()))?)
    }
}

fn summary(r: &PlanRecord, n: &Decimals) -> Result<String, std::fmt::Error> {
    let mut s = String::new();
    writeln!(s, "{}", r.map.as_deref().unwrap_or("map"))?;
    writeln!(
        s,
        "  dijkstra:   {:.4} through {} links",
        r.dijkstra.length,
        r.dijkstra.links.len()
    )?;
    writeln!(
        s,
        "  {:<11} {:.4} ({} corridor, exact optimum {:.4}, {} evaluations, {:.3} ms)",
        format!("{}:", r.optimizer.label()),
        r.result.length,
        r.corridor.label(),
        r.corridor_optimum,
        r.result.evaluations,
        r.result.elapsed_ms
    )?;
    let p: Vec<String> = r.result.p.iter().map(|p| format!("{p:.5}")).collect();
    writeln!(s, "  p:          {}", p.join(" "))?;
    writeln!(
        s,
        "  path:       {:.4} through {} waypoints",
        r.result.length,
        r.result.points.len()
    )?;
    for &q in &r.result.points {
        writeln!(s, "    {}", n.point(q))?;
    }
    if let Some(g) = &r.global {
        writeln!(s, "  global:     {:.4}", g.length)?;
    }
    Ok(s)
}
