//! The settings of a particle swarm run: [`PsoConfig`] and its parts, checked by
//! [`PsoConfig::validate`].

use serde::{Deserialize, Serialize};

use crate::error::{MAX_ITERATIONS, OptimizerError, check_count, check_count_in, check_range};
use crate::inertia::Inertia;

/// What happens to a coordinate that Eq. 1 moves outside its bounds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Boundary {
    /// Put it on the nearest bound (basic PSO). The velocity is kept.
    Clamp,
    /// Re-sample it uniformly inside its bounds: `x = lower + (upper − lower) · rand`
    /// (Eq. 9 with the lower bound added; RCPSO). The velocity is kept.
    Resample,
}

/// How many random factors r1, r2 Eq. 1 draws, each from 16 random bits (65,536 levels).
/// The paper says only "r1 and r2 are two random numbers between 0 and 1".
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RandomFactors {
    /// One pair per particle and iteration, shared by all its coordinates: Eq. 1 as
    /// printed, r1 and r2 without a coordinate index (the paper's settings).
    #[default]
    PerParticle,
    /// A pair per particle and coordinate: Kennedy and Eberhart's reading, and what the
    /// widely used Python library the speed target compares with does. `d` times the
    /// random bytes.
    PerCoordinate,
}

/// The GA crossover operator RCPSO applies to every personal best each iteration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum CrossoverOperator {
    /// Whole arithmetic crossover: `child = λ·pbest + (1 − λ)·partner`, one
    /// `λ ~ U(0, 1)` per child.
    Arithmetic,
    /// Uniform crossover: each coordinate from the partner with probability 1/2.
    Uniform,
    /// BLX-α (Eshelman & Schaffer 1993): coordinate `j` of the child is uniform in
    /// `[min − α·I, max + α·I]` where `min`, `max` are the parents' coordinates and
    /// `I = max − min`; a child coordinate beyond a bound is put on that bound.
    Blend {
        /// α ≥ 0 (0.5 is the classic choice).
        alpha: f64,
    },
}

/// Whom a personal best is crossed with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CrossoverPartner {
    /// The global best.
    GlobalBest,
    /// Another particle's personal best, chosen uniformly (the global best's particle
    /// included; the particle itself excluded).
    RandomPersonalBest,
}

/// RCPSO's crossover of personal bests: the child replaces the personal best only if it
/// costs strictly less.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Crossover {
    /// The operator.
    pub operator: CrossoverOperator,
    /// The partner.
    pub partner: CrossoverPartner,
}

impl Default for Crossover {
    /// Our choice for RCPSO; see the crate documentation for why.
    fn default() -> Self {
        Crossover {
            operator: CrossoverOperator::Blend { alpha: 1.0 },
            partner: CrossoverPartner::GlobalBest,
        }
    }
}

/// Settings of a particle swarm run. [`PsoConfig::rcpso`] and [`PsoConfig::basic`] give
/// the paper's two variants with the paper's settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PsoConfig {
    /// Swarm size n (paper: 60).
    pub particles: usize,
    /// iter_max (paper: 200).
    pub iterations: usize,
    /// Cognitive coefficient c1 (paper: 0.2).
    pub c1: f64,
    /// Social coefficient c2 (paper: 0.2).
    pub c2: f64,
    /// Inertia schedule (paper: constant 0.28, also linear and exponential).
    pub inertia: Inertia,
    /// Optional velocity limit, as a fraction of each coordinate's range:
    /// `|v_j| ≤ limit · (upper_j − lower_j)`. The paper uses none.
    pub velocity_limit: Option<f64>,
    /// Out-of-bounds handling.
    pub boundary: Boundary,
    /// How many random factors r1, r2 each iteration draws.
    #[serde(default)]
    pub random_factors: RandomFactors,
    /// Crossover of personal bests (RCPSO), or none (basic PSO).
    pub crossover: Option<Crossover>,
}

impl Default for PsoConfig {
    /// [`PsoConfig::rcpso`].
    fn default() -> Self {
        Self::rcpso()
    }
}

impl PsoConfig {
    /// RCPSO with the paper's settings: 60 particles, 200 iterations, c1 = c2 = 0.2,
    /// constant ω = 0.28, re-sampling at the bounds, [`Crossover::default`].
    pub const fn rcpso() -> Self {
        PsoConfig {
            particles: 60,
            iterations: 200,
            c1: 0.2,
            c2: 0.2,
            inertia: Inertia::Constant {
                w: crate::inertia::PAPER_W,
            },
            velocity_limit: None,
            boundary: Boundary::Resample,
            random_factors: RandomFactors::PerParticle,
            crossover: Some(Crossover {
                operator: CrossoverOperator::Blend { alpha: 1.0 },
                partner: CrossoverPartner::GlobalBest,
            }),
        }
    }

    /// Basic PSO with the same settings: no crossover, positions clamped to the bounds.
    pub const fn basic() -> Self {
        let mut c = Self::rcpso();
        c.boundary = Boundary::Clamp;
        c.crossover = None;
        c
    }

    /// Checks every setting.
    ///
    /// # Errors
    /// [`OptimizerError::ZeroCount`] for zero particles or iterations,
    /// [`OptimizerError::InvalidParameter`] for a coefficient, weight, velocity limit or
    /// α that is not finite or out of range.
    pub fn validate(&self) -> Result<(), OptimizerError> {
        check_count("particles", self.particles)?;
        check_count_in("iterations", self.iterations, MAX_ITERATIONS)?;
        check_range("c1", self.c1, 0.0, 10.0, "a finite value in [0, 10]")?;
        check_range("c2", self.c2, 0.0, 10.0, "a finite value in [0, 10]")?;
        self.inertia.validate()?;
        if let Some(limit) = self.velocity_limit {
            check_range(
                "velocity_limit",
                limit,
                f64::MIN_POSITIVE,
                f64::MAX,
                "a finite positive fraction of the range",
            )?;
        }
        if let Some(Crossover {
            operator: CrossoverOperator::Blend { alpha },
            ..
        }) = self.crossover
        {
            check_range("alpha", alpha, 0.0, 10.0, "a finite value in [0, 10]")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn configs_serialize() {
        fn is_serde<T: Serialize + for<'de> Deserialize<'de>>() {}
        is_serde::<PsoConfig>();
        is_serde::<crate::executor::Outcome>();
        is_serde::<crate::observer::Trace>();
        is_serde::<crate::acs::AcsConfig>();
    }
}
