//! Particle swarm optimization (Eq. 1) with the paper's two variants: RCPSO and basic PSO.

use multiversion::multiversion;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::{
    MAX_ITERATIONS, OptimizerError, check_count, check_count_in, check_elements, check_range,
};
use crate::executor::{Outcome, Solver, Step, run};
use crate::inertia::Inertia;
use crate::observer::Observer;
use crate::problem::{Problem, bounds_of};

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

/// Entry `i` of each of the `d` columns of `n` entries in `data` (nothing if `i ≥ n`).
fn column_entries(data: &[f64], n: usize, d: usize, i: usize) -> impl Iterator<Item = f64> + '_ {
    let count = if i < n { d } else { 0 };
    data.iter().skip(i).step_by(n.max(1)).take(count).copied()
}

/// `a` is a better cost than `b` (NaN is worse than everything).
#[inline]
fn better(a: f64, b: f64) -> bool {
    a < b || (b.is_nan() && !a.is_nan())
}

/// The random factors r1, r2 of Eq. 1 come from 16 random bits each (65,536 equally
/// spaced levels, midpoints): a quarter of the random bytes of 53-bit draws, which would
/// otherwise dominate the run time, and no measurable effect on the search.
#[inline(always)]
fn unit16(bits: u16) -> f64 {
    level(bits) * UNIT16
}

/// The spacing of [`unit16`]'s levels, 2^-16.
const UNIT16: f64 = 1.0 / 65536.0;

/// `unit16(bits) / UNIT16`. Since multiplying by a power of two is exact,
/// `(c · UNIT16) · level(bits)` is bit for bit `c · unit16(bits)` (barring subnormals): the
/// hot loops pre-scale their coefficients and save a multiplication per random factor.
#[inline(always)]
fn level(bits: u16) -> f64 {
    f64::from(bits) + 0.5
}

/// A particle swarm: the state and buffers of a [`PsoConfig`] run.
///
/// Positions, velocities and personal bests are stored coordinate after coordinate
/// (column-major: coordinate `j` of particle `i` at `j · particles + i`), so that each
/// coordinate of the whole swarm is one contiguous run that Eq. 1, the crossover and the
/// evaluation ([`Problem::cost_columns`]) process several particles at a time in vector
/// instructions, against the global best and the bounds as plain numbers. All buffers are
/// sized in [`Solver::init`] and reused by later runs.
///
/// # Complexity
/// Per iteration: `n` cost evaluations (basic PSO) or `2n` (RCPSO: the crossover
/// children, then the moved particles), `O(n·d)` other work, and `4·n·d` random bytes
/// for r1 and r2 ([`RandomFactors::PerCoordinate`]) or `4·n`
/// ([`RandomFactors::PerParticle`]); no allocation.
#[derive(Debug, Clone)]
pub struct ParticleSwarm {
    config: PsoConfig,
    n: usize,
    d: usize,
    lower: Vec<f64>,
    upper: Vec<f64>,
    range: Vec<f64>,
    vmax: Vec<f64>,
    x: Vec<f64>,
    v: Vec<f64>,
    cost: Vec<f64>,
    pb: Vec<f64>,
    pb_cost: Vec<f64>,
    gb: Vec<f64>,
    gb_cost: f64,
    child: Vec<f64>,
    child_cost: Vec<f64>,
    /// Which particles [`keep_better`] found better than their personal best: all ones
    /// or all zeros.
    wins: Vec<u64>,
    /// Eq. 1's `c1·r1` and `c2·r2`: one per particle ([`RandomFactors::PerParticle`])
    /// or one per coordinate of the swarm.
    a: Vec<f64>,
    b: Vec<f64>,
    /// Random bits: r1 then r2 of Eq. 1, or the crossover's draws.
    r: Vec<u16>,
    /// Scratch space of one point for [`Problem::cost_columns`].
    point: Vec<f64>,
    /// Which coordinates Eq. 1 moved a particle out of bounds in.
    out: Vec<bool>,
}

impl ParticleSwarm {
    /// A swarm with these settings (checked).
    ///
    /// # Errors
    /// See [`PsoConfig::validate`].
    pub fn new(config: PsoConfig) -> Result<Self, OptimizerError> {
        config.validate()?;
        Ok(Self {
            config,
            n: 0,
            d: 0,
            lower: Vec::new(),
            upper: Vec::new(),
            range: Vec::new(),
            vmax: Vec::new(),
            x: Vec::new(),
            v: Vec::new(),
            cost: Vec::new(),
            pb: Vec::new(),
            pb_cost: Vec::new(),
            gb: Vec::new(),
            gb_cost: f64::NAN,
            child: Vec::new(),
            child_cost: Vec::new(),
            wins: Vec::new(),
            a: Vec::new(),
            b: Vec::new(),
            r: Vec::new(),
            point: Vec::new(),
            out: Vec::new(),
        })
    }

    /// The settings.
    pub fn config(&self) -> &PsoConfig {
        &self.config
    }

    /// Current positions of all particles, stored coordinate after coordinate:
    /// coordinate `j` of particle `i` is at `j · particles + i` (see
    /// [`ParticleSwarm::position`] for one particle).
    pub fn position_columns(&self) -> &[f64] {
        &self.x
    }

    /// Current personal bests of all particles, stored like
    /// [`ParticleSwarm::position_columns`].
    pub fn personal_best_columns(&self) -> &[f64] {
        &self.pb
    }

    /// The costs of the personal bests, particle by particle.
    pub fn personal_best_costs(&self) -> &[f64] {
        &self.pb_cost
    }

    /// The position of particle `i`, coordinate by coordinate (nothing if there is no
    /// particle `i`).
    pub fn position(&self, i: usize) -> impl Iterator<Item = f64> + '_ {
        column_entries(&self.x, self.n, self.d, i)
    }

    /// The personal best of particle `i`, coordinate by coordinate (nothing if there is
    /// no particle `i`).
    pub fn personal_best(&self, i: usize) -> impl Iterator<Item = f64> + '_ {
        column_entries(&self.pb, self.n, self.d, i)
    }

    /// Best cost found so far (NaN before the first run).
    pub fn best_cost(&self) -> f64 {
        self.gb_cost
    }

    /// Where it was found (empty before the first run).
    pub fn best_position(&self) -> &[f64] {
        &self.gb
    }

    /// Sets the global best to the best personal best (ties: lowest index).
    fn refresh_global_best(&mut self) {
        let best = argmin(&self.pb_cost);
        self.gb_cost = self.pb_cost[best];
        for (g, column) in self.gb.iter_mut().zip(self.pb.chunks_exact(self.n)) {
            *g = column[best];
        }
    }

    /// Crosses every personal best with its partner; children that are better replace it.
    fn crossover<P: Problem + ?Sized>(
        &mut self,
        problem: &P,
        cx: Crossover,
        rng: &mut ChaCha8Rng,
    ) -> u64 {
        let (n, d) = (self.n, self.d);
        if let CrossoverOperator::Blend { .. } = cx.operator {
            rng.fill(&mut self.r[..n * d]);
        }
        if let (CrossoverOperator::Blend { alpha }, CrossoverPartner::GlobalBest) =
            (cx.operator, cx.partner)
        {
            self.blend_with_global_best(alpha);
        } else {
            self.cross_particle_by_particle(cx, rng);
        }
        self.evaluate_and_keep(problem, Batch::Children);
        n as u64
    }

    /// Evaluates the crossover's children or the moved particles; those better than
    /// their personal best replace it, and the global best follows.
    fn evaluate_and_keep<P: Problem + ?Sized>(&mut self, problem: &P, batch: Batch) {
        let (points, costs) = match batch {
            Batch::Children => (&self.child, &mut self.child_cost),
            Batch::Positions => (&self.x, &mut self.cost),
        };
        problem.cost_columns(points, costs, &mut self.point);
        let improved = keep_better(
            points,
            costs,
            &mut self.pb,
            &mut self.pb_cost,
            self.gb_cost,
            &mut self.wins,
        );
        if improved {
            self.refresh_global_best();
        }
    }

    /// BLX-α of every personal best with the global best (the default crossover), a
    /// coordinate of the swarm at a time, `u` already in `r[..n·d]`.
    fn blend_with_global_best(&mut self, alpha: f64) {
        let n = self.n;
        // (1 + 2α)·spread·unit16(u), as (1 + 2α)·2^-16·spread·level(u): the same bits.
        let width = (1.0 + 2.0 * alpha) * UNIT16;
        let coordinates = Coordinates {
            gb: &self.gb,
            vmax: &self.vmax,
            lo: &self.lower,
            hi: &self.upper,
        };
        blend(
            alpha,
            width,
            coordinates,
            &self.pb,
            &self.r[..n * self.d],
            &mut self.child,
        );
    }

    /// Every other operator and partner, particle by particle, `u` (BLX-α) already in
    /// `r[..n·d]`, coordinate after coordinate like the positions.
    fn cross_particle_by_particle(&mut self, cx: Crossover, rng: &mut ChaCha8Rng) {
        let (n, d) = (self.n, self.d);
        for i in 0..n {
            // The partner's coordinate j is `from[j · stride + offset]`.
            let (from, stride, offset): (&[f64], usize, usize) = match cx.partner {
                CrossoverPartner::RandomPersonalBest if n > 1 => {
                    let mut k = rng.random_range(0..n - 1);
                    if k >= i {
                        k += 1;
                    }
                    (&self.pb, n, k)
                }
                CrossoverPartner::GlobalBest | CrossoverPartner::RandomPersonalBest => {
                    (&self.gb, 1, 0)
                }
            };
            let (pb, child) = (&self.pb, &mut self.child);
            let genes = (0..d).map(|j| (j * n + i, pb[j * n + i], from[j * stride + offset]));
            match cx.operator {
                CrossoverOperator::Arithmetic => {
                    let lambda: f64 = rng.random();
                    for (k, a, b) in genes {
                        child[k] = lambda * a + (1.0 - lambda) * b;
                    }
                }
                CrossoverOperator::Uniform => {
                    let mut bits = 0u64;
                    for (j, (k, a, b)) in genes.enumerate() {
                        if j % 64 == 0 {
                            bits = rng.random::<u64>();
                        }
                        child[k] = if bits & 1 == 1 { b } else { a };
                        bits >>= 1;
                    }
                }
                CrossoverOperator::Blend { alpha } => {
                    for (j, (k, a, b)) in genes.enumerate() {
                        let (min, spread) = if a <= b { (a, b - a) } else { (b, a - b) };
                        let y =
                            min - alpha * spread + (1.0 + 2.0 * alpha) * spread * unit16(self.r[k]);
                        child[k] = clamp(y, self.lower[j], self.upper[j]);
                    }
                }
            }
        }
    }

    /// Eq. 1 for every particle, then the boundary rule, a coordinate of the swarm at a
    /// time (the compiler packs the particles into vector instructions); re-sampling
    /// revisits only the coordinates where a particle left its bounds.
    fn move_particles(&mut self, t: usize, rng: &mut ChaCha8Rng) {
        let w = self.config.inertia.weight(t, self.config.iterations);
        let n = self.n;
        let draws = self.a.len();
        rng.fill(&mut self.r[..2 * draws]);
        let (r1, r2) = self.r[..2 * draws].split_at(draws);
        let (c1, c2) = (self.config.c1, self.config.c2);
        factors((c1, r1, &mut self.a), (c2, r2, &mut self.b));
        let limited = self.config.velocity_limit.is_some();
        let swarm = Moving {
            x: &mut self.x,
            v: &mut self.v,
            pb: &self.pb,
            a: &self.a,
            b: &self.b,
        };
        let coordinates = Coordinates {
            gb: &self.gb,
            vmax: &self.vmax,
            lo: &self.lower,
            hi: &self.upper,
        };
        let out = &mut self.out;
        match (self.config.boundary, limited) {
            (Boundary::Clamp, false) => eq1::<false, true>(w, swarm, coordinates, out),
            (Boundary::Clamp, true) => eq1::<true, true>(w, swarm, coordinates, out),
            (Boundary::Resample, false) => eq1::<false, false>(w, swarm, coordinates, out),
            (Boundary::Resample, true) => eq1::<true, false>(w, swarm, coordinates, out),
        }
        for (j, x) in self.x.chunks_exact_mut(n).enumerate() {
            if self.out[j] {
                let (lo, hi) = (self.lower[j], self.upper[j]);
                // Particle by particle within the coordinate, coordinates in order: the
                // order of the random stream.
                for xi in x.iter_mut() {
                    if *xi < lo || *xi > hi {
                        *xi = lo + (hi - lo) * rng.random::<f64>();
                    }
                }
            }
        }
    }
}

/// `a[i] = c1 · unit16(r1[i])` and `b[i] = c2 · unit16(r2[i])`, computed as
/// `(c · 2^-16) · level(bits[i])`: the same bits (a multiplication by a power of two is
/// exact), one multiplication fewer. Both arrays in one call (for one factor per
/// particle, a call per array costs about as much as the work), compiled for SSE2, AVX2
/// and AVX-512 and chosen at run time.
#[multiversion(targets("x86_64+avx512f+avx512vl+avx512dq+avx512bw", "x86_64+avx2"))]
fn factors((c1, r1, a): (f64, &[u16], &mut [f64]), (c2, r2, b): (f64, &[u16], &mut [f64])) {
    for (c, bits, out) in [(c1, r1, a), (c2, r2, b)] {
        let scaled = c * UNIT16;
        for (f, &r) in out.iter_mut().zip(bits) {
            *f = scaled * level(r);
        }
    }
}

/// The index of the best of `costs` (not empty; NaN is worse than everything; ties: the
/// lowest index), as a scan with [`better`] from the first would find it.
///
/// The smallest value first, in four interleaved lanes of `if c < m { c } else { m }`
/// (one SSE2 `minpd`, which also skips NaN), then the first index holding it: a scan
/// carries one chain of dependent selects through every cost. Only if nothing is below
/// +∞ (NaN and +∞ costs) does it scan.
fn argmin(costs: &[f64]) -> usize {
    const LANES: usize = 4;
    let mut lanes = [f64::INFINITY; LANES];
    let mut chunks = costs.chunks_exact(LANES);
    for chunk in &mut chunks {
        for (m, &c) in lanes.iter_mut().zip(chunk) {
            *m = if c < *m { c } else { *m };
        }
    }
    let mut least = f64::INFINITY;
    for &c in lanes.iter().chain(chunks.remainder()) {
        least = if c < least { c } else { least };
    }
    if least == f64::INFINITY {
        let mut best = 0;
        for (i, &c) in costs.iter().enumerate() {
            if better(c, costs[best]) {
                best = i;
            }
        }
        return best;
    }
    // `==` also matches -0 with +0, which `better` does not tell apart either: the first
    // of them is what the scan keeps.
    costs.iter().position(|&c| c == least).unwrap_or(0)
}

/// Which points [`ParticleSwarm::evaluate_and_keep`] evaluates.
#[derive(Clone, Copy)]
enum Batch {
    /// The crossover's children.
    Children,
    /// The particles' positions.
    Positions,
}

/// Particles whose cost is better than their personal best's take their position as
/// personal best (`xs` and `pb` coordinate after coordinate, `costs.len()` particles).
/// Returns whether one of them is also better than `gb_cost`.
///
/// Branch-free: the comparisons first, into `wins` (which particles improve is
/// unpredictable, about half of RCPSO's crossover children, and mispredicted branches
/// cost more than the work), then a select per coordinate of the swarm.
fn keep_better(
    xs: &[f64],
    costs: &[f64],
    pb: &mut [f64],
    pb_cost: &mut [f64],
    gb_cost: f64,
    wins: &mut [u64],
) -> bool {
    let (improved, any, all) = compare_costs(costs, pb_cost, gb_cost, wins);
    if all {
        // Half of a basic PSO run's iterations: a plain copy is cheaper than the select.
        pb.copy_from_slice(xs);
    } else if any {
        select(wins, xs, pb);
    }
    improved
}

/// [`keep_better`]'s comparisons: `pb_cost` takes the better of itself and `costs`,
/// `wins` tells which particles won, and the result whether one of them also beats
/// `gb_cost`, whether any won and whether all did. Compiled for SSE2, AVX2 and AVX-512,
/// chosen at run time.
#[multiversion(targets("x86_64+avx512f+avx512vl+avx512dq+avx512bw", "x86_64+avx2"))]
fn compare_costs(
    costs: &[f64],
    pb_cost: &mut [f64],
    gb_cost: f64,
    wins: &mut [u64],
) -> (bool, bool, bool) {
    let n = costs.len();
    let (pb_cost, wins) = (&mut pb_cost[..n], &mut wins[..n]);
    let (mut improved, mut any, mut all) = (false, false, true);
    for i in 0..n {
        let (c, pc) = (costs[i], pb_cost[i]);
        // `better` with non-short-circuit operators.
        let win = (c < pc) | (pc.is_nan() & !c.is_nan());
        let beats_global = (c < gb_cost) | (gb_cost.is_nan() & !c.is_nan());
        pb_cost[i] = if win { c } else { pc };
        wins[i] = u64::from(win).wrapping_neg();
        improved |= win & beats_global;
        any |= win;
        all &= win;
    }
    (improved, any, all)
}

/// `pb[j·n + i] = xs[j·n + i]` for every coordinate `j` where `mask[i]` is all ones,
/// unchanged where it is zero (`n = mask.len()`): a bitwise select, the shape that
/// vectorizes, in blocks like [`eq1_column`]'s. Compiled for SSE2, AVX2 and AVX-512,
/// chosen at run time.
#[multiversion(targets("x86_64+avx512f+avx512vl+avx512dq+avx512bw", "x86_64+avx2"))]
fn select(mask: &[u64], xs: &[f64], pb: &mut [f64]) {
    let n = mask.len();
    let wide = n / WIDE * WIDE;
    let narrow = wide + (n - wide) / NARROW * NARROW;
    for (pb, xs) in pb.chunks_exact_mut(n).zip(xs.chunks_exact(n)) {
        let (pb, xs) = (&mut pb[..n], &xs[..n]);
        let mut start = 0;
        while start < wide {
            let end = start + WIDE;
            select_block::<WIDE>(&mask[start..end], &xs[start..end], &mut pb[start..end]);
            start = end;
        }
        if start < narrow {
            let end = start + NARROW;
            select_block::<NARROW>(&mask[start..end], &xs[start..end], &mut pb[start..end]);
            start = end;
        }
        for i in start..n {
            select_block::<1>(&mask[i..=i], &xs[i..=i], &mut pb[i..=i]);
        }
    }
}

/// [`select`] on a block of `L` particles (every slice `L` long), through arrays like
/// [`eq1_block`].
#[inline(always)]
fn select_block<const L: usize>(mask: &[u64], xs: &[f64], pb: &mut [f64]) {
    let old: [u64; L] = std::array::from_fn(|i| pb[i].to_bits());
    let new: [f64; L] =
        std::array::from_fn(|i| f64::from_bits((xs[i].to_bits() & mask[i]) | (old[i] & !mask[i])));
    pb[..L].copy_from_slice(&new);
}

/// The particles as Eq. 1 moves them, coordinate after coordinate: positions `x` and
/// velocities `v` (updated), personal bests `pb`, and the factors `c1·r1` in `a` and
/// `c2·r2` in `b`, one per particle (the same for all coordinates) or one per coordinate
/// of the swarm.
struct Moving<'a> {
    x: &'a mut [f64],
    v: &'a mut [f64],
    pb: &'a [f64],
    a: &'a [f64],
    b: &'a [f64],
}

/// One value per coordinate: the global best, the velocity limit and the bounds.
#[derive(Clone, Copy)]
struct Coordinates<'a> {
    gb: &'a [f64],
    vmax: &'a [f64],
    lo: &'a [f64],
    hi: &'a [f64],
}

/// Eq. 1 for every particle with inertia `w`, a coordinate of the swarm at a time, the
/// velocity limited to `±vmax` if `LIMITED`, the position clamped to the bounds if
/// `CLAMP`. `out[j]` tells whether a position left coordinate `j`'s bounds (always false
/// if `CLAMP`).
///
/// Compiled for SSE2, AVX2 and AVX-512, chosen at run time by what the processor has:
/// the same operations in the same order, so the same bits. (`multiversion` adds Ice
/// Lake's AVX-512 extensions, VBMI2, GFNI and the rest, to every AVX-512 target, to
/// avoid the older processors that slow down on 512-bit instructions: those, and
/// processors without AVX-512, take the AVX2 clone.)
#[multiversion(targets("x86_64+avx512f+avx512vl+avx512dq+avx512bw", "x86_64+avx2"))]
fn eq1<const LIMITED: bool, const CLAMP: bool>(
    w: f64,
    swarm: Moving<'_>,
    c: Coordinates<'_>,
    out: &mut [bool],
) {
    let n = swarm.x.len() / out.len().max(1);
    let per_particle = swarm.a.len() == n;
    let columns = swarm
        .x
        .chunks_exact_mut(n)
        .zip(swarm.v.chunks_exact_mut(n))
        .zip(swarm.pb.chunks_exact(n));
    for (j, ((x, v), pb)) in columns.enumerate() {
        let (a, b) = if per_particle {
            (swarm.a, swarm.b)
        } else {
            (&swarm.a[j * n..(j + 1) * n], &swarm.b[j * n..(j + 1) * n])
        };
        let bounds = (c.gb[j], c.vmax[j], c.lo[j], c.hi[j]);
        out[j] = eq1_column::<LIMITED, CLAMP>(w, bounds, x, v, pb, (a, b));
    }
}

/// [`eq1`] on one coordinate: `(gb, vmax, lo, hi)` of that coordinate, then the
/// particles' positions, velocities, personal bests and factors (all the same length),
/// in blocks of [`WIDE`] particles, then at most one of [`NARROW`], then one by one.
///
/// Each block is a loop of fixed length over values copied into arrays, which the
/// compiler turns into whole vector instructions of the clone's width (one AVX-512
/// instruction per operation on a wide block, two AVX2 or four SSE2 ones). A plain loop
/// over all `n` is vectorized at the widest width only and leaves the remainder to scalar
/// code: 4 of the paper's 60 particles with AVX-512, which then cost a third as much as
/// the other 56.
#[inline(always)]
fn eq1_column<const LIMITED: bool, const CLAMP: bool>(
    w: f64,
    bounds: (f64, f64, f64, f64),
    x: &mut [f64],
    v: &mut [f64],
    pb: &[f64],
    (a, b): (&[f64], &[f64]),
) -> bool {
    let n = x.len();
    let (v, pb, a, b) = (&mut v[..n], &pb[..n], &a[..n], &b[..n]);
    let wide = n / WIDE * WIDE;
    let narrow = wide + (n - wide) / NARROW * NARROW;
    let mut out = false;
    let mut start = 0;
    while start < wide {
        let end = start + WIDE;
        let block = (&mut x[start..end], &mut v[start..end], &pb[start..end]);
        let factors = (&a[start..end], &b[start..end]);
        out |= eq1_block::<WIDE, LIMITED, CLAMP>(w, bounds, block, factors);
        start = end;
    }
    if start < narrow {
        let end = start + NARROW;
        let block = (&mut x[start..end], &mut v[start..end], &pb[start..end]);
        let factors = (&a[start..end], &b[start..end]);
        out |= eq1_block::<NARROW, LIMITED, CLAMP>(w, bounds, block, factors);
        start = end;
    }
    for i in start..n {
        let block = (&mut x[i..=i], &mut v[i..=i], &pb[i..=i]);
        out |= eq1_block::<1, LIMITED, CLAMP>(w, bounds, block, (&a[i..=i], &b[i..=i]));
    }
    out
}

/// Lanes of the wide blocks of the vector kernels: one AVX-512 vector of `f64`.
const WIDE: usize = 8;

/// Lanes of the narrow blocks: one AVX2 vector of `f64`.
const NARROW: usize = 4;

/// Eq. 1 on the `L` particles of a block (every slice `L` long). The inputs are copied
/// into arrays first: the compiler then knows that nothing aliases the mutable slices
/// and emits straight-line vector code.
#[inline(always)]
fn eq1_block<const L: usize, const LIMITED: bool, const CLAMP: bool>(
    w: f64,
    (gb, vmax, lo, hi): (f64, f64, f64, f64),
    (x, v, pb): (&mut [f64], &mut [f64], &[f64]),
    (a, b): (&[f64], &[f64]),
) -> bool {
    let xs: [f64; L] = std::array::from_fn(|i| x[i]);
    let vs: [f64; L] = std::array::from_fn(|i| v[i]);
    let pbs: [f64; L] = std::array::from_fn(|i| pb[i]);
    let a_s: [f64; L] = std::array::from_fn(|i| a[i]);
    let bs: [f64; L] = std::array::from_fn(|i| b[i]);
    let mut vel: [f64; L] =
        std::array::from_fn(|i| w * vs[i] + a_s[i] * (pbs[i] - xs[i]) + bs[i] * (gb - xs[i]));
    if LIMITED {
        vel = vel.map(|u| clamp(u, -vmax, vmax));
    }
    let moved: [f64; L] = std::array::from_fn(|i| xs[i] + vel[i]);
    v[..L].copy_from_slice(&vel);
    if CLAMP {
        x[..L].copy_from_slice(&moved.map(|m| clamp(m, lo, hi)));
        false
    } else {
        x[..L].copy_from_slice(&moved);
        moved
            .iter()
            .fold(false, |out, &m| out | (m < lo) | (m > hi))
    }
}

/// BLX-α of every personal best in `pb` with the global best, random bits `us`, into
/// `child` (the three coordinate after coordinate), a coordinate at a time in blocks like
/// [`eq1_column`]'s, put into the bounds; `width` is `(1 + 2α)·2^-16`. Compiled for SSE2,
/// AVX2 and AVX-512, chosen at run time.
#[multiversion(targets("x86_64+avx512f+avx512vl+avx512dq+avx512bw", "x86_64+avx2"))]
fn blend(alpha: f64, width: f64, c: Coordinates<'_>, pb: &[f64], us: &[u16], child: &mut [f64]) {
    let n = child.len() / c.gb.len().max(1);
    let wide = n / WIDE * WIDE;
    let narrow = wide + (n - wide) / NARROW * NARROW;
    let columns = child
        .chunks_exact_mut(n)
        .zip(pb.chunks_exact(n).zip(us.chunks_exact(n)));
    for (j, (child, (pb, us))) in columns.enumerate() {
        let k = (alpha, width, c.gb[j], c.lo[j], c.hi[j]);
        let (child, pb, us) = (&mut child[..n], &pb[..n], &us[..n]);
        let mut start = 0;
        while start < wide {
            let end = start + WIDE;
            blend_block::<WIDE>(k, &pb[start..end], &us[start..end], &mut child[start..end]);
            start = end;
        }
        if start < narrow {
            let end = start + NARROW;
            blend_block::<NARROW>(k, &pb[start..end], &us[start..end], &mut child[start..end]);
            start = end;
        }
        for i in start..n {
            blend_block::<1>(k, &pb[i..=i], &us[i..=i], &mut child[i..=i]);
        }
    }
}

/// [`blend`] on a block of `L` particles (every slice `L` long), `(α, width, gb, lo, hi)`
/// of the coordinate, through arrays like [`eq1_block`].
#[inline(always)]
fn blend_block<const L: usize>(
    (alpha, width, gb, lo, hi): (f64, f64, f64, f64, f64),
    pb: &[f64],
    us: &[u16],
    child: &mut [f64],
) {
    let y: [f64; L] = std::array::from_fn(|i| {
        let a = pb[i];
        // For non-NaN a, gb (positions always are) the same bits as `if a <= gb { a }
        // else { gb }`, signed zeros included, in the operand order of one SSE2 `minpd`.
        let min = if gb < a { gb } else { a };
        // `gb − a` when `a ≤ gb`, else `a − gb`: the same bits as |a − gb|.
        let spread = (a - gb).abs();
        clamp(min - alpha * spread + width * spread * level(us[i]), lo, hi)
    });
    child[..L].copy_from_slice(&y);
}

/// `x` put into `[lo, hi]` (`lo <= hi`), by plain comparisons that compile to min/max.
#[inline(always)]
fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    let y = if x < lo { lo } else { x };
    if y > hi { hi } else { y }
}

impl<P: Problem + ?Sized> Solver<P> for ParticleSwarm {
    fn iterations(&self) -> usize {
        self.config.iterations
    }

    fn init(&mut self, problem: &P, rng: &mut ChaCha8Rng) -> Result<Step, OptimizerError> {
        // Not initialized until this succeeds: `next_iter` does nothing meanwhile.
        self.n = 0;
        self.d = 0;
        let (n, d) = (self.config.particles, problem.dimension());
        check_elements("particles × dimension", n, d)?;
        bounds_of(problem, &mut self.lower, &mut self.upper)?;
        self.n = n;
        self.d = d;
        self.range.clear();
        self.range
            .extend(self.lower.iter().zip(&self.upper).map(|(l, u)| u - l));
        let limit = self.config.velocity_limit;
        self.vmax.clear();
        self.vmax.extend(
            self.range
                .iter()
                .map(|r| limit.map_or(f64::INFINITY, |f| f * r)),
        );
        for buf in [&mut self.x, &mut self.v, &mut self.pb, &mut self.child] {
            buf.clear();
            buf.resize(n * d, 0.0);
        }
        for buf in [&mut self.cost, &mut self.pb_cost, &mut self.child_cost] {
            buf.clear();
            buf.resize(n, 0.0);
        }
        for buf in [&mut self.gb, &mut self.point] {
            buf.clear();
            buf.resize(d, 0.0);
        }
        self.wins.clear();
        self.wins.resize(n, 0);
        self.out.clear();
        self.out.resize(d, false);
        let draws = match self.config.random_factors {
            RandomFactors::PerParticle => n,
            RandomFactors::PerCoordinate => n * d,
        };
        for buf in [&mut self.a, &mut self.b] {
            buf.clear();
            buf.resize(draws, 0.0);
        }
        self.r.clear();
        self.r.resize(2 * n * d, 0);
        // Random coding: uniform positions; velocities such that x + v is uniform too
        // (SPSO 2011), within the velocity limit. Drawn particle by particle.
        for i in 0..n {
            for j in 0..d {
                let (lo, r) = (self.lower[j], self.range[j]);
                let x = lo + r * rng.random::<f64>();
                let target = lo + r * rng.random::<f64>();
                self.x[j * n + i] = x;
                self.v[j * n + i] = clamp(target - x, -self.vmax[j], self.vmax[j]);
            }
        }
        problem.cost_columns(&self.x, &mut self.cost, &mut self.point);
        self.pb.copy_from_slice(&self.x);
        self.pb_cost.copy_from_slice(&self.cost);
        self.refresh_global_best();
        Ok(Step {
            evaluations: n as u64,
        })
    }

    fn next_iter(&mut self, problem: &P, t: usize, rng: &mut ChaCha8Rng) -> Step {
        if self.n == 0 {
            // Not initialized (or the last `init` failed): nothing to move.
            return Step { evaluations: 0 };
        }
        let mut evaluations = 0;
        if let Some(cx) = self.config.crossover {
            evaluations += self.crossover(problem, cx, rng);
        }
        self.move_particles(t, rng);
        self.evaluate_and_keep(problem, Batch::Positions);
        evaluations += self.n as u64;
        Step { evaluations }
    }

    fn best_cost(&self) -> f64 {
        ParticleSwarm::best_cost(self)
    }

    fn best_position(&self) -> &[f64] {
        ParticleSwarm::best_position(self)
    }

    fn population_costs(&self) -> &[f64] {
        &self.cost
    }
}

/// Runs a particle swarm ([`PsoConfig::rcpso`], [`PsoConfig::basic`] or any other
/// configuration) on `problem` from `seed`.
///
/// # Errors
/// A bad configuration or problem (see [`PsoConfig::validate`] and [`Problem`]).
///
/// # Complexity
/// `n·(iterations + 1)` evaluations for basic PSO, `n·(2·iterations + 1)` for RCPSO, and
/// `O(n·d·iterations)` other work; allocates only when the run starts and ends.
pub fn pso<P, O>(
    problem: &P,
    config: &PsoConfig,
    seed: u64,
    observer: &mut O,
) -> Result<Outcome, OptimizerError>
where
    P: Problem + ?Sized,
    O: Observer + ?Sized,
{
    let mut swarm = ParticleSwarm::new(*config)?;
    run(problem, &mut swarm, seed, observer)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::problem::FnProblem;

    fn sphere(d: usize) -> FnProblem<impl Fn(&[f64]) -> f64> {
        FnProblem::new(vec![-3.0; d], vec![5.0; d], |x: &[f64]| {
            x.iter().map(|v| (v - 1.0) * (v - 1.0)).sum::<f64>()
        })
        .unwrap_or_else(|e| panic!("{e}"))
    }

    #[test]
    fn rcpso_solves_a_shifted_sphere() {
        let out =
            pso(&sphere(5), &PsoConfig::rcpso(), 11, &mut ()).unwrap_or_else(|e| panic!("{e}"));
        assert!(out.best_cost < 1e-8, "{out:?}");
        assert!(out.best_position.iter().all(|x| (x - 1.0).abs() < 1e-4));
    }

    #[test]
    fn every_operator_and_partner_improves_on_the_start() {
        let p = sphere(4);
        for operator in [
            CrossoverOperator::Arithmetic,
            CrossoverOperator::Uniform,
            CrossoverOperator::Blend { alpha: 0.5 },
        ] {
            for partner in [
                CrossoverPartner::GlobalBest,
                CrossoverPartner::RandomPersonalBest,
            ] {
                let config = PsoConfig {
                    iterations: 50,
                    crossover: Some(Crossover { operator, partner }),
                    ..PsoConfig::rcpso()
                };
                let mut swarm = ParticleSwarm::new(config).unwrap_or_else(|e| panic!("{e}"));
                let mut rng = <ChaCha8Rng as rand::SeedableRng>::seed_from_u64(4);
                Solver::<FnProblem<_>>::init(&mut swarm, &p, &mut rng)
                    .unwrap_or_else(|e| panic!("{e}"));
                let start = swarm.best_cost();
                for t in 1..=50 {
                    let step = swarm.next_iter(&p, t, &mut rng);
                    assert_eq!(step.evaluations, 120);
                    assert!(
                        swarm
                            .personal_best_columns()
                            .iter()
                            .all(|x| (-3.0..=5.0).contains(x))
                    );
                }
                let end = swarm.best_cost();
                assert!(
                    end < start && end < 0.05,
                    "{operator:?} {partner:?}: {start} -> {end}"
                );
            }
        }
    }

    #[test]
    fn argmin_is_the_first_best_of_a_scan() {
        let scan = |costs: &[f64]| {
            let mut best = 0;
            for (i, &c) in costs.iter().enumerate() {
                if better(c, costs[best]) {
                    best = i;
                }
            }
            best
        };
        let (nan, inf) = (f64::NAN, f64::INFINITY);
        let cases: [&[f64]; 11] = [
            &[3.0],
            &[nan],
            &[nan, nan, nan, nan, nan, nan],
            &[nan, inf, nan, inf, inf],
            &[inf, nan],
            &[nan, 2.0, nan, 1.0, 1.0, nan, 0.5],
            &[5.0, 4.0, 3.0, 2.0, 1.0, 1.0, 1.0, 0.0, 0.0],
            &[0.0, -0.0, 1.0, 2.0, 3.0],
            &[-0.0, 0.0],
            &[1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0],
            &[9.0, 8.0, 7.0, 6.0, 5.0, 4.0, 3.0, 2.0, 1.5],
        ];
        for costs in cases {
            assert_eq!(argmin(costs), scan(costs), "{costs:?}");
        }
        for len in 1..70 {
            let costs: Vec<f64> = (0..len).map(|i| ((i * 37) % 13) as f64).collect();
            assert_eq!(argmin(&costs), scan(&costs), "{costs:?}");
        }
    }

    #[test]
    fn personal_bests_agree_with_their_costs_between_iterations() {
        let p = sphere(3);
        for config in [PsoConfig::basic(), PsoConfig::rcpso()] {
            let mut swarm = ParticleSwarm::new(config).unwrap_or_else(|e| panic!("{e}"));
            let mut rng = <ChaCha8Rng as rand::SeedableRng>::seed_from_u64(9);
            Solver::<FnProblem<_>>::init(&mut swarm, &p, &mut rng)
                .unwrap_or_else(|e| panic!("{e}"));
            for t in 1..=30 {
                swarm.next_iter(&p, t, &mut rng);
                for i in 0..60 {
                    let best: Vec<f64> = swarm.personal_best(i).collect();
                    assert_eq!(best.len(), 3);
                    let cost = swarm.personal_best_costs()[i];
                    assert_eq!(p.cost(&best).to_bits(), cost.to_bits());
                }
                assert_eq!(swarm.personal_best(60).count(), 0);
                assert_eq!(swarm.position(60).count(), 0);
                assert_eq!(swarm.position(59).count(), 3);
                assert_eq!(p.cost(swarm.best_position()), swarm.best_cost());
            }
        }
    }

    /// Eq. 1, the select and BLX-α in blocks of 8 and 4 and one by one give, for every
    /// swarm size, what one plain loop over the particles gives, bit for bit.
    #[test]
    fn blocked_kernels_match_plain_loops() {
        use rand::SeedableRng;
        let mut rng = ChaCha8Rng::seed_from_u64(17);
        for n in 1..=21 {
            let mut draw = |scale: f64| -> Vec<f64> {
                (0..n)
                    .map(|_| scale * (rng.random::<f64>() - 0.3))
                    .collect()
            };
            let (x0, v0, pb, a, b) = (draw(1.4), draw(0.5), draw(1.4), draw(0.2), draw(0.2));
            let mask: Vec<u64> = (0..n)
                .map(|i| if i % 3 == 0 { u64::MAX } else { 0 })
                .collect();
            let us: Vec<u16> = (0..n).map(|i| (i as u16).wrapping_mul(7919)).collect();
            let bounds = (0.4, 0.05, 0.0, 1.0);
            let (gb, vmax, lo, hi) = bounds;
            for limited in [false, true] {
                for clamped in [false, true] {
                    let (mut x, mut v) = (x0.clone(), v0.clone());
                    let out = match (limited, clamped) {
                        (false, false) => {
                            eq1_column::<false, false>(w(), bounds, &mut x, &mut v, &pb, (&a, &b))
                        }
                        (false, true) => {
                            eq1_column::<false, true>(w(), bounds, &mut x, &mut v, &pb, (&a, &b))
                        }
                        (true, false) => {
                            eq1_column::<true, false>(w(), bounds, &mut x, &mut v, &pb, (&a, &b))
                        }
                        (true, true) => {
                            eq1_column::<true, true>(w(), bounds, &mut x, &mut v, &pb, (&a, &b))
                        }
                    };
                    let mut expected_out = false;
                    for i in 0..n {
                        let mut vel = w() * v0[i] + a[i] * (pb[i] - x0[i]) + b[i] * (gb - x0[i]);
                        if limited {
                            vel = clamp(vel, -vmax, vmax);
                        }
                        let moved = x0[i] + vel;
                        let xi = if clamped { clamp(moved, lo, hi) } else { moved };
                        expected_out |= !clamped && (moved < lo || moved > hi);
                        assert_eq!(v[i].to_bits(), vel.to_bits(), "n {n}, v[{i}]");
                        assert_eq!(x[i].to_bits(), xi.to_bits(), "n {n}, x[{i}]");
                    }
                    assert_eq!(out, expected_out, "n {n}");
                    // The dispatched kernel (the widest clone this processor has), one
                    // coordinate of n particles, gives the same bits.
                    let (mut x2, mut v2, mut out2) = (x0.clone(), v0.clone(), [false]);
                    let swarm = Moving {
                        x: &mut x2,
                        v: &mut v2,
                        pb: &pb,
                        a: &a,
                        b: &b,
                    };
                    let c = Coordinates {
                        gb: &[gb],
                        vmax: &[vmax],
                        lo: &[lo],
                        hi: &[hi],
                    };
                    match (limited, clamped) {
                        (false, false) => eq1::<false, false>(w(), swarm, c, &mut out2),
                        (false, true) => eq1::<false, true>(w(), swarm, c, &mut out2),
                        (true, false) => eq1::<true, false>(w(), swarm, c, &mut out2),
                        (true, true) => eq1::<true, true>(w(), swarm, c, &mut out2),
                    }
                    let bits = |xs: &[f64]| xs.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                    assert_eq!(
                        (bits(&x2), bits(&v2), out2[0]),
                        (bits(&x), bits(&v), out),
                        "n {n}"
                    );
                }
            }
            let mut selected = pb.clone();
            select(&mask, &x0, &mut selected);
            for i in 0..n {
                let expected = if mask[i] != 0 { x0[i] } else { pb[i] };
                assert_eq!(selected[i].to_bits(), expected.to_bits(), "n {n}");
            }
            let gbs = [gb];
            let c = Coordinates {
                gb: &gbs,
                vmax: &[vmax],
                lo: &[lo],
                hi: &[hi],
            };
            let (alpha, width) = (1.0, 3.0 * UNIT16);
            let mut child = vec![f64::NAN; n];
            blend(alpha, width, c, &pb, &us, &mut child);
            for i in 0..n {
                let (low, high) = if pb[i] <= gb {
                    (pb[i], gb)
                } else {
                    (gb, pb[i])
                };
                let spread = high - low;
                let y = low - alpha * spread + 3.0 * spread * unit16(us[i]);
                assert_eq!(child[i].to_bits(), clamp(y, lo, hi).to_bits(), "n {n}");
            }
        }
    }

    fn w() -> f64 {
        0.28
    }

    #[test]
    fn iterating_before_a_successful_init_does_nothing() {
        let p = sphere(2);
        let mut swarm = ParticleSwarm::new(PsoConfig::rcpso()).unwrap_or_else(|e| panic!("{e}"));
        let mut rng = <ChaCha8Rng as rand::SeedableRng>::seed_from_u64(1);
        assert_eq!(swarm.next_iter(&p, 1, &mut rng).evaluations, 0);
        Solver::<FnProblem<_>>::init(&mut swarm, &p, &mut rng).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(swarm.next_iter(&p, 1, &mut rng).evaluations, 120);
        // A failed init leaves nothing half set up.
        // 2^20 particles of 17 coordinates are more than MAX_ELEMENTS.
        let bad = FnProblem::new(vec![0.0; 17], vec![1.0; 17], |_: &[f64]| 0.0)
            .unwrap_or_else(|e| panic!("{e}"));
        let big = PsoConfig {
            particles: crate::error::MAX_COUNT,
            ..PsoConfig::rcpso()
        };
        let mut swarm = ParticleSwarm::new(big).unwrap_or_else(|e| panic!("{e}"));
        assert!(Solver::<FnProblem<_>>::init(&mut swarm, &bad, &mut rng).is_err());
        assert_eq!(swarm.next_iter(&bad, 1, &mut rng).evaluations, 0);
    }

    #[test]
    fn clamp_and_better() {
        assert_eq!(clamp(-1.0, 0.0, 1.0), 0.0);
        assert_eq!(clamp(2.0, 0.0, 1.0), 1.0);
        assert_eq!(clamp(0.25, 0.0, 1.0), 0.25);
        assert!(better(1.0, 2.0) && !better(2.0, 1.0) && !better(1.0, 1.0));
        assert!(better(1.0, f64::NAN) && !better(f64::NAN, 1.0) && !better(f64::NAN, f64::NAN));
        assert!(unit16(0) > 0.0 && unit16(u16::MAX) < 1.0);
    }

    #[test]
    fn configs_serialize() {
        fn is_serde<T: Serialize + for<'de> Deserialize<'de>>() {}
        is_serde::<PsoConfig>();
        is_serde::<Outcome>();
        is_serde::<crate::observer::Trace>();
        is_serde::<crate::acs::AcsConfig>();
    }
}
