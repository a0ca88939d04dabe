//! A test-local nine-link corridor: the reference doc's links of the paper's Dijkstra path,
//! as plain endpoints. The optimizer crate knows nothing of geometry; this is only a cost.

use rcpso_optimizer::{LegProblem, Problem};

/// S, the start.
pub const START: [f64; 2] = [15.0, 335.0];
/// T, the target.
pub const GOAL: [f64; 2] = [315.0, 35.0];
/// The nine free links in path order, oriented as the paper's p (`from`, `to`).
pub const LINKS: [([f64; 2], [f64; 2]); 9] = [
    ([40.0, 288.0], [238.0, 311.0]),
    ([66.0, 288.0], [238.0, 311.0]),
    ([115.0, 275.0], [238.0, 311.0]),
    ([170.0, 245.0], [212.0, 248.0]),
    ([212.0, 248.0], [170.0, 170.0]),
    ([234.0, 190.0], [170.0, 170.0]),
    ([234.0, 190.0], [210.0, 170.0]),
    ([183.0, 106.0], [234.0, 111.0]),
    ([183.0, 45.0], [296.0, 111.0]),
];
/// Exact optimum over these links (reference doc).
pub const EXACT_OPTIMUM: f64 = 439.0011;
/// Best path on the 0.1 grid (reference doc).
pub const GRID_OPTIMUM: f64 = 440.2328;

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
