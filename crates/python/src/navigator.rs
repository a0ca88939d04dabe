//! `rcpso.Navigator`: global shortest paths on one decomposition, built once; batches
//! run in parallel (rayon) with the GIL released, each query on its own, so the results
//! do not depend on the number of threads.

use std::sync::Arc;

use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray2};
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use rayon::prelude::*;
use rcpso_plan::DEFAULT_MAX_WORK;
use rcpso_plan::geometry::{Decomposition, Point};
use rcpso_plan::graph::{GlobalPath, Navigator, PlanError};

use crate::errors::{plan_error, point, value_error};
use crate::map::{Method, PyDecomposition, PyMap, array_points, points_array};

/// [`Navigator`] with the lifetime of the decomposition it borrows.
type NavigatorOf<'d> = Navigator<'d>;

self_cell::self_cell!(
    /// A decomposition and the navigator that borrows it, owned together.
    struct Owned {
        owner: Arc<Decomposition>,
        #[covariant]
        dependent: NavigatorOf,
    }
);

/// Shortest collision-free paths on one map: the mesh of its decomposition is built
/// once, then every query is the global optimum between two points (the Polyanya
/// search over the convex cells).
///
/// `Navigator(map, decomposition="auto", max_work=None)`; `decomposition` may also be a
/// `Decomposition` from `map.decompose()`; `max_work` is the work budget of each query
/// (None: 10⁹ units, cell vertices looked at, about 10–15 s of CPU time at most): a
/// query past it raises ValueError.
#[pyclass(name = "Navigator", module = "rcpso", frozen)]
pub struct PyNavigator {
    inner: Owned,
}

/// A shortest path: its length, its points (start, the obstacle corners it bends at,
/// goal) and the indices of the links it crosses.
#[pyclass(name = "Path", module = "rcpso", frozen)]
pub struct PyPath {
    path: GlobalPath,
}

#[pymethods]
impl PyPath {
    /// The path's length.
    #[getter]
    fn length(&self) -> f64 {
        self.path.length
    }

    /// Start, bends, goal: `(n, 2)`.
    #[getter]
    fn points<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        points_array(py, &self.path.points)
    }

    /// The decomposition's links the path crosses, in path order.
    #[getter]
    fn links(&self) -> Vec<usize> {
        self.path.links.clone()
    }

    fn __repr__(&self) -> String {
        format!(
            "Path(length={}, points={})",
            self.path.length,
            self.path.points.len()
        )
    }
}

/// The pairs of two `(n, 2)` arrays.
fn pairs(
    starts: &PyReadonlyArray2<'_, f64>,
    goals: &PyReadonlyArray2<'_, f64>,
) -> PyResult<Vec<(Point, Point)>> {
    let (s, g) = (
        array_points("starts", starts)?,
        array_points("goals", goals)?,
    );
    if s.len() != g.len() {
        return Err(value_error(format!(
            "starts has {} points, goals {}: give as many of each",
            s.len(),
            g.len()
        )));
    }
    Ok(s.into_iter().zip(g).collect())
}

/// A batch's outcome: unreachable pairs are `None`, any other error stops the batch,
/// naming the first pair that failed.
fn batch_errors(results: Vec<Result<GlobalPath, PlanError>>) -> PyResult<Vec<Option<GlobalPath>>> {
    results
        .into_iter()
        .enumerate()
        .map(|(i, r)| match r {
            Ok(p) => Ok(Some(p)),
            Err(PlanError::Unreachable) => Ok(None),
            Err(
                e @ (PlanError::NonFinite
                | PlanError::StartNotFree(_)
                | PlanError::GoalNotFree(_)
                | PlanError::SearchBudget { .. }),
            ) => Err(value_error(format!("pair {i}: {e}"))),
            Err(e) => Err(PyRuntimeError::new_err(format!("pair {i}: {e}"))),
        })
        .collect()
}

impl PyNavigator {
    fn run(&self, py: Python<'_>, pairs: Vec<(Point, Point)>) -> PyResult<Vec<Option<GlobalPath>>> {
        let results = py.detach(|| {
            let nav = self.inner.borrow_dependent();
            pairs
                .par_iter()
                .map(|&(a, b)| nav.shortest_path(a, b))
                .collect::<Vec<_>>()
        });
        batch_errors(results)
    }
}

#[pymethods]
impl PyNavigator {
    #[new]
    #[pyo3(signature = (map, decomposition = None, max_work = None))]
    fn new(
        py: Python<'_>,
        map: &PyMap,
        decomposition: Option<&Bound<'_, PyAny>>,
        max_work: Option<u64>,
    ) -> PyResult<Self> {
        let max_work = max_work.unwrap_or(DEFAULT_MAX_WORK);
        let d = match decomposition {
            None => map.decomposition(py, Method::Auto)?,
            Some(obj) => {
                if let Ok(d) = obj.cast::<PyDecomposition>() {
                    d.get().d.clone()
                } else {
                    map.decomposition(py, Method::parse(&obj.extract::<String>()?)?)?
                }
            }
        };
        let inner = py
            .detach(|| Owned::try_new(d, |d| Ok(Navigator::new(d)?.with_max_work(max_work))))
            .map_err(|e| plan_error(&e))?;
        Ok(PyNavigator { inner })
    }

    /// The shortest collision-free path from `a` to `b` (each `(x, y)`). Raises
    /// `NoPathError` where none exists, `ValueError` for a point not in free space.
    fn shortest_path(&self, py: Python<'_>, a: (f64, f64), b: (f64, f64)) -> PyResult<PyPath> {
        let (a, b) = (point("a", a)?, point("b", b)?);
        let nav = self.inner.borrow_dependent();
        let path = py
            .detach(|| nav.shortest_path(a, b))
            .map_err(|e| plan_error(&e))?;
        Ok(PyPath { path })
    }

    /// The shortest paths from `starts[i]` to `goals[i]` (two `(n, 2)` arrays), in
    /// parallel on every core with the GIL released: a list of `Path`, `None` where a
    /// pair is not connected. Raises ValueError (naming the pair) for a point not in
    /// free space.
    fn shortest_paths(
        &self,
        py: Python<'_>,
        starts: PyReadonlyArray2<'_, f64>,
        goals: PyReadonlyArray2<'_, f64>,
    ) -> PyResult<Vec<Option<PyPath>>> {
        let pairs = pairs(&starts, &goals)?;
        Ok(self
            .run(py, pairs)?
            .into_iter()
            .map(|p| p.map(|path| PyPath { path }))
            .collect())
    }

    /// The lengths of the shortest paths from `starts[i]` to `goals[i]`, as
    /// `shortest_paths` computes them: a float64 array, `inf` where a pair is not
    /// connected.
    fn lengths<'py>(
        &self,
        py: Python<'py>,
        starts: PyReadonlyArray2<'_, f64>,
        goals: PyReadonlyArray2<'_, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let pairs = pairs(&starts, &goals)?;
        let lengths: Vec<f64> = self
            .run(py, pairs)?
            .into_iter()
            .map(|p| p.map_or(f64::INFINITY, |p| p.length))
            .collect();
        Ok(lengths.into_pyarray(py))
    }

    fn __repr__(&self) -> String {
        let d = self.inner.borrow_owner();
        format!(
            "Navigator(links={}, cells={})",
            d.links.len(),
            d.cells.len()
        )
    }
}
