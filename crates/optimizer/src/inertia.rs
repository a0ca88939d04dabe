//! Inertia weight schedules of Eq. 1: constant, linear (Eq. 10) and exponential (Eq. 11).

use serde::{Deserialize, Serialize};

use crate::error::{OptimizerError, check_range};

/// The paper's constant inertia weight ω1.
pub const PAPER_W: f64 = 0.28;
/// Our assumed ω_min for the linear and exponential schedules (the paper gives none).
pub const DEFAULT_W_MIN: f64 = 0.1;
/// Our assumed ω_max for the linear and exponential schedules (the paper gives none).
pub const DEFAULT_W_MAX: f64 = 0.9;

/// How the inertia weight ω of Eq. 1 varies with the iteration `t = 1, ..., iter_max`.
///
/// The paper gives ω1 = 0.28 but no ω_min or ω_max; [`DEFAULT_W_MIN`] = 0.1 and
/// [`DEFAULT_W_MAX`] = 0.9 are our assumption: 0.9 is Shi and Eberhart's classic upper
/// weight, the range brackets ω1, and on the paper's nine-link corridor it brings every
/// one of 30 seeds to the exact optimum with both schedules (`docs/optimizer-choices.md`
/// in the repository has the alternatives measured).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Inertia {
    /// ω = `w` every iteration (the paper's ω1 = 0.28).
    Constant {
        /// The weight.
        w: f64,
    },
    /// Eq. 10 exactly as printed: ω = ω_min + (ω_max − ω_min) t / iter_max, which *grows*
    /// (ω_min > ω_max is allowed and reverses it: the classic linearly decreasing weight)
    /// from near ω_min to ω_max.
    Linear {
        /// ω_min.
        w_min: f64,
        /// ω_max.
        w_max: f64,
    },
    /// Eq. 11: ω = ω_min (ω_max / ω_min)^(1 / (1 + 10 t / iter_max)), which falls from
    /// near ω_max to ω_min (ω_max / ω_min)^(1/11).
    Exponential {
        /// ω_min (positive).
        w_min: f64,
        /// ω_max.
        w_max: f64,
    },
}

impl Default for Inertia {
    /// The paper's constant ω1 = 0.28.
    fn default() -> Self {
        Inertia::Constant { w: PAPER_W }
    }
}

impl Inertia {
    /// Eq. 10 with our default ω_min and ω_max.
    pub const fn linear() -> Self {
        Inertia::Linear {
            w_min: DEFAULT_W_MIN,
            w_max: DEFAULT_W_MAX,
        }
    }

    /// Eq. 11 with our default ω_min and ω_max.
    pub const fn exponential() -> Self {
        Inertia::Exponential {
            w_min: DEFAULT_W_MIN,
            w_max: DEFAULT_W_MAX,
        }
    }

    /// The weight at iteration `t` of `iter_max` (`t` is 1-based, as in the paper's
    /// flowchart; `iter_max = 0` is read as 1).
    pub fn weight(&self, t: usize, iter_max: usize) -> f64 {
        let frac = t as f64 / iter_max.max(1) as f64;
        match *self {
            Inertia::Constant { w } => w,
            Inertia::Linear { w_min, w_max } => w_min + (w_max - w_min) * frac,
            Inertia::Exponential { w_min, w_max } => {
                w_min * (w_max / w_min).powf(1.0 / (1.0 + 10.0 * frac))
            }
        }
    }

    /// Checks the weights: finite, in `[0, 2]`, and ω_min > 0 for the exponential schedule.
    ///
    /// # Errors
    /// [`OptimizerError::InvalidParameter`] naming the offending weight.
    pub fn validate(&self) -> Result<(), OptimizerError> {
        const EXPECTED: &str = "a finite weight in [0, 2]";
        match *self {
            Inertia::Constant { w } => check_range("w", w, 0.0, 2.0, EXPECTED),
            Inertia::Linear { w_min, w_max } => {
                check_range("w_min", w_min, 0.0, 2.0, EXPECTED)?;
                check_range("w_max", w_max, 0.0, 2.0, EXPECTED)
            }
            Inertia::Exponential { w_min, w_max } => {
                check_range(
                    "w_min",
                    w_min,
                    f64::MIN_POSITIVE,
                    2.0,
                    "a finite weight in (0, 2]",
                )?;
                check_range("w_max", w_max, 0.0, 2.0, EXPECTED)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schedules_follow_eq_10_and_11() {
        let lin = Inertia::Linear {
            w_min: 0.2,
            w_max: 0.6,
        };
        assert_eq!(lin.weight(0, 200), 0.2);
        assert!((lin.weight(100, 200) - 0.4).abs() < 1e-15);
        assert!((lin.weight(200, 200) - 0.6).abs() < 1e-15);
        let exp = Inertia::Exponential {
            w_min: 0.1,
            w_max: 0.9,
        };
        assert!((exp.weight(0, 200) - 0.9).abs() < 1e-15);
        let end = 0.1 * 9.0f64.powf(1.0 / 11.0);
        assert!((exp.weight(200, 200) - end).abs() < 1e-15);
        // Monotone decreasing.
        let mut prev = f64::INFINITY;
        for t in 0..=200 {
            let w = exp.weight(t, 200);
            assert!(w < prev);
            prev = w;
        }
        assert_eq!(Inertia::default().weight(17, 200), PAPER_W);
    }

    #[test]
    fn validation() {
        assert!(Inertia::default().validate().is_ok());
        assert!(Inertia::linear().validate().is_ok());
        assert!(Inertia::exponential().validate().is_ok());
        assert!(Inertia::Constant { w: f64::NAN }.validate().is_err());
        assert!(Inertia::Constant { w: -0.1 }.validate().is_err());
        let bad = Inertia::Exponential {
            w_min: 0.0,
            w_max: 0.9,
        };
        assert!(matches!(
            bad.validate(),
            Err(OptimizerError::InvalidParameter { name: "w_min", .. })
        ));
        let bad = Inertia::Linear {
            w_min: 0.1,
            w_max: f64::INFINITY,
        };
        assert!(bad.validate().is_err());
    }
}
