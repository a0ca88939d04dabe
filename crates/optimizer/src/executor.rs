//! The solver interface and the run loop that drives a solver and its observer.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::OptimizerError;
use crate::observer::{Iteration, Observer, Running, mean_std};

/// What a solver reports after initialization or an iteration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Step {
    /// Cost evaluations made by this step.
    pub evaluations: u64,
}

/// An iterative optimizer of problems of type `P`, holding its own state and buffers.
///
/// [`run`] calls [`Solver::init`] once, then [`Solver::next_iter`] for
/// `t = 1..=iterations()`. A solver may be reused for several runs: `init` resets it, and
/// buffers keep their capacity, so a second run on a problem of the same size allocates
/// nothing.
pub trait Solver<P: ?Sized> {
    /// Number of iterations a run makes.
    fn iterations(&self) -> usize;

    /// Checks the problem, sizes the buffers and builds the initial population.
    ///
    /// # Errors
    /// [`OptimizerError`] when the problem's dimension or bounds are invalid.
    fn init(&mut self, problem: &P, rng: &mut ChaCha8Rng) -> Result<Step, OptimizerError>;

    /// Iteration `t` (1-based). Only called after a successful [`Solver::init`].
    fn next_iter(&mut self, problem: &P, t: usize, rng: &mut ChaCha8Rng) -> Step;

    /// Best cost found so far.
    fn best_cost(&self) -> f64;

    /// Where it was found.
    fn best_position(&self) -> &[f64];

    /// The costs of the population's current members (the swarm's particles, the
    /// colony's tours of the last iteration), which [`Iteration::mean`] and
    /// [`Iteration::std`] summarize. The default, for solvers without a population, is
    /// none: both are then NaN.
    fn population_costs(&self) -> &[f64] {
        &[]
    }
}

/// The result of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Outcome {
    /// Best point found.
    pub best_position: Vec<f64>,
    /// Its cost.
    pub best_cost: f64,
    /// Cost evaluations made, initialization included.
    pub evaluations: u64,
    /// Iterations made.
    pub iterations: usize,
    /// The seed of the run.
    pub seed: u64,
    /// The paper's E (Eq. 6) at the end of the run.
    #[serde(rename = "E")]
    pub e: f64,
    /// The paper's D (Eq. 7) at the end of the run.
    #[serde(rename = "D")]
    pub d: f64,
}

/// Runs `solver` on `problem` from `seed`, showing every iteration to `observer`.
///
/// The run draws every random number from one `ChaCha8Rng::seed_from_u64(seed)`, so the
/// same solver settings, problem and seed give bit-identical results on every platform
/// with IEEE-754 doubles, in any thread.
///
/// # Errors
/// Whatever [`Solver::init`] reports; nothing fails after that.
///
/// The population's mean and standard deviation are computed only for an observer that
/// [wants them](Observer::wants_population); `()` does not.
///
/// # Complexity
/// One `init` and `iterations()` calls of `next_iter`; the only allocation is the returned
/// best position.
pub fn run<P, S, O>(
    problem: &P,
    solver: &mut S,
    seed: u64,
    observer: &mut O,
) -> Result<Outcome, OptimizerError>
where
    P: ?Sized,
    S: Solver<P> + ?Sized,
    O: Observer + ?Sized,
{
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let first = solver.init(problem, &mut rng)?;
    let mut evaluations = first.evaluations;
    let mut running = Running::default();
    let iterations = solver.iterations();
    let population = observer.wants_population();
    for t in 1..=iterations {
        let step = solver.next_iter(problem, t, &mut rng);
        evaluations += step.evaluations;
        running.push(solver.best_cost());
        let (mean, std) = if population {
            mean_std(solver.population_costs())
        } else {
            (f64::NAN, f64::NAN)
        };
        observer.observe(&Iteration {
            iteration: t,
            best_cost: solver.best_cost(),
            best_position: solver.best_position(),
            mean,
            std,
            evaluations,
            e: running.mean(),
            d: running.std(),
        });
    }
    Ok(Outcome {
        best_position: solver.best_position().to_vec(),
        best_cost: solver.best_cost(),
        evaluations,
        iterations,
        seed,
        e: running.mean(),
        d: running.std(),
    })
}
