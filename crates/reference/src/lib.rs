//! The RCPSO paper's published numbers and the values reconstructed from them, in one
//! place: what every reproduction must keep.
//!
//! Two kinds of value, kept apart:
//! - [`published`]: what the paper prints (Tables I and II, the stabilisation iterations
//!   of Figs. 5–8), to the digits it prints them;
//! - [`reconstructed`]: what those numbers pin down and the paper does not give (its nine
//!   free links in path order and orientation, the 25 links of the complete graph, the
//!   exact corridor optimum, the grid optimum, the global optimum), checked independently
//!   to 4 decimals.
//!
//! Plain data (`[f64; 2]` points), no dependencies, so that every crate's tests and the
//! benches can use it, the optimizer's included (which knows nothing of geometry).
//! A regression test that guards one published number may still state that number itself,
//! where stating it is the point of the test; it says so.

/// A point as `[x, y]`.
pub type Xy = [f64; 2];

/// A free link as `(from, to)`: p = 0 at `from`, p = 1 at `to`.
pub type Link = (Xy, Xy);

/// What the paper prints.
pub mod published {
    /// A row of the paper's Table I or II: the printed length and p vector.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Row {
        /// The row's name as the paper prints it.
        pub name: &'static str,
        /// The printed length (m).
        pub length: f64,
        /// The printed p vector (3 decimals).
        pub p: [f64; 9],
    }

    /// Table I: RCPSO under ω1 (constant 0.28), ω2 (linear, Eq. 10), ω3 (exponential,
    /// Eq. 11).
    pub const TABLE_I: [Row; 3] = [
        Row {
            name: "ω1",
            length: 439.249,
            p: [0.237, 0.143, 0.018, 0.0, 0.489, 0.445, 0.999, 1.0, 0.646],
        },
        Row {
            name: "ω2",
            length: 439.486,
            p: [0.254, 0.164, 0.029, 0.0, 0.498, 0.441, 0.999, 0.997, 0.636],
        },
        Row {
            name: "ω3",
            length: 439.824,
            p: [0.279, 0.182, 0.071, 0.007, 0.549, 0.457, 0.999, 1.0, 0.664],
        },
    ];

    /// Table II: Dijkstra, basic PSO, ACS (from the paper's reference \[18\]) and RCPSO.
    pub const TABLE_II: [Row; 4] = [
        Row {
            name: "Dijkstra",
            length: 507.692,
            p: [0.5; 9],
        },
        Row {
            name: "Basic PSO",
            length: 460.180,
            p: [
                0.330, 0.247, 0.182, 0.555, 0.364, 0.229, 0.458, 0.865, 0.609,
            ],
        },
        Row {
            name: "ACS",
            length: 440.233,
            p: [0.2, 0.1, 0.0, 0.0, 0.5, 0.5, 0.0, 1.0, 0.7],
        },
        Row {
            name: "RCPSO",
            length: 439.248,
            p: [0.237, 0.143, 0.018, 0.0, 0.489, 0.445, 1.0, 1.0, 0.646],
        },
    ];

    /// The Dijkstra path's length, as Table II prints it.
    pub const DIJKSTRA: f64 = TABLE_II[0].length;
    /// Basic PSO's best length (Table II).
    pub const BASIC_PSO: f64 = TABLE_II[1].length;
    /// ACS's best length (Table II).
    pub const ACS: f64 = TABLE_II[2].length;
    /// RCPSO's best length (Table II).
    pub const RCPSO: f64 = TABLE_II[3].length;
    /// RCPSO's length as the abstract rounds it: 439.25 m.
    pub const RCPSO_ABSTRACT: f64 = 439.25;

    /// The iteration around which the paper says each curve becomes stable (Figs. 6 and 7).
    pub mod stable {
        /// RCPSO, ω1: "around the fortieth iterations".
        pub const RCPSO_W1: f64 = 40.0;
        /// RCPSO, ω2: "until the iteration of 190".
        pub const RCPSO_W2: f64 = 190.0;
        /// RCPSO, ω3: "about one hundred and fifty iterations".
        pub const RCPSO_W3: f64 = 150.0;
        /// ACS: "about 140 iterations".
        pub const ACS: f64 = 140.0;
        /// Basic PSO: "about 25-th".
        pub const BASIC_PSO: f64 = 25.0;
    }
}

/// What the published numbers pin down: the paper's map, its links and optima.
pub mod reconstructed {
    use super::{Link, Xy};

    /// S, the start.
    pub const START: Xy = [15.0, 335.0];
    /// T, the target.
    pub const GOAL: Xy = [315.0, 35.0];
    /// The workspace's bounds (not stated by the paper; every number here is the same for
    /// any square from 350 to 400): `[min, max]`.
    pub const BOUNDS: [Xy; 2] = [[0.0, 0.0], [360.0, 360.0]];

    /// The nine free links of the paper's Dijkstra path, in path order, oriented as the
    /// paper's p: the point on link i is `from_i + (to_i - from_i) * p_i`.
    pub const NINE_LINKS: [Link; 9] = [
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

    /// The other 16 links of the complete graph (the nine pinned, the rest shortest first
    /// by the MAKLINK rule, bounds [`BOUNDS`]), each as one undirected segment.
    pub const OTHER_LINKS: [Link; 16] = [
        ([0.0, 151.0], [40.0, 151.0]),
        ([0.0, 288.0], [40.0, 288.0]),
        ([183.0, 106.0], [190.0, 150.0]),
        ([183.0, 0.0], [183.0, 45.0]),
        ([90.0, 0.0], [90.0, 45.0]),
        ([123.0, 163.0], [170.0, 170.0]),
        ([238.0, 311.0], [238.0, 360.0]),
        ([66.0, 288.0], [115.0, 275.0]),
        ([66.0, 151.0], [90.0, 106.0]),
        ([66.0, 151.0], [123.0, 163.0]),
        ([212.0, 248.0], [258.0, 205.0]),
        ([296.0, 137.0], [360.0, 137.0]),
        ([296.0, 111.0], [360.0, 111.0]),
        ([258.0, 205.0], [274.0, 268.0]),
        ([66.0, 151.0], [95.0, 214.0]),
        ([274.0, 268.0], [360.0, 268.0]),
    ];

    /// How many links the MAKLINK rule gives with the nine pinned: 25.
    pub const LINKS_PINNED: usize = NINE_LINKS.len() + OTHER_LINKS.len();
    /// How many links the MAKLINK rule gives with nothing pinned.
    pub const LINKS_UNPINNED: usize = 23;

    /// The Dijkstra path through the nine links' midpoints (507.692 in Table II).
    pub const DIJKSTRA_LENGTH: f64 = 507.6919;
    /// The Dijkstra path's length through midpoints with nothing pinned (it runs the
    /// lower way).
    pub const DIJKSTRA_UNPINNED_LENGTH: f64 = 485.084;
    /// The exact optimum over the nine links (a convex problem).
    pub const EXACT_OPTIMUM: f64 = 439.0011;
    /// Where the exact optimum lies, to 5 decimals.
    pub const EXACT_P: [f64; 9] = [
        0.23545, 0.14151, 0.01802, 0.0, 0.52153, 0.46429, 1.0, 1.0, 0.66183,
    ];
    /// The best path on the 0.1 grid of p (11 points per link, what ACS searches): the
    /// published ACS result, with link 7 read the other way.
    pub const GRID_OPTIMUM: f64 = 440.2328;
    /// Where the grid optimum lies.
    pub const GRID_P: [f64; 9] = [0.2, 0.1, 0.0, 0.0, 0.5, 0.5, 1.0, 1.0, 0.7];
    /// The global optimum in the free space, round the other side of O2.
    pub const GLOBAL_OPTIMUM: f64 = 437.7698;
    /// The global optimum's path.
    pub const GLOBAL_PATH: [Xy; 5] = [START, [66.0, 288.0], [95.0, 214.0], [123.0, 163.0], GOAL];
    /// The tolerance the reference values are checked to: they are given to 4 decimals.
    pub const TOLERANCE: f64 = 1e-4;
}

#[cfg(test)]
mod tests {
    use super::reconstructed::*;

    fn length(points: &[[f64; 2]]) -> f64 {
        points
            .windows(2)
            .map(|w| ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt())
            .sum()
    }

    fn at(p: &[f64; 9]) -> f64 {
        let mut points = [[0.0; 2]; 11];
        points[0] = START;
        points[10] = GOAL;
        for (i, ((a, b), p)) in NINE_LINKS.iter().zip(p).enumerate() {
            points[i + 1] = [a[0] + (b[0] - a[0]) * p, a[1] + (b[1] - a[1]) * p];
        }
        length(&points)
    }

    /// The values agree with each other: the midpoints give the Dijkstra length, the
    /// optima's p vectors give the optima, the global path its length.
    #[test]
    fn values_are_consistent() {
        assert!((at(&[0.5; 9]) - DIJKSTRA_LENGTH).abs() < TOLERANCE);
        assert!((at(&EXACT_P) - EXACT_OPTIMUM).abs() < TOLERANCE);
        assert!((at(&GRID_P) - GRID_OPTIMUM).abs() < TOLERANCE);
        assert!((length(&GLOBAL_PATH) - GLOBAL_OPTIMUM).abs() < TOLERANCE);
        const { assert!(GLOBAL_OPTIMUM < EXACT_OPTIMUM) };
        const { assert!(EXACT_OPTIMUM < super::published::RCPSO) };
    }
}
