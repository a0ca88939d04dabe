//! Ant Colony System (Dorigo & Gambardella 1997) on a discretized [`LegProblem`], as Tan
//! et al. apply it to MAKLINK corridors: each coordinate offers a few evenly spaced values
//! and an ant picks one value per coordinate, in order, from the fixed start to the fixed
//! end.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::{
    MAX_COUNT, MAX_ITERATIONS, OptimizerError, check_count, check_count_in, check_elements,
    check_range,
};
use crate::executor::{Outcome, Solver, Step, run};
use crate::observer::Observer;
use crate::problem::{LegProblem, bounds_of};

/// Where the pheromone sits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Pheromone {
    /// On the points: one τ per value of each coordinate (`dimension × points` trails), as
    /// Tan et al. lay it on the points of each MAKLINK link. An ant that leaves the best
    /// tour at one coordinate still follows the trail at the next ones.
    Points,
    /// On the legs: one τ per pair of consecutive values (`points²` trails per pair of
    /// coordinates), the literal graph of Dorigo & Gambardella's TSP formulation.
    Legs,
}

/// Settings of an Ant Colony System run. Names follow Dorigo & Gambardella (1997): α is
/// the *global* pheromone decay and ρ the *local* one; the pheromone exponent is 1, as in
/// ACS.
///
/// The graph: coordinate `j` offers `points` values
/// `lower_j + (upper_j − lower_j)·m/(points − 1)`, `m = 0..points`; an edge joins each
/// value of coordinate `j − 1` (or the start, for `j = 0`) to each value of coordinate `j`
/// and carries pheromone τ; its heuristic is η = 1 / leg cost. The last leg, to the fixed
/// end, involves no choice and carries no pheromone.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AcsConfig {
    /// Ants m per iteration (D&G: 10).
    pub ants: usize,
    /// Iterations (200, as for the swarms).
    pub iterations: usize,
    /// Values per coordinate (11: p = 0, 0.1, ..., 1 on [0, 1]).
    pub points: usize,
    /// Where the pheromone sits (points).
    pub pheromone: Pheromone,
    /// Improve every ant's tour by a first-improvement local search that moves one
    /// coordinate one point up or down while that shortens the tour, as D&G's ACS-3-opt
    /// improves every ant's tour by 3-opt before the global update (off: plain ACS).
    pub local_search: bool,
    /// Global pheromone decay α (D&G: 0.1): after each iteration every edge of the best
    /// tour so far gets `τ ← (1 − α)·τ + α / L_best`.
    pub alpha: f64,
    /// Heuristic exponent β (D&G: 2): an edge's attractiveness is `τ·η^β`.
    pub beta: f64,
    /// Local pheromone decay ρ (D&G: 0.1): each edge an ant takes gets
    /// `τ ← (1 − ρ)·τ + ρ·τ0` at once.
    pub rho: f64,
    /// Exploitation probability q0 (D&G: 0.9): with probability q0 an ant takes the most
    /// attractive edge, otherwise it draws one with probability proportional to `τ·η^β`
    /// (the pseudo-random proportional rule).
    pub q0: f64,
    /// Legs cheaper than this fraction of the mean leg count as that fraction of it in
    /// the heuristic, so that a zero-cost leg (consecutive coordinates whose values meet)
    /// has a finite η instead of an infinite one.
    pub min_leg_fraction: f64,
    /// Initial pheromone τ0; `None` (D&G) means `1 / (legs · L_greedy)`, where `legs` is
    /// the dimension + 1 and `L_greedy` the cost of the tour that always takes the
    /// cheapest next leg.
    pub tau0: Option<f64>,
}

impl Default for AcsConfig {
    fn default() -> Self {
        AcsConfig {
            ants: 10,
            iterations: 200,
            points: 11,
            pheromone: Pheromone::Points,
            local_search: true,
            alpha: 0.1,
            beta: 2.0,
            rho: 0.1,
            q0: 0.9,
            min_leg_fraction: 1e-6,
            tau0: None,
        }
    }
}

impl AcsConfig {
    /// Checks every setting.
    ///
    /// # Errors
    /// [`OptimizerError::ZeroCount`] for zero ants or iterations,
    /// [`OptimizerError::TooFewPoints`] for fewer than 2 points,
    /// [`OptimizerError::InvalidParameter`] for α, ρ or q0 outside `[0, 1]`, β outside
    /// `[0, 100]`, or τ0 not finite and positive.
    pub fn validate(&self) -> Result<(), OptimizerError> {
        check_count("ants", self.ants)?;
        check_count_in("iterations", self.iterations, MAX_ITERATIONS)?;
        check_count_in("points", self.points, MAX_COUNT)?;
        if self.points < 2 {
            return Err(OptimizerError::TooFewPoints {
                points: self.points,
            });
        }
        check_range("alpha", self.alpha, 0.0, 1.0, "a finite value in [0, 1]")?;
        check_range("rho", self.rho, 0.0, 1.0, "a finite value in [0, 1]")?;
        check_range("q0", self.q0, 0.0, 1.0, "a finite value in [0, 1]")?;
        check_range(
            "min_leg_fraction",
            self.min_leg_fraction,
            0.0,
            1e6,
            "a finite value in [0, 1e6]",
        )?;
        check_range("beta", self.beta, 0.0, 100.0, "a finite value in [0, 100]")?;
        if let Some(tau0) = self.tau0 {
            check_range(
                "tau0",
                tau0,
                f64::MIN_POSITIVE,
                f64::MAX,
                "a finite positive value",
            )?;
        }
        Ok(())
    }
}

/// An ant colony: the state and buffers of an [`AcsConfig`] run.
///
/// # Complexity
/// Initialization makes `2·k + (d − 1)·k²` leg-cost calls (`k` points, `d` coordinates)
/// to tabulate the graph, and one greedy tour. Each iteration builds `ants` tours of
/// `O(d·k)` work each; no allocation. Evaluations count complete tours.
#[derive(Debug, Clone)]
pub struct Acs {
    config: AcsConfig,
    d: usize,
    k: usize,
    values: Vec<f64>,
    legs: Vec<f64>,
    heuristic: Vec<f64>,
    tau: Vec<f64>,
    last: Vec<f64>,
    tau0: f64,
    tour: Vec<usize>,
    best_tour: Vec<usize>,
    best_position: Vec<f64>,
    best_cost: f64,
    scores: Vec<f64>,
    costs: Vec<f64>,
    /// The last [`Solver::init`] succeeded: `next_iter` has a colony to run.
    ready: bool,
    /// The local search's coordinates due in this sweep and in the next (scratch).
    due: Vec<usize>,
    later: Vec<usize>,
}

impl Acs {
    /// A colony with these settings (checked).
    ///
    /// # Errors
    /// See [`AcsConfig::validate`].
    pub fn new(config: AcsConfig) -> Result<Self, OptimizerError> {
        config.validate()?;
        Ok(Self {
            config,
            d: 0,
            k: 0,
            values: Vec::new(),
            legs: Vec::new(),
            heuristic: Vec::new(),
            tau: Vec::new(),
            last: Vec::new(),
            tau0: 0.0,
            tour: Vec::new(),
            best_tour: Vec::new(),
            best_position: Vec::new(),
            best_cost: f64::NAN,
            scores: Vec::new(),
            costs: Vec::new(),
            ready: false,
            due: Vec::new(),
            later: Vec::new(),
        })
    }

    /// The settings.
    pub fn config(&self) -> &AcsConfig {
        &self.config
    }

    /// Best tour cost found so far (NaN before the first run).
    pub fn best_cost(&self) -> f64 {
        self.best_cost
    }

    /// The values of that tour (empty before the first run).
    pub fn best_position(&self) -> &[f64] {
        &self.best_position
    }

    /// The initial pheromone τ0 of the last run.
    pub fn tau0(&self) -> f64 {
        self.tau0
    }

    /// Offset of the row of edges from value `prev` of coordinate `j − 1` (or from the
    /// start when `j = 0`) into coordinate `j`.
    #[inline]
    fn row(&self, j: usize, prev: usize) -> usize {
        if j == 0 {
            0
        } else {
            self.k + (j - 1) * self.k * self.k + prev * self.k
        }
    }

    /// Index of the trail of the edge `row + m` (see [`Acs::row`]) into value `m` of
    /// coordinate `j`.
    #[inline]
    fn trail(&self, j: usize, row: usize, m: usize) -> usize {
        match self.config.pheromone {
            Pheromone::Points => j * self.k + m,
            Pheromone::Legs => row + m,
        }
    }

    /// Cost of the legs into and out of coordinate `j` if it took value `m`, the other
    /// coordinates of `self.tour` unchanged.
    fn around(&self, j: usize, m: usize) -> f64 {
        let prev = if j == 0 { 0 } else { self.tour[j - 1] };
        let into = self.legs[self.row(j, prev) + m];
        let out = if j + 1 == self.d {
            self.last[m]
        } else {
            self.legs[self.row(j + 1, m) + self.tour[j + 1]]
        };
        into + out
    }

    /// First-improvement local search on `self.tour` (cost `cost`): move one coordinate
    /// one point while that helps, in sweeps over the coordinates in order (each tries
    /// one point down, then one up, and takes the first that lowers the cost), until a
    /// sweep moves nothing, or until the sweep in which the moves reach
    /// [`Acs::move_cap`]. Returns the new cost and the moves tried.
    ///
    /// Only the coordinates that could move are looked at: one whose last look moved
    /// nothing, with it and its two neighbours unchanged since, would move nothing
    /// again. A move makes its coordinate and the one before it due in the next sweep,
    /// the one after it in this sweep. The moves, their order and so the cost's bits are
    /// those of looking at every coordinate in every sweep, and so is the count of
    /// moves tried (a coordinate passed over counts the moves it would have tried).
    ///
    /// # Complexity
    /// O(d + moves) looks (the plain sweeps: O(d × sweeps)), plus O(1) a sweep: at most
    /// d + 3 × (cap + d) looks, since a move makes at most three coordinates due and a
    /// sweep moves each coordinate at most once.
    fn improve(&mut self, mut cost: f64) -> (f64, u64) {
        let (d, k) = (self.d, self.k);
        let valid = |m: usize| u64::from(m > 0) + u64::from(m + 1 < k);
        // The moves a sweep would try if nothing moved.
        let mut all: u64 = self.tour.iter().map(|&m| valid(m)).sum();
        let mut due = std::mem::take(&mut self.due);
        let mut later = std::mem::take(&mut self.later);
        due.clear();
        due.extend(0..d);
        later.clear();
        let mut tried = 0;
        let (mut moves, cap) = (0, Self::move_cap(d, k));
        loop {
            let mut sweep = all;
            let mut improved = false;
            let (mut i, mut after) = (0, None);
            loop {
                // The coordinate after the last move, or else the next one due (every
                // one still due comes after the last looked at).
                let j = match (after.take(), due.get(i).copied()) {
                    (Some(a), q) => {
                        if q == Some(a) {
                            i += 1;
                        }
                        a
                    }
                    (None, Some(q)) => {
                        i += 1;
                        q
                    }
                    (None, None) => break,
                };
                let m = self.tour[j];
                let here = self.around(j, m);
                for (first, next) in [(true, m.wrapping_sub(1)), (false, m + 1)] {
                    if next >= k {
                        continue;
                    }
                    let there = self.around(j, next);
                    if there < here {
                        self.tour[j] = next;
                        cost += there - here;
                        improved = true;
                        moves += 1;
                        if first && valid(m) == 2 {
                            // Moved on its first try: the second was not made.
                            sweep -= 1;
                        }
                        all = all - valid(m) + valid(next);
                        for q in [j.wrapping_sub(1), j] {
                            if q < d && later.last().is_none_or(|&l| l < q) {
                                later.push(q);
                            }
                        }
                        if j + 1 < d {
                            after = Some(j + 1);
                        }
                        break;
                    }
                }
            }
            tried += sweep;
            if !improved || moves >= cap {
                break;
            }
            std::mem::swap(&mut due, &mut later);
            later.clear();
        }
        self.due = due;
        self.later = later;
        (cost, tried)
    }

    /// The moves after which the local search stops at the end of its sweep: 4 × d × k,
    /// four times a walk of every coordinate across its whole grid (never reached on
    /// the paper's runs).
    pub const fn move_cap(d: usize, k: usize) -> usize {
        4usize.saturating_mul(d).saturating_mul(k)
    }

    /// Builds one tour into `self.tour` (with local pheromone updates) and returns its cost.
    fn construct(&mut self, rng: &mut ChaCha8Rng) -> f64 {
        let (k, q0, rho, tau0) = (self.k, self.config.q0, self.config.rho, self.tau0);
        let mut prev = 0;
        let mut cost = 0.0;
        for j in 0..self.d {
            let row = self.row(j, prev);
            let mut total = 0.0;
            let mut arg = 0;
            for m in 0..k {
                let s = self.tau[self.trail(j, row, m)] * self.heuristic[row + m];
                self.scores[m] = s;
                total += s;
                if s > self.scores[arg] {
                    arg = m;
                }
            }
            let q: f64 = rng.random();
            let choice = if q < q0 || !(total > 0.0 && total.is_finite()) {
                arg
            } else {
                let mut u = rng.random::<f64>() * total;
                let mut pick = k - 1;
                for m in 0..k {
                    u -= self.scores[m];
                    if u < 0.0 {
                        pick = m;
                        break;
                    }
                }
                // Never pick a zero-score edge through rounding at the end of the scan.
                if self.scores[pick] > 0.0 { pick } else { arg }
            };
            let e = self.trail(j, row, choice);
            self.tau[e] = (1.0 - rho) * self.tau[e] + rho * tau0;
            cost += self.legs[row + choice];
            self.tour[j] = choice;
            prev = choice;
        }
        cost + self.last[prev]
    }
}

impl<P: LegProblem + ?Sized> Solver<P> for Acs {
    fn iterations(&self) -> usize {
        self.config.iterations
    }

    fn init(&mut self, problem: &P, rng: &mut ChaCha8Rng) -> Result<Step, OptimizerError> {
        let _ = rng; // initialization is deterministic
        self.ready = false;
        let (d, k) = (problem.dimension(), self.config.points);
        check_elements("points × dimension", k, d)?;
        check_elements("ants × dimension", self.config.ants, d)?;
        let (mut lower, mut upper) = (Vec::new(), Vec::new());
        bounds_of(problem, &mut lower, &mut upper)?;
        self.d = d;
        self.k = k;
        self.values.clear();
        for j in 0..d {
            for m in 0..k {
                let v = if m + 1 == k {
                    upper[j]
                } else {
                    lower[j] + (upper[j] - lower[j]) * (m as f64 / (k - 1) as f64)
                };
                self.values.push(v);
            }
        }
        let size = k + (d - 1) * k * k;
        self.legs.clear();
        self.legs.resize(size, 0.0);
        for m in 0..k {
            self.legs[m] = problem.leg_cost(0, None, Some(self.values[m]));
        }
        for j in 1..d {
            for a in 0..k {
                let from = Some(self.values[(j - 1) * k + a]);
                for b in 0..k {
                    let at = self.row(j, a) + b;
                    self.legs[at] = problem.leg_cost(j, from, Some(self.values[j * k + b]));
                }
            }
        }
        self.last.clear();
        self.last
            .extend((0..k).map(|m| problem.leg_cost(d, Some(self.values[(d - 1) * k + m]), None)));
        // η = 1 / leg, with legs below a millionth of the mean leg counted as that much
        // (a zero-length leg would otherwise make η infinite).
        let finite: Vec<f64> = self
            .legs
            .iter()
            .copied()
            .filter(|l| l.is_finite())
            .collect();
        let mean = finite.iter().sum::<f64>() / finite.len().max(1) as f64;
        let floor = if mean > 0.0 && mean.is_finite() {
            (self.config.min_leg_fraction * mean).max(f64::MIN_POSITIVE)
        } else {
            1.0
        };
        let beta = self.config.beta;
        self.heuristic.clear();
        self.heuristic.extend(self.legs.iter().map(|&l| {
            if l.is_finite() {
                (1.0 / l.max(floor)).powf(beta)
            } else {
                0.0
            }
        }));
        // Greedy tour for τ0 (and as the first best so far).
        self.tour.clear();
        self.tour.resize(d, 0);
        // The local search's scratch, at its largest (no allocation while it runs).
        self.due.clear();
        self.due.reserve(d);
        self.later.clear();
        self.later.reserve(d);
        let mut prev = 0;
        let mut greedy = 0.0;
        for j in 0..d {
            let row = self.row(j, prev);
            let mut arg = 0;
            for m in 1..k {
                if self.legs[row + m] < self.legs[row + arg] {
                    arg = m;
                }
            }
            greedy += self.legs[row + arg];
            self.tour[j] = arg;
            prev = arg;
        }
        greedy += self.last[prev];
        self.tau0 = match self.config.tau0 {
            Some(t) => t,
            None if greedy > 0.0 && greedy.is_finite() => 1.0 / ((d + 1) as f64 * greedy),
            None => 1.0,
        };
        let trails = match self.config.pheromone {
            Pheromone::Points => d * k,
            Pheromone::Legs => size,
        };
        self.tau.clear();
        self.tau.resize(trails, self.tau0);
        self.best_tour.clone_from(&self.tour);
        self.best_cost = greedy;
        self.best_position.clear();
        self.best_position.extend(
            self.tour
                .iter()
                .enumerate()
                .map(|(j, &m)| self.values[j * k + m]),
        );
        self.scores.clear();
        self.scores.resize(k, 0.0);
        self.costs.clear();
        self.costs.resize(self.config.ants, 0.0);
        self.ready = true;
        Ok(Step { evaluations: 1 })
    }

    fn next_iter(&mut self, _problem: &P, _t: usize, rng: &mut ChaCha8Rng) -> Step {
        if !self.ready {
            // Not initialized (or the last `init` failed): no colony to run.
            return Step { evaluations: 0 };
        }
        let k = self.k;
        let mut evaluations = self.config.ants as u64;
        for a in 0..self.config.ants {
            let mut cost = self.construct(rng);
            if self.config.local_search {
                let (c, tried) = self.improve(cost);
                cost = c;
                evaluations += tried;
            }
            self.costs[a] = cost;
            if cost < self.best_cost || (self.best_cost.is_nan() && !cost.is_nan()) {
                self.best_cost = cost;
                self.best_tour.copy_from_slice(&self.tour);
            }
        }
        for (j, &m) in self.best_tour.iter().enumerate() {
            self.best_position[j] = self.values[j * k + m];
        }
        // Global update on the best tour so far.
        let (alpha, deposit) = (self.config.alpha, 1.0 / self.best_cost);
        let mut prev = 0;
        for j in 0..self.d {
            let m = self.best_tour[j];
            let e = self.trail(j, self.row(j, prev), m);
            self.tau[e] = (1.0 - alpha) * self.tau[e] + alpha * deposit;
            prev = m;
        }
        Step { evaluations }
    }

    fn best_cost(&self) -> f64 {
        Acs::best_cost(self)
    }

    fn best_position(&self) -> &[f64] {
        Acs::best_position(self)
    }

    fn population_costs(&self) -> &[f64] {
        &self.costs
    }
}

/// Runs the Ant Colony System on `problem` from `seed`.
///
/// # Errors
/// A bad configuration or problem (see [`AcsConfig::validate`] and
/// [`crate::Problem`]).
///
/// # Complexity
/// See [`Acs`]: `O(d·k²)` leg costs once, then `O(ants·d·k)` per iteration.
pub fn acs<P, O>(
    problem: &P,
    config: &AcsConfig,
    seed: u64,
    observer: &mut O,
) -> Result<Outcome, OptimizerError>
where
    P: LegProblem + ?Sized,
    O: Observer + ?Sized,
{
    let mut colony = Acs::new(*config)?;
    run(problem, &mut colony, seed, observer)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::problem::Problem;

    /// Legs |from - to| + a pull towards per-coordinate targets, ends at 0.
    struct Chain(Vec<f64>);

    impl Problem for Chain {
        fn dimension(&self) -> usize {
            self.0.len()
        }
        fn lower_bound(&self, _: usize) -> f64 {
            0.0
        }
        fn upper_bound(&self, _: usize) -> f64 {
            1.0
        }
        fn cost(&self, x: &[f64]) -> f64 {
            self.sum_of_legs(x)
        }
    }

    impl LegProblem for Chain {
        fn leg_cost(&self, leg: usize, from: Option<f64>, to: Option<f64>) -> f64 {
            let pull = to.map_or(0.0, |t| (t - self.0[leg]).abs() * 3.0);
            (from.unwrap_or(0.0) - to.unwrap_or(0.0)).abs() + pull
        }
    }

    /// Exhaustive optimum on the grid of `k` points.
    fn brute(p: &Chain, k: usize) -> f64 {
        let d = p.dimension();
        let mut best = f64::INFINITY;
        let mut idx = vec![0usize; d];
        loop {
            let x: Vec<f64> = idx.iter().map(|&m| m as f64 / (k - 1) as f64).collect();
            best = best.min(p.cost(&x));
            let mut j = 0;
            while j < d {
                idx[j] += 1;
                if idx[j] < k {
                    break;
                }
                idx[j] = 0;
                j += 1;
            }
            if j == d {
                return best;
            }
        }
    }

    #[test]
    fn finds_the_grid_optimum_of_a_small_chain() {
        let p = Chain(vec![0.3, 0.8, 0.1, 0.6]);
        let exact = brute(&p, 6);
        for pheromone in [Pheromone::Points, Pheromone::Legs] {
            for local_search in [false, true] {
                let config = AcsConfig {
                    points: 6,
                    iterations: 60,
                    pheromone,
                    local_search,
                    ..AcsConfig::default()
                };
                let out = acs(&p, &config, 2, &mut ()).unwrap_or_else(|e| panic!("{e}"));
                assert!((out.best_cost - exact).abs() < 1e-12, "{config:?}: {out:?}");
                assert!((p.cost(&out.best_position) - out.best_cost).abs() < 1e-12);
            }
        }
    }

    /// The plain local search, every coordinate looked at in every sweep.
    fn improve_plainly(colony: &mut Acs, mut cost: f64) -> (f64, u64) {
        let mut tried = 0;
        let mut improved = true;
        let mut moves = 0;
        while improved && moves < Acs::move_cap(colony.d, colony.k) {
            improved = false;
            for j in 0..colony.d {
                let m = colony.tour[j];
                let here = colony.around(j, m);
                for next in [m.wrapping_sub(1), m + 1] {
                    if next >= colony.k {
                        continue;
                    }
                    tried += 1;
                    let there = colony.around(j, next);
                    if there < here {
                        colony.tour[j] = next;
                        cost += there - here;
                        improved = true;
                        moves += 1;
                        break;
                    }
                }
            }
        }
        (cost, tried)
    }

    #[test]
    fn the_local_search_moves_as_the_plain_sweeps_do() {
        use rand::Rng;
        let mut rng = <ChaCha8Rng as rand::SeedableRng>::seed_from_u64(3);
        for (d, k) in [(1, 2), (5, 3), (40, 11), (300, 11), (60, 41)] {
            let targets: Vec<f64> = (0..d).map(|_| rng.random::<f64>()).collect();
            let p = Chain(targets);
            let config = AcsConfig {
                points: k,
                ..AcsConfig::default()
            };
            let mut colony = Acs::new(config).unwrap_or_else(|e| panic!("{e}"));
            colony.init(&p, &mut rng).unwrap_or_else(|e| panic!("{e}"));
            for _ in 0..20 {
                let start: Vec<usize> = (0..d).map(|_| rng.random_range(0..k)).collect();
                let mut plain = colony.clone();
                colony.tour.clone_from(&start);
                plain.tour.clone_from(&start);
                let cost = 100.0;
                let (a, tried_a) = colony.improve(cost);
                let (b, tried_b) = improve_plainly(&mut plain, cost);
                assert_eq!(colony.tour, plain.tour, "d {d}, k {k}");
                assert_eq!(a.to_bits(), b.to_bits(), "d {d}, k {k}");
                assert_eq!(tried_a, tried_b, "d {d}, k {k}");
            }
        }
    }

    #[test]
    fn iterating_before_init_does_nothing() {
        let p = Chain(vec![0.5, 0.5]);
        let mut colony = Acs::new(AcsConfig::default()).unwrap_or_else(|e| panic!("{e}"));
        let mut rng = <ChaCha8Rng as rand::SeedableRng>::seed_from_u64(0);
        assert_eq!(colony.next_iter(&p, 1, &mut rng).evaluations, 0);
    }

    #[test]
    fn tau0_follows_dorigo_gambardella() {
        let p = Chain(vec![0.5, 0.5]);
        let mut colony = Acs::new(AcsConfig::default()).unwrap_or_else(|e| panic!("{e}"));
        let mut rng = <ChaCha8Rng as rand::SeedableRng>::seed_from_u64(0);
        colony.init(&p, &mut rng).unwrap_or_else(|e| panic!("{e}"));
        // Greedy: 0.5 (pull 0) then 0.5 then back to 0: legs 0.5, 0, 0.5.
        assert!((colony.best_cost() - 1.0).abs() < 1e-12);
        assert!((colony.tau0() - 1.0 / 3.0).abs() < 1e-12);
        let fixed = AcsConfig {
            tau0: Some(0.25),
            ..AcsConfig::default()
        };
        let mut colony = Acs::new(fixed).unwrap_or_else(|e| panic!("{e}"));
        colony.init(&p, &mut rng).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(colony.tau0(), 0.25);
    }
}
