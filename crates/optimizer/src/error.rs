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
    /// A count is above what a run can hold in memory (see [`MAX_COUNT`],
    /// [`MAX_ITERATIONS`] and [`MAX_ELEMENTS`]).
    #[error("{name} = {value} is too large: at most {max}")]
    TooLarge {
        /// Which setting (or product of settings).
        name: &'static str,
        /// The value given.
        value: usize,
        /// The largest value allowed.
        max: usize,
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

/// The most particles, ants or grid points per coordinate a run takes.
pub const MAX_COUNT: usize = 1 << 20;
/// The most iterations a run takes (observers such as `Trace` keep one entry each).
pub const MAX_ITERATIONS: usize = 1 << 20;
/// The most coordinates a swarm (particles × dimension) or an ACS grid (points ×
/// dimension) may hold: each buffer of that many `f64` is 128 MiB.
pub const MAX_ELEMENTS: usize = 1 << 24;

/// Checks that a count is at least one and at most `max`.
pub(crate) fn check_count_in(
    name: &'static str,
    value: usize,
    max: usize,
) -> Result<(), OptimizerError> {
    if value == 0 {
        Err(OptimizerError::ZeroCount { name })
    } else if value > max {
        Err(OptimizerError::TooLarge { name, value, max })
    } else {
        Ok(())
    }
}

/// Checks that a count is at least one and at most [`MAX_COUNT`].
pub(crate) fn check_count(name: &'static str, value: usize) -> Result<(), OptimizerError> {
    check_count_in(name, value, MAX_COUNT)
}

/// Checks that `count × dimension` coordinates fit in [`MAX_ELEMENTS`].
pub(crate) fn check_elements(
    name: &'static str,
    count: usize,
    dimension: usize,
) -> Result<(), OptimizerError> {
    let value = count.saturating_mul(dimension);
    if value > MAX_ELEMENTS {
        Err(OptimizerError::TooLarge {
            name,
            value,
            max: MAX_ELEMENTS,
        })
    } else {
        Ok(())
    }
}
