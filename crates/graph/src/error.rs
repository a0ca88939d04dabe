//! Typed errors of the planning functions.

use rcpso_geometry::Point;
use thiserror::Error;

/// Why a corridor could not be evaluated or optimized.
#[derive(Clone, Debug, PartialEq, Error)]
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
    /// The decomposition is not a consistent cell complex (for example a cell lists a
    /// link that does not exist, or a link bounds more than two cells).
    #[error("inconsistent decomposition: {0}")]
    InvalidDecomposition(String),
}
