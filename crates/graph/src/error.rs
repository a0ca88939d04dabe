//! Typed errors of the planning functions.

use rcpso_geometry::Point;
use thiserror::Error;

/// Why a corridor could not be evaluated or optimized.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum CorridorError {
    /// The parameter vector does not have one entry per link.
    #[error("parameter vector has {got} entries, the corridor has {expected} links")]
    Dimension {
        /// The corridor's number of links.
        expected: usize,
        /// The length of the vector given.
        got: usize,
    },
    /// A coordinate of the corridor (start, goal or a link end) is NaN or infinite.
    #[error("corridor has a non-finite coordinate")]
    NonFinite,
}

/// Why a path could not be planned.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum PlanError {
    /// The start or goal point has a NaN or infinite coordinate.
    #[error("start or goal has a non-finite coordinate")]
    NonFinite,
    /// The start lies in no free cell of the decomposition (inside an obstacle or
    /// outside the bounds).
    #[error("start ({}, {}) is not in free space", .0.x, .0.y)]
    StartNotFree(Point),
    /// The goal lies in no free cell of the decomposition.
    #[error("goal ({}, {}) is not in free space", .0.x, .0.y)]
    GoalNotFree(Point),
    /// Start and goal lie in different connected parts of the free space.
    #[error("no collision-free path from start to goal")]
    Unreachable,
    /// The decomposition is not a consistent cell complex.
    #[error("inconsistent decomposition: {0}")]
    InvalidDecomposition(#[from] DecompositionError),
    /// The global search did more work than its budget allows
    /// ([`Navigator::with_max_work`](crate::Navigator::with_max_work)) without reaching
    /// the goal, and stopped.
    #[error(
        "the global search stopped after {work} units of work (cell vertices looked at) without \
         reaching the goal: over the budget of {budget} (max_work)"
    )]
    SearchBudget {
        /// The units done when it stopped (at least `budget`).
        work: u64,
        /// The budget it went over.
        budget: u64,
    },
}

/// What is wrong with a [`Decomposition`](rcpso_geometry::Decomposition) that is not a
/// consistent cell complex (MAKLINK never produces one; a hand-built or edited one may
/// be).
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum DecompositionError {
    /// A cell lists a link index past the end of the decomposition's links.
    #[error("cell {cell} lists link {link}, but there are only {links} links")]
    MissingLink {
        /// The cell's index.
        cell: usize,
        /// The link index it lists.
        link: usize,
        /// How many links the decomposition has.
        links: usize,
    },
    /// A link is listed by more than two cells (a link bounds exactly two).
    #[error("link {link} bounds {} cells ({}), a link bounds at most two", .cells.len(), list(.cells))]
    LinkInManyCells {
        /// The link's index.
        link: usize,
        /// The cells that list it, in index order.
        cells: Vec<usize>,
    },
    /// The view cones from a point through the cells did not stop within their budget,
    /// so the cells are not convex or overlap.
    #[error(
        "view cones from ({}, {}) did not stop after {cones} cones: the cells are not convex or overlap",
        .from.x, .from.y
    )]
    RunawayExpansion {
        /// Where the cones started.
        from: Point,
        /// How many cones had been pushed.
        cones: usize,
    },
    /// A straight piece of the shortest path, found visible, cannot be followed through
    /// the cells.
    #[error(
        "the path piece from ({}, {}) to ({}, {}) cannot be traced through the cells",
        .from.x, .from.y, .to.x, .to.y
    )]
    UntraceablePiece {
        /// The piece's first point.
        from: Point,
        /// The piece's last point.
        to: Point,
    },
}

/// `1, 5, 7`.
fn list(items: &[usize]) -> String {
    items
        .iter()
        .map(usize::to_string)
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decomposition_errors_say_what_and_where() {
        let e = PlanError::from(DecompositionError::MissingLink {
            cell: 3,
            link: 9,
            links: 4,
        });
        assert_eq!(
            e.to_string(),
            "inconsistent decomposition: cell 3 lists link 9, but there are only 4 links"
        );
        let e = DecompositionError::LinkInManyCells {
            link: 2,
            cells: vec![0, 1, 5],
        };
        assert_eq!(
            e.to_string(),
            "link 2 bounds 3 cells (0, 1, 5), a link bounds at most two"
        );
        let e = DecompositionError::UntraceablePiece {
            from: Point::new(1.0, 2.5),
            to: Point::new(-3.0, 4.0),
        };
        assert_eq!(
            e.to_string(),
            "the path piece from (1, 2.5) to (-3, 4) cannot be traced through the cells"
        );
        let e = PlanError::SearchBudget {
            work: 1_000_000_007,
            budget: 1_000_000_000,
        };
        assert_eq!(
            e.to_string(),
            "the global search stopped after 1000000007 units of work (cell vertices looked at) \
             without reaching the goal: over the budget of 1000000000 (max_work)"
        );
        let e = DecompositionError::RunawayExpansion {
            from: Point::new(0.5, 0.0),
            cones: 65536,
        };
        assert_eq!(
            e.to_string(),
            "view cones from (0.5, 0) did not stop after 65536 cones: the cells are not convex or overlap"
        );
    }
}
