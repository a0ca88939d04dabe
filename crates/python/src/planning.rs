//! `rcpso.plan()`: one planning run, as `rcpso plan` makes it, and its result.

use numpy::{IntoPyArray, PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rcpso_plan::optimizer::inertia::{DEFAULT_W_MAX, DEFAULT_W_MIN, PAPER_W};
use rcpso_plan::optimizer::{Inertia, RandomFactors};
use rcpso_plan::{
    Algorithm, CorridorChoice, DEFAULT_MAX_WORK, PathRecord, PlanRecord, PlanSettings,
};

use crate::errors::{planning_error, value_error};
use crate::map::{Method, PyDecomposition, PyMap, points_array};

/// How r1, r2 are drawn, by name (`per-particle`, `per-coordinate`; `_` for `-` too).
pub fn random_factors(name: &str) -> PyResult<RandomFactors> {
    match name.replace('_', "-").as_str() {
        "per-particle" => Ok(RandomFactors::PerParticle),
        "per-coordinate" => Ok(RandomFactors::PerCoordinate),
        _ => Err(value_error(format!(
            "random_factors {name:?}: expected \"per-particle\" or \"per-coordinate\""
        ))),
    }
}

/// The inertia schedule by name, refusing weights the schedule would ignore (as the
/// command line refuses `--w-min` with constant inertia).
pub fn inertia(
    name: &str,
    w: Option<f64>,
    w_min: Option<f64>,
    w_max: Option<f64>,
) -> PyResult<Inertia> {
    let (lo, hi) = (
        w_min.unwrap_or(DEFAULT_W_MIN),
        w_max.unwrap_or(DEFAULT_W_MAX),
    );
    match name {
        "constant" => {
            if w_min.is_some() || w_max.is_some() {
                return Err(value_error(
                    "w_min and w_max bound the linear and exponential schedules; constant inertia is w",
                ));
            }
            Ok(Inertia::Constant {
                w: w.unwrap_or(PAPER_W),
            })
        }
        "linear" | "exponential" if w.is_some() => Err(value_error(format!(
            "w is the constant inertia; inertia {name:?} runs between w_min and w_max"
        ))),
        "linear" => Ok(Inertia::Linear {
            w_min: lo,
            w_max: hi,
        }),
        "exponential" => Ok(Inertia::Exponential {
            w_min: lo,
            w_max: hi,
        }),
        _ => Err(value_error(format!(
            "inertia {name:?}: expected \"constant\", \"linear\" or \"exponential\""
        ))),
    }
}

/// Plans a path on `map` as `rcpso plan MAP --json` does, with the same settings and
/// the same bits for the same seed.
///
/// - `optimizer`: `"rcpso"` (the paper's), `"pso"` (basic PSO), `"acs"` or `"exact"`
///   (the corridor's exact optimum);
/// - `corridor`: `"dijkstra"` (the paper's) or `"global"` (the global optimum's);
/// - `decomposition`: `"auto"`, `"maklink"`, `"cdt"`, `"mesh"`, or a `Decomposition`
///   of this map from `map.decompose()`;
/// - `start`, `goal`: override the map's (needed where the map has none);
/// - swarm settings (RCPSO, PSO): `particles` (60; ACS: ants, 10), `iterations` (200),
///   `c1`, `c2` (0.2), `inertia` (`"constant"`, `"linear"`, `"exponential"`), `w`
///   (0.28), `w_min`, `w_max`, `random_factors` (`"per-particle"` or
///   `"per-coordinate"`); settings the optimizer would ignore raise ValueError;
/// - `max_work`: the work budget (None: 10⁹ units); `with_global`: also compute the global
///   optimum.
///
/// Returns a `PlanResult`. Raises `MapError`, `NoPathError` or `ValueError`.
#[pyfunction]
#[pyo3(signature = (
    map, optimizer = "rcpso", corridor = "dijkstra", seed = None, *, decomposition = None,
    start = None, goal = None, particles = None, iterations = None, c1 = None, c2 = None,
    inertia = None, w = None, w_min = None, w_max = None, random_factors = None,
    max_work = None, with_global = false
))]
#[allow(clippy::too_many_arguments)]
pub fn plan(
    py: Python<'_>,
    map: &PyMap,
    optimizer: &str,
    corridor: &str,
    seed: Option<u64>,
    decomposition: Option<&Bound<'_, PyAny>>,
    start: Option<(f64, f64)>,
    goal: Option<(f64, f64)>,
    particles: Option<usize>,
    iterations: Option<usize>,
    c1: Option<f64>,
    c2: Option<f64>,
    inertia: Option<String>,
    w: Option<f64>,
    w_min: Option<f64>,
    w_max: Option<f64>,
    random_factors: Option<String>,
    max_work: Option<u64>,
    with_global: bool,
) -> PyResult<PlanResult> {
    let algorithm = match optimizer {
        "rcpso" => Algorithm::Rcpso,
        "pso" | "basic" => Algorithm::Pso,
        "acs" => Algorithm::Acs,
        "exact" => Algorithm::Exact,
        _ => {
            return Err(value_error(format!(
                "optimizer {optimizer:?}: expected \"rcpso\", \"pso\", \"acs\" or \"exact\""
            )));
        }
    };
    let corridor = match corridor {
        "dijkstra" => CorridorChoice::Dijkstra,
        "global" => CorridorChoice::Global,
        _ => {
            return Err(value_error(format!(
                "corridor {corridor:?}: expected \"dijkstra\" or \"global\""
            )));
        }
    };
    let swarm_given = given(&[
        ("c1", c1.is_some()),
        ("c2", c2.is_some()),
        ("inertia", inertia.is_some()),
        ("w", w.is_some()),
        ("w_min", w_min.is_some()),
        ("w_max", w_max.is_some()),
        ("random_factors", random_factors.is_some()),
    ]);
    let stochastic_given = given(&[
        ("seed", seed.is_some()),
        ("particles", particles.is_some()),
        ("iterations", iterations.is_some()),
    ]);
    match algorithm {
        Algorithm::Exact if !(swarm_given.is_empty() && stochastic_given.is_empty()) => {
            return Err(value_error(format!(
                "{} do nothing with optimizer \"exact\" (the exact optimum is deterministic and has no settings)",
                [stochastic_given, swarm_given].concat().join(", ")
            )));
        }
        Algorithm::Acs if !swarm_given.is_empty() => {
            return Err(value_error(format!(
                "{} do nothing with optimizer \"acs\" (they are the particle swarm's settings)",
                swarm_given.join(", ")
            )));
        }
        _ => {}
    }
    let mut s = PlanSettings {
        corridor,
        algorithm,
        seed: seed.unwrap_or(0),
        with_global,
        max_work: max_work.unwrap_or(DEFAULT_MAX_WORK),
        ..PlanSettings::default()
    };
    let iterations = iterations.unwrap_or(200);
    s.pso.iterations = iterations;
    s.acs.iterations = iterations;
    s.pso.c1 = c1.unwrap_or(s.pso.c1);
    s.pso.c2 = c2.unwrap_or(s.pso.c2);
    s.pso.inertia = self::inertia(inertia.as_deref().unwrap_or("constant"), w, w_min, w_max)?;
    s.pso.random_factors =
        self::random_factors(random_factors.as_deref().unwrap_or("per-particle"))?;
    if let Some(n) = particles {
        s.pso.particles = n;
        s.acs.ants = n;
    }
    let d = match decomposition {
        None => map.decomposition(py, Method::Auto)?,
        Some(obj) => {
            if let Ok(d) = obj.cast::<PyDecomposition>() {
                d.get().d.clone()
            } else if let Ok(name) = obj.extract::<String>() {
                map.decomposition(py, Method::parse(&name)?)?
            } else {
                return Err(value_error(
                    "decomposition: expected \"auto\", \"maklink\", \"cdt\", \"mesh\" or a Decomposition",
                ));
            }
        }
    };
    let m = map.with_required_endpoints(py, start, goal)?;
    let record = py
        .detach(|| rcpso_plan::plan(&m, &d, &s))
        .map_err(|e| planning_error(py, &e))?;
    Ok(PlanResult { record })
}

/// The names of the settings that were given.
fn given(settings: &[(&'static str, bool)]) -> Vec<&'static str> {
    settings
        .iter()
        .filter(|(_, given)| *given)
        .map(|(name, _)| *name)
        .collect()
}

/// What a planning run found: the optimizer's path, the Dijkstra path, the corridor's
/// exact optimum, the convergence and E/D per iteration, the global optimum if asked.
/// `to_json()` is the `rcpso plan --json` document.
#[pyclass(module = "rcpso", frozen)]
pub struct PlanResult {
    record: PlanRecord,
}

fn path_dict<'py>(py: Python<'py>, p: &PathRecord) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("length", p.length)?;
    d.set_item("points", points_array(py, &p.points))?;
    let links: Vec<_> = p.links.iter().flat_map(|l| [l.from, l.to]).collect();
    d.set_item(
        "links",
        points_array(py, &links).reshape([p.links.len(), 2, 2])?,
    )?;
    Ok(d)
}

#[pymethods]
impl PlanResult {
    /// The optimizer's path length (exactly, at `p`).
    #[getter]
    fn length(&self) -> f64 {
        self.record.result.length
    }

    /// The optimizer's path, start to goal: `(n, 2)`.
    #[getter]
    fn points<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        points_array(py, &self.record.result.points)
    }

    /// The parameter on each link of the corridor, in [0, 1].
    #[getter]
    fn p<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.record.result.p.clone().into_pyarray(py)
    }

    /// The best length after each iteration (empty for the exact optimizer).
    #[getter]
    fn convergence<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.record.convergence.clone().into_pyarray(py)
    }

    /// The paper's E and D after each iteration: `{"E": array, "D": array}`.
    #[getter]
    fn statistics<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("E", self.record.statistics.e.clone().into_pyarray(py))?;
        d.set_item("D", self.record.statistics.d.clone().into_pyarray(py))?;
        Ok(d)
    }

    /// The exact optimum of the corridor optimized.
    #[getter]
    fn corridor_optimum(&self) -> f64 {
        self.record.corridor_optimum
    }

    /// The Dijkstra path: `{"length", "points", "links"}` (links `(m, 2, 2)`).
    #[getter]
    fn dijkstra<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        path_dict(py, &self.record.dijkstra)
    }

    /// The global optimum, if computed (`with_global=True` or `corridor="global"`).
    #[getter]
    fn global_path<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        self.record
            .global
            .as_ref()
            .map(|g| path_dict(py, g))
            .transpose()
    }

    /// Cost evaluations the optimizer made.
    #[getter]
    fn evaluations(&self) -> u64 {
        self.record.result.evaluations
    }

    /// The optimizer's wall-clock time, in milliseconds.
    #[getter]
    fn elapsed_ms(&self) -> f64 {
        self.record.result.elapsed_ms
    }

    /// The seed of the run.
    #[getter]
    fn seed(&self) -> u64 {
        self.record.seed
    }

    /// The record as JSON text: the document `rcpso plan --json` prints (without its
    /// newline), every float bit kept.
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.record).map_err(|e| value_error(e.to_string()))
    }

    fn __repr__(&self) -> String {
        format!(
            "PlanResult(optimizer={:?}, length={}, corridor_optimum={}, seed={})",
            self.record.optimizer.label(),
            self.record.result.length,
            self.record.corridor_optimum,
            self.record.seed
        )
    }
}
