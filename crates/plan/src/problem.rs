//! A corridor as an optimizer problem: the bridge between `rcpso-graph` and
//! `rcpso-optimizer`, which know nothing of each other.

use rcpso_geometry::Point;
use rcpso_graph::Corridor;
use rcpso_optimizer::{LegProblem, Problem};

/// The path length through a corridor as a function of `p ∈ [0, 1]^k` (Eq. 3–5).
#[derive(Clone, Copy, Debug)]
pub struct CorridorProblem<'a> {
    corridor: &'a Corridor,
}

impl<'a> CorridorProblem<'a> {
    /// The problem of `corridor`.
    pub fn new(corridor: &'a Corridor) -> Self {
        CorridorProblem { corridor }
    }

    /// The end of leg `leg` that is fixed or on a link: the start before link 0, the goal
    /// after the last link.
    fn end(&self, link: Option<usize>, p: Option<f64>, fixed: Point) -> Point {
        match (link, p) {
            (Some(i), Some(p)) => {
                let (a, b) = self.corridor.links[i];
                a + (b - a) * p
            }
            _ => fixed,
        }
    }
}

impl Problem for CorridorProblem<'_> {
    fn dimension(&self) -> usize {
        self.corridor.dimension()
    }

    fn lower_bound(&self, _: usize) -> f64 {
        0.0
    }

    fn upper_bound(&self, _: usize) -> f64 {
        1.0
    }

    fn cost(&self, x: &[f64]) -> f64 {
        // The optimizers always pass `dimension()` coordinates; anything else is no path.
        self.corridor.length_at(x).unwrap_or(f64::INFINITY)
    }

    /// [`Corridor::lengths_at_columns`]: the dimension checked once per batch, then
    /// several points at a time in vector instructions, bit for bit what `cost` gives.
    fn cost_columns(&self, columns: &[f64], costs: &mut [f64], _point: &mut [f64]) {
        if self.corridor.lengths_at_columns(columns, costs).is_err() {
            // Not `costs.len()` points of `dimension()` coordinates: no path, as `cost`
            // says of a point of the wrong dimension.
            costs.fill(f64::INFINITY);
        }
    }
}

impl LegProblem for CorridorProblem<'_> {
    fn leg_cost(&self, leg: usize, from: Option<f64>, to: Option<f64>) -> f64 {
        let k = self.corridor.dimension();
        let a = self.end(leg.checked_sub(1), from, self.corridor.start);
        let b = self.end((leg < k).then_some(leg), to, self.corridor.goal);
        nalgebra::distance(&a, &b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn legs_add_up_to_the_cost() {
        let corridor = Corridor::new(
            Point::new(0.0, 0.0),
            Point::new(10.0, 0.0),
            vec![
                (Point::new(3.0, -2.0), Point::new(3.0, 2.0)),
                (Point::new(6.0, -1.0), Point::new(7.0, 3.0)),
            ],
        );
        let problem = CorridorProblem::new(&corridor);
        for x in [[0.0, 0.0], [0.25, 0.9], [1.0, 0.5]] {
            let cost = problem.cost(&x);
            assert!((problem.sum_of_legs(&x) - cost).abs() < 1e-12);
            assert_eq!(cost, corridor.length_at(&x).unwrap());
        }
        assert_eq!(problem.cost(&[0.5]), f64::INFINITY);
        // Five points, coordinate after coordinate.
        let columns = [0.0, 0.25, 1.0, 0.3, 0.7, 0.0, 0.9, 0.5, 0.1, 0.2];
        let mut costs = [0.0; 5];
        problem.cost_columns(&columns, &mut costs, &mut [0.0; 2]);
        for (i, c) in costs.into_iter().enumerate() {
            let x = [columns[i], columns[5 + i]];
            assert_eq!(c.to_bits(), problem.cost(&x).to_bits());
        }
        problem.cost_columns(&columns[..9], &mut costs, &mut [0.0; 2]);
        assert_eq!(costs, [f64::INFINITY; 5]);
    }
}
