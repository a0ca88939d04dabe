//! Typed errors for bad problems and bad configurations.

/// Why a run could not start.
///
/// Every check happens before the first cost evaluation; a run that starts never fails.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum OptimizerError {
    /// The problem has no coordinates.
    #[error("the problem has dimension 0")]
    ZeroDimension,
    /// A coordinate's bounds are not finite, or its lower bound exceeds its upper bound.
    #[error("coordinate {coordinate} has invalid bounds [{lower}, {upper}]")]
    InvalidBounds {
        /// Index of the offending coordinate.
        coordinate: usize,
        /// Its lower bound.
        lower: f64,
        /// Its upper bound.
        upper: f64,
    },
    /// A count that must be at least one (particles, ants, iterations) is zero.
    #[error("{name} must be at least 1")]
    ZeroCount {
        /// Which setting.
        name: &'static str,
    },
    /// A real-valued setting is NaN, infinite or outside its allowed range.
    #[error("{name} = {value} is invalid: expected {expected}")]
    InvalidParameter {
        /// Which setting.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The allowed range, in words.
        expected: &'static str,
    },
    /// ACS needs at least two points per coordinate.
    #[error("ACS needs at least 2 points per coordinate, got {points}")]
    TooFewPoints {
        /// The number of points given.
        points: usize,
    },
}

/// Checks that `value` is finite and in `[min, max]`.
pub(crate) fn check_range(
    name: &'static str,
    value: f64,
    min: f64,
    max: f64,
    expected: &'static str,
) -> Result<(), OptimizerError> {
    if value.is_finite() && value >= min && value <= max {
        Ok(())
    } else {
        Err(OptimizerError::InvalidParameter {
            name,
            value,
            expected,
        })
    }
}

/// Checks that a count is at least one.
pub(crate) fn check_count(name: &'static str, value: usize) -> Result<(), OptimizerError> {
    if value == 0 {
        Err(OptimizerError::ZeroCount { name })
    } else {
        Ok(())
    }
}
