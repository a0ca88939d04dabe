//! A test-local nine-link corridor: the reference doc's links of the paper's Dijkstra path,
//! as plain endpoints. The optimizer crate knows nothing of geometry; this is only a cost.

use rcpso_optimizer::{LegProblem, Problem};

/// S, T and the nine free links in path order, oriented as the paper's p (`from`,
/// `to`), from the one home of the reference data.
pub use rcpso_reference::reconstructed::{
    EXACT_OPTIMUM, GOAL, GRID_OPTIMUM, NINE_LINKS as LINKS, START,
};

/// Path length S -> from_i + (to_i - from_i) p_i -> ... -> T.
#[derive(Debug, Clone)]
pub struct Corridor {
    start: [f64; 2],
    goal: [f64; 2],
    from: Vec<[f64; 2]>,
    dir: Vec<[f64; 2]>,
}

impl Corridor {
    /// The paper's nine-link corridor.
    pub fn paper() -> Self {
        Self::new(START, GOAL, &LINKS)
    }

    /// Any corridor.
    pub fn new(start: [f64; 2], goal: [f64; 2], links: &[([f64; 2], [f64; 2])]) -> Self {
        Self {
            start,
            goal,
            from: links.iter().map(|l| l.0).collect(),
            dir: links
                .iter()
                .map(|(f, t)| [t[0] - f[0], t[1] - f[1]])
                .collect(),
        }
    }

    fn point(&self, i: usize, p: f64) -> [f64; 2] {
        [
            self.from[i][0] + self.dir[i][0] * p,
            self.from[i][1] + self.dir[i][1] * p,
        ]
    }
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

impl Problem for Corridor {
    fn dimension(&self) -> usize {
        self.from.len()
    }
    fn lower_bound(&self, _: usize) -> f64 {
        0.0
    }
    fn upper_bound(&self, _: usize) -> f64 {
        1.0
    }
    fn cost(&self, p: &[f64]) -> f64 {
        let mut prev = self.start;
        let mut len = 0.0;
        for (i, &pi) in p.iter().enumerate() {
            let q = self.point(i, pi);
            len += dist(prev, q);
            prev = q;
        }
        len + dist(prev, self.goal)
    }
}

impl LegProblem for Corridor {
    fn leg_cost(&self, leg: usize, from: Option<f64>, to: Option<f64>) -> f64 {
        let a = from.map_or(self.start, |p| self.point(leg - 1, p));
        let b = to.map_or(self.goal, |p| self.point(leg, p));
        dist(a, b)
    }
}
