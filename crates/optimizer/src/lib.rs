//! Particle swarm optimization (generic PSO, RCPSO, basic PSO) and an Ant Colony System
//! baseline, over box-bounded problems.
//!
//! This crate knows nothing of geometry: a [`Problem`] is a dimension, per-coordinate
//! bounds and a cost; a [`LegProblem`] is a problem whose cost is a sum of legs between
//! consecutive coordinates (what ACS needs for its heuristic). The planning crates make
//! corridors (the path length through free links at parameters `p`) into such problems.
//!
//! # Architecture (argmin style)
//! - a *problem* ([`Problem`], [`LegProblem`], or the ready-made [`FnProblem`]);
//! - *solvers* holding their state and buffers: [`ParticleSwarm`] (configured by a
//!   [`PsoConfig`]: [`PsoConfig::rcpso`] or [`PsoConfig::basic`]) and [`Acs`]
//!   ([`AcsConfig`]), both implementing [`Solver`];
//! - the *executor* [`run`], which seeds one `ChaCha8Rng` from a `u64`, calls the solver
//!   once per iteration and shows every iteration to an *observer* ([`Observer`]: `()`,
//!   any closure, or [`Trace`], which records the convergence curve, the swarm's mean and
//!   standard deviation, the evaluations and the paper's E and D);
//! - the one-call shortcuts [`pso()`] and [`acs()`].
//!
//! ```
//! use rcpso_optimizer::{FnProblem, PsoConfig, Trace, pso};
//! let problem = FnProblem::new(vec![0.0; 2], vec![1.0; 2], |x: &[f64]| {
//!     (x[0] - 0.3).powi(2) + (x[1] - 0.7).powi(2)
//! })?;
//! let mut trace = Trace::default();
//! let outcome = pso(&problem, &PsoConfig::rcpso(), 42, &mut trace)?;
//! assert_eq!(trace.best.len(), 200);
//! assert!(outcome.best_cost < 1e-9);
//! # Ok::<(), rcpso_optimizer::OptimizerError>(())
//! ```
//!
//! # Eq. 1 and the paper's settings
//! `v ← ω·v + c1·r1·(pbest − x) + c2·r2·(gbest − x)`, `x ← x + v`, with 60 particles,
//! 200 iterations, c1 = c2 = 0.2 and ω from an [`Inertia`] schedule: constant 0.28 (ω1),
//! linear (Eq. 10 exactly as printed, so ω *grows*) or exponential (Eq. 11). Details the
//! paper leaves open, and what we chose:
//! - r1 and r2 are drawn once per particle and iteration and shared by all its
//!   coordinates ([`RandomFactors::PerParticle`]): Eq. 1 as printed, where r1 and r2 are
//!   "two random number between 0 and 1" with no coordinate index (the paper's own
//!   MATLAB code is not published). [`RandomFactors::PerCoordinate`] draws a pair per
//!   coordinate instead (Kennedy and Eberhart's reading, and the widely used Python
//!   library's). On the nine-link corridor, over seeds 0..30, the two agree: RCPSO
//!   reaches 439.0011 in 30/30 seeds either way, basic PSO's median is 470.46 per
//!   particle and 469.07 per coordinate (the `report` test prints both). Per coordinate
//!   costs d times the random bytes, which on this corridor are then about a third of
//!   the run time of basic PSO (see Speed). Either way each factor comes from 16 random bits (65,536
//!   equally spaced levels, midpoints): the search only sees r through c·r;
//! - initial positions are uniform in the bounds ("random coding"); initial velocities
//!   are such that `x + v` is uniform too (SPSO 2011);
//! - the optional velocity limit is a fraction of each coordinate's range;
//! - the iteration counter t of Eq. 10 and 11 runs from 1 to iter_max, as in the paper's
//!   flowchart;
//! - the paper's E and D (Eq. 6, 7) are the running mean and population standard
//!   deviation of `L_1..L_t`, with `L_i` the best length so far at iteration `i` (the value
//!   the convergence figures plot).
//!
//! ## ω_min and ω_max (our assumption)
//! The paper gives no ω_min or ω_max for Eq. 10 and 11. We use [`inertia::DEFAULT_W_MIN`]
//! = 0.1 and [`inertia::DEFAULT_W_MAX`] = 0.9 (settable in [`Inertia::Linear`] and
//! [`Inertia::Exponential`]): 0.9 is Shi and Eberhart's classic upper weight, the range
//! brackets the paper's ω1 = 0.28, and on the nine-link corridor it brings every one of 30
//! seeds to the exact optimum with both schedules (so do 0.2–0.4 and 0.1–0.5; the classic
//! 0.4–0.9 leaves some seeds of each schedule at 439.0355).
//!
//! # RCPSO
//! Each iteration: every personal best is crossed with a partner and the child replaces
//! it only if it is strictly better; then Eq. 1; a coordinate that leaves its bounds is
//! re-sampled uniformly inside them (Eq. 9 with the lower bound added:
//! `x = lower + (upper − lower)·rand`, velocity kept); then personal and global bests are
//! updated. Basic PSO is the same without the crossover, with positions clamped to the
//! bounds (velocity kept).
//!
//! ## The crossover (our choice)
//! The paper names "the crossover operator of genetic algorithm" and nothing more. We use
//! **BLX-α with α = 1 (Eshelman & Schaffer 1993), crossing each personal best with the
//! global best** ([`Crossover::default`]); child coordinates beyond a bound are put on the
//! bound. Why:
//! - with c1 = c2 = 0.2 and ω = 0.28 the swarm collapses onto the global best within
//!   about 25 iterations (the paper's basic PSO "premature" convergence); after that only
//!   the crossover moves. BLX-α samples around the segment from a personal best to the
//!   global best, wider than the segment, so its step shrinks as the personal bests close
//!   in on the best but does not collapse before them: a self-adapting local search
//!   around the global best. Operators that stay between the parents (whole arithmetic,
//!   uniform gene exchange) contract and stall;
//! - putting out-of-bounds children on the bound lets personal bests reach the optimum's
//!   active bounds exactly (the nine-link optimum has p4 = 0, p7 = p8 = 1), which
//!   re-sampling alone never does;
//! - measured over seeds 0..30 on the nine-link corridor, median (max) of the best
//!   length: arithmetic/gbest 466.03 (479.20), arithmetic/random pbest 471.67,
//!   uniform/gbest 452.30, uniform/random pbest 456.13, BLX-0.5/gbest 441.73 (453.76),
//!   BLX-0.7/gbest 439.0218 (440.35), **BLX-1/gbest 439.0011 (439.0011: every seed at
//!   the exact optimum)**, BLX-1/random pbest 442.42, BLX-1.5 and BLX-2/gbest 439.0011,
//!   BLX-2/random pbest 439.09. The `report_choices` test in `tests/it/report.rs` prints
//!   this table.
//!
//! [`CrossoverOperator`] and [`CrossoverPartner`] keep the alternatives selectable.
//!
//! # ACS
//! Dorigo & Gambardella's Ant Colony System (1997) on the grid Tan et al. use for MAKLINK
//! corridors: coordinate `j` offers [`AcsConfig::points`] = 11 evenly spaced values
//! (p = 0, 0.1, ..., 1); an ant picks one value per coordinate in order, by the
//! pseudo-random proportional rule (with probability q0 the most attractive `τ·η^β`,
//! otherwise a draw proportional to it), with η = 1 / leg cost; every step applies the
//! local update `τ ← (1 − ρ)τ + ρ·τ0`; after each iteration the best tour so far gets
//! `τ ← (1 − α)τ + α / L_best`. Parameters (D&G's names and values): m = 10 ants, α = 0.1
//! (global decay), β = 2, ρ = 0.1 (local decay), q0 = 0.9, τ0 = 1 / ((dimension + 1) ·
//! L_greedy) with L_greedy the tour that always takes the cheapest next leg; 200
//! iterations. Our choices, all settable in [`AcsConfig`]:
//! - pheromone on the points ([`Pheromone::Points`]: an ant choosing a point on each link,
//!   the trail marks points) rather than on the pairs of consecutive points
//!   ([`Pheromone::Legs`], D&G's TSP graph): with trails on pairs, an ant that leaves the
//!   best tour at one coordinate finds no trail at the next;
//! - every ant's tour is improved by a local search that moves one coordinate one grid
//!   step while that helps ([`AcsConfig::local_search`]), as D&G's ACS-3-opt improves
//!   every ant's tour by 3-opt. Over seeds 0..30 on the nine-link corridor, the grid
//!   optimum 440.2328 is the best of run in 30/30 seeds with it, 7/30 without it (points)
//!   and 5/30 without it on D&G's graph (legs): plain ACS with D&G's parameters stalls one
//!   or two grid steps away (median 440.32 and 443.72);
//! - legs shorter than a millionth of the mean leg count as that much in η (consecutive
//!   links that share an endpoint make zero-length legs).
//!
//! # Reproducibility
//! Every random number of a run comes from `ChaCha8Rng::seed_from_u64(seed)`, drawn in a
//! fixed order, so a seed gives bit-identical results in any thread; many seeds can run
//! in parallel (for example with rayon's `into_par_iter`), each exactly as it would
//! sequentially. Nothing allocates inside the iteration loop: solvers size their buffers
//! in [`Solver::init`] and reuse them across runs.
//!
//! # Speed
//! The target (issue 4): one basic PSO run with the paper's settings on the nine-link
//! corridor at least 100× faster than a widely used Python PSO library's 22 ms for that
//! run, i.e. under 220 µs; the RCPSO run (twice the evaluations) is measured alongside.
//! The `optimizer` criterion bench (`cargo bench -p rcpso-benches --bench optimizer`) on
//! the project's 2-core machine, on the real problem (`rcpso_graph::Corridor` through
//! `rcpso_experiments::problem::CorridorProblem`, what `rcpso plan` optimizes):
//!
//! | run (the paper's settings, nine links) | time | vs 22 ms |
//! |---|---|---|
//! | basic PSO | 197–207 µs | 106–112× |
//! | RCPSO | 436–441 µs | 50× |
//! | basic PSO, r1 and r2 per coordinate | 341 µs | 64× |
//! | RCPSO, r1 and r2 per coordinate | 585 µs | 38× |
//! | the basic run's 12,060 evaluations alone | 105 µs | |
//! | the RCPSO run's 24,060 evaluations alone | 204 µs | |
//!
//! (Criterion's estimate of the mean; on the shared machine, runs of the bench an hour
//! apart differ by up to 5%: the ranges are over such runs.) RCPSO cannot make 220 µs with exact lengths: its
//! evaluations alone take 204 µs.
//!
//! Where a basic run's time goes (`perf`): half is its 120,600 square roots, at the
//! hardware's throughput (about 0.85 ns per f64 root here whether 2, 4 or 8 go at a
//! time: 120,600 independent roots alone take 103 µs), and every cost must be the exact
//! length, to the bit; Eq. 1 over 108,000 coordinates is about 40 µs, the personal-best
//! updates about 15 µs, the ChaCha8 bytes of the factors about 12 µs. Drawing r1 and r2
//! per coordinate takes 432 KB of ChaCha8 output per run instead of 48 KB, about 110 µs
//! more at ChaCha8's 4 GB/s here: roots and random bytes alone then come to about
//! 210 µs, which is why that reading cannot make the target. RCPSO adds the crossover's
//! children (as many evaluations again, and BLX-α's 216 KB of per-coordinate draws).
//!
//! What got there, each step measured (the commit messages have the numbers):
//! - the swarm is stored coordinate after coordinate: each coordinate of the whole swarm
//!   is one contiguous run, so Eq. 1, BLX-α, the personal-best select and the corridor
//!   kernel (`Corridor::lengths_at_columns`, four points per lane group) read particles
//!   as vector lanes, with the global best and the bounds as plain numbers (rows needed
//!   the global best and bounds repeated once per particle, and gathered lanes);
//! - those kernels are compiled for several instruction sets and chosen at run time
//!   (`multiversion`): the swarm's for SSE2, AVX2 and AVX-512 (whose clones also
//!   require Ice Lake's extensions, to keep older AVX-512 processors, which slow down on
//!   512-bit code, on AVX2), the corridor's for SSE2 and AVX2. Every path does the same
//!   IEEE operations in the same order, with no fused multiply-adds, so the same bits on
//!   every x86-64 machine: unit tests compare the dispatched kernels with plain loops bit
//!   for bit, and `cargo xtask reproduce --check` matched once with the clone lists
//!   edited by hand to force the AVX2 clone, then the SSE2 one;
//! - each kernel is one call for the whole swarm, and works through each coordinate's
//!   particles in fixed blocks of 8, then 4, then one by one, copied into arrays: the
//!   compiler turns each block into whole vector instructions at every width, where a
//!   plain loop over 60 particles vectorizes at one width and leaves the rest to scalar
//!   code (4 of 60 with AVX-512, a third of Eq. 1's time);
//! - r1 and r2 per particle, as Eq. 1 prints them (see above);
//! - personal bests: branch-free comparisons into an all-ones or all-zeros mask per
//!   particle, then a bitwise select, or a plain copy when every particle improved (half
//!   of a basic run's iterations); the global best: a four-lane minimum, then the first
//!   index holding it;
//! - the population's mean and deviation only for observers that want them
//!   ([`Observer::wants_population`]);
//! - coefficients pre-scaled by 2^-16 (exact) to save a multiplication per factor; the
//!   velocity limit and the clamp are compile-time variants; re-sampling revisits only
//!   the coordinates where a particle left its bounds;
//! - tried and dropped: Eq. 1 fused with the evaluation, block by block of particles,
//!   hoping to overlap its arithmetic with the roots (measured: the two simply add up);
//!   deferring the personal-best select into the next Eq. 1 pass (same bits, 1% slower);
//!   drawing random bytes in pieces between evaluation calls; eight points per lane
//!   group in the corridor kernel (AVX-512 roots are no faster per root than AVX2's).
#![cfg_attr(
    not(test),
    warn(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod acs;
pub mod error;
pub mod executor;
pub mod inertia;
pub mod observer;
pub mod problem;
pub mod pso;

pub use acs::{Acs, AcsConfig, Pheromone, acs};
pub use error::{MAX_COUNT, MAX_ELEMENTS, MAX_ITERATIONS, OptimizerError};
pub use executor::{Outcome, Solver, Step, run};
pub use inertia::Inertia;
pub use observer::{Iteration, Observer, Trace};
pub use problem::{FnProblem, LegProblem, Problem};
pub use pso::{
    Boundary, Crossover, CrossoverOperator, CrossoverPartner, ParticleSwarm, PsoConfig,
    RandomFactors, pso,
};
