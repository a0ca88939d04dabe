//! What the optimizers minimize: a box-bounded cost function, optionally a sum of legs.

use crate::error::OptimizerError;

/// A minimization problem over a box: `dimension` real coordinates, each in
/// `[lower_bound(j), upper_bound(j)]`, and a cost to minimize.
///
/// The particle swarms call [`Problem::cost_columns`] on a whole swarm at once; its
/// default calls [`Problem::cost`] once per point. Implement `cost_columns` yourself when
/// evaluating several points together is faster (for example to let the compiler
/// vectorize across points); it must give exactly what `cost` gives, point by point, or
/// runs stop being reproducible across implementations.
///
/// A cost that is NaN is treated as worse than every other cost.
pub trait Problem {
    /// Number of coordinates (at least 1).
    fn dimension(&self) -> usize;

    /// Lower bound of coordinate `j` (finite, at most [`Problem::upper_bound`]).
    fn lower_bound(&self, j: usize) -> f64;

    /// Upper bound of coordinate `j` (finite, at least [`Problem::lower_bound`]).
    fn upper_bound(&self, j: usize) -> f64;

    /// The cost of the point `x` (`x.len() == self.dimension()`).
    fn cost(&self, x: &[f64]) -> f64;

    /// The costs of many points stored coordinate after coordinate (column-major):
    /// coordinate `j` of point `i` is `columns[j * costs.len() + i]`, and `costs[i]`
    /// receives the cost of point `i`. `point` is scratch space of at least
    /// [`Problem::dimension`] coordinates for implementations that evaluate one point at
    /// a time, as the default does, so that nothing allocates; the swarms pass one.
    ///
    /// The swarms store their particles this way: a coordinate of the whole swarm is one
    /// contiguous run, which vector instructions process several points at a time.
    /// If `columns` does not hold `costs.len() × dimension()` values, or `point` is too
    /// short, no point is well formed: the default sets every cost to +∞.
    ///
    /// # Complexity
    /// The default gathers each point into `point` and makes `costs.len()` calls to
    /// [`Problem::cost`]; it allocates nothing.
    fn cost_columns(&self, columns: &[f64], costs: &mut [f64], point: &mut [f64]) {
        let (n, d) = (costs.len(), self.dimension());
        if columns.len() != n * d || point.len() < d {
            costs.fill(f64::INFINITY);
            return;
        }
        let point = &mut point[..d];
        for (i, c) in costs.iter_mut().enumerate() {
            for (j, coordinate) in point.iter_mut().enumerate() {
                *coordinate = columns[j * n + i];
            }
            *c = self.cost(point);
        }
    }
}

/// A problem whose cost is a sum of legs joining consecutive coordinates, with fixed ends
/// before the first and after the last coordinate:
///
/// ```text
/// cost(x) = leg_cost(0, None, Some(x[0]))
///         + Σ_{i = 1..n-1} leg_cost(i, Some(x[i-1]), Some(x[i]))
///         + leg_cost(n, Some(x[n-1]), None)          with n = dimension()
/// ```
///
/// `None` stands for the fixed end (the start for leg 0, the goal for leg `n`). Leg costs
/// should be non-negative. [`Problem::cost`] must agree with this sum (up to floating-point
/// rounding); [`LegProblem::sum_of_legs`] computes it for implementations that have no
/// faster way. The Ant Colony System ([`crate::acs()`]) needs this structure for its
/// heuristic (the reciprocal of a leg's cost).
pub trait LegProblem: Problem {
    /// The cost of leg `leg` (`0..=dimension()`) from `from` to `to`; `from` is `None`
    /// exactly when `leg == 0` and `to` is `None` exactly when `leg == dimension()`.
    fn leg_cost(&self, leg: usize, from: Option<f64>, to: Option<f64>) -> f64;

    /// The sum of all `dimension() + 1` legs of `x`.
    ///
    /// # Complexity
    /// `dimension() + 1` calls to [`LegProblem::leg_cost`].
    fn sum_of_legs(&self, x: &[f64]) -> f64 {
        let n = x.len();
        if n == 0 {
            return self.leg_cost(0, None, None);
        }
        let mut total = self.leg_cost(0, None, Some(x[0]));
        for i in 1..n {
            total += self.leg_cost(i, Some(x[i - 1]), Some(x[i]));
        }
        total + self.leg_cost(n, Some(x[n - 1]), None)
    }
}

impl<P: Problem + ?Sized> Problem for &P {
    fn dimension(&self) -> usize {
        (**self).dimension()
    }
    fn lower_bound(&self, j: usize) -> f64 {
        (**self).lower_bound(j)
    }
    fn upper_bound(&self, j: usize) -> f64 {
        (**self).upper_bound(j)
    }
    fn cost(&self, x: &[f64]) -> f64 {
        (**self).cost(x)
    }
    fn cost_columns(&self, columns: &[f64], costs: &mut [f64], point: &mut [f64]) {
        (**self).cost_columns(columns, costs, point)
    }
}

impl<P: LegProblem + ?Sized> LegProblem for &P {
    fn leg_cost(&self, leg: usize, from: Option<f64>, to: Option<f64>) -> f64 {
        (**self).leg_cost(leg, from, to)
    }
}

/// A [`Problem`] made of bounds and a closure, for quick experiments and tests.
///
/// ```
/// use rcpso_optimizer::{FnProblem, PsoConfig, pso};
/// let sphere = FnProblem::new(vec![-5.0; 3], vec![5.0; 3], |x: &[f64]| {
///     x.iter().map(|v| v * v).sum::<f64>()
/// })?;
/// let outcome = pso(&sphere, &PsoConfig::rcpso(), 7, &mut ())?;
/// assert!(outcome.best_cost < 1e-6);
/// # Ok::<(), rcpso_optimizer::OptimizerError>(())
/// ```
#[derive(Debug, Clone)]
pub struct FnProblem<F> {
    lower: Vec<f64>,
    upper: Vec<f64>,
    f: F,
}

impl<F: Fn(&[f64]) -> f64> FnProblem<F> {
    /// A problem with the given bounds (same length, finite, `lower <= upper`) and cost.
    ///
    /// # Errors
    /// [`OptimizerError::ZeroDimension`] for empty bounds, [`OptimizerError::InvalidBounds`]
    /// for lengths that differ or bounds that are not finite or not ordered.
    pub fn new(lower: Vec<f64>, upper: Vec<f64>, f: F) -> Result<Self, OptimizerError> {
        if lower.is_empty() && upper.is_empty() {
            return Err(OptimizerError::ZeroDimension);
        }
        if lower.len() != upper.len() {
            let coordinate = lower.len().min(upper.len());
            return Err(OptimizerError::InvalidBounds {
                coordinate,
                lower: lower.get(coordinate).copied().unwrap_or(f64::NAN),
                upper: upper.get(coordinate).copied().unwrap_or(f64::NAN),
            });
        }
        let p = Self { lower, upper, f };
        bounds_of(&p, &mut Vec::new(), &mut Vec::new())?;
        Ok(p)
    }
}

impl<F: Fn(&[f64]) -> f64> Problem for FnProblem<F> {
    fn dimension(&self) -> usize {
        self.lower.len()
    }
    fn lower_bound(&self, j: usize) -> f64 {
        self.lower[j]
    }
    fn upper_bound(&self, j: usize) -> f64 {
        self.upper[j]
    }
    fn cost(&self, x: &[f64]) -> f64 {
        (self.f)(x)
    }
}

/// Reads and checks a problem's bounds into `lower` and `upper` (cleared first).
pub(crate) fn bounds_of<P: Problem + ?Sized>(
    problem: &P,
    lower: &mut Vec<f64>,
    upper: &mut Vec<f64>,
) -> Result<(), OptimizerError> {
    let d = problem.dimension();
    if d == 0 {
        return Err(OptimizerError::ZeroDimension);
    }
    lower.clear();
    upper.clear();
    for j in 0..d {
        let (lo, hi) = (problem.lower_bound(j), problem.upper_bound(j));
        // `!(lo <= hi)` also rejects NaN.
        if !lo.is_finite() || !hi.is_finite() || lo > hi {
            return Err(OptimizerError::InvalidBounds {
                coordinate: j,
                lower: lo,
                upper: hi,
            });
        }
        lower.push(lo);
        upper.push(hi);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fn_problem_rejects_bad_bounds() {
        let f = |_: &[f64]| 0.0;
        assert_eq!(
            FnProblem::new(vec![], vec![], f).err(),
            Some(OptimizerError::ZeroDimension)
        );
        assert!(matches!(
            FnProblem::new(vec![0.0, 2.0], vec![1.0, 1.0], f),
            Err(OptimizerError::InvalidBounds { coordinate: 1, .. })
        ));
        assert!(matches!(
            FnProblem::new(vec![f64::NAN], vec![1.0], f),
            Err(OptimizerError::InvalidBounds { coordinate: 0, .. })
        ));
        assert!(matches!(
            FnProblem::new(vec![0.0], vec![f64::INFINITY], f),
            Err(OptimizerError::InvalidBounds { coordinate: 0, .. })
        ));
        assert!(matches!(
            FnProblem::new(vec![0.0], vec![1.0, 2.0], f),
            Err(OptimizerError::InvalidBounds { coordinate: 1, .. })
        ));
        assert!(FnProblem::new(vec![1.0], vec![1.0], f).is_ok());
    }

    #[test]
    fn default_columns_match_cost() {
        let p = FnProblem::new(vec![0.0; 2], vec![1.0; 2], |x: &[f64]| x[0] * 10.0 + x[1])
            .unwrap_or_else(|e| panic!("{e}"));
        // Points (0.1, 0.4), (0.2, 0.5), (0.3, 0.6), coordinate after coordinate.
        let columns = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6];
        let mut c = [0.0; 3];
        p.cost_columns(&columns, &mut c, &mut [0.0; 2]);
        assert_eq!(
            c,
            [
                p.cost(&[0.1, 0.4]),
                p.cost(&[0.2, 0.5]),
                p.cost(&[0.3, 0.6])
            ]
        );
    }
}
