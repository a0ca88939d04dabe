//! Particle swarm optimization (Eq. 1) with the paper's two variants: RCPSO and basic PSO.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::{
    MAX_ITERATIONS, OptimizerError, check_count, check_count_in, check_elements, check_range,
};
use crate::executor::{Outcome, Solver, Step, run};
use crate::inertia::Inertia;
use crate::observer::{Observer, mean_std};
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
/// Positions, velocities and personal bests are stored particle after particle
/// (row-major); all buffers are sized in [`Solver::init`] and reused by later runs.
///
/// # Complexity
/// Per iteration: `n` cost evaluations (basic PSO) or `2n` (RCPSO: the crossover
/// children, then the moved particles), `O(n·d)` other work and `4·n·d` random bytes for
/// r1 and r2; no allocation.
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
    /// `gb`, `vmax`, `lower` and `upper` repeated once per particle, so that Eq. 1 runs as
    /// one flat loop over all coordinates of the swarm.
    gb_rows: Vec<f64>,
    /// `gb` changed since `gb_rows` was last tiled.
    gb_rows_stale: bool,
    vmax_rows: Vec<f64>,
    lower_rows: Vec<f64>,
    upper_rows: Vec<f64>,
    child: Vec<f64>,
    child_cost: Vec<f64>,
    r: Vec<u16>,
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
            gb_rows: Vec::new(),
            gb_rows_stale: true,
            vmax_rows: Vec::new(),
            lower_rows: Vec::new(),
            upper_rows: Vec::new(),
            child: Vec::new(),
            child_cost: Vec::new(),
            r: Vec::new(),
        })
    }

    /// The settings.
    pub fn config(&self) -> &PsoConfig {
        &self.config
    }

    /// Current positions, particle after particle (`particles × dimension`).
    pub fn positions(&self) -> &[f64] {
        &self.x
    }

    /// Current personal bests, particle after particle.
    pub fn personal_bests(&self) -> &[f64] {
        &self.pb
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
        // Selects rather than branches: which cost wins is unpredictable.
        let (mut best, mut best_cost) = (0, self.pb_cost[0]);
        for (i, &c) in self.pb_cost.iter().enumerate().skip(1) {
            let wins = better(c, best_cost);
            best = if wins { i } else { best };
            best_cost = if wins { c } else { best_cost };
        }
        self.gb_cost = best_cost;
        self.gb
            .copy_from_slice(&self.pb[best * self.d..(best + 1) * self.d]);
        self.gb_rows_stale = true;
    }

    /// Repeats `gb` once per particle in `gb_rows`, if it changed since the last time:
    /// at most once per use instead of once per improvement, and by doubling (about
    /// log2(n) copies instead of n).
    fn tile_global_best(&mut self) {
        if !self.gb_rows_stale {
            return;
        }
        self.gb_rows_stale = false;
        let d = self.d;
        let rows = &mut self.gb_rows;
        rows[..d].copy_from_slice(&self.gb);
        let mut filled = d;
        while filled < rows.len() {
            let count = filled.min(rows.len() - filled);
            rows.copy_within(..count, filled);
            filled += count;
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
            self.cross_row_by_row(cx, rng);
        }
        problem.cost_batch(&self.child, &mut self.child_cost);
        let improved = keep_better(
            d,
            &self.child,
            &self.child_cost,
            &mut self.pb,
            &mut self.pb_cost,
            self.gb_cost,
        );
        if improved {
            self.refresh_global_best();
        }
        n as u64
    }

    /// BLX-α of every personal best with the global best (the default crossover), as
    /// one flat loop over all coordinates of the swarm, `u` already in `r[..n·d]`.
    fn blend_with_global_best(&mut self, alpha: f64) {
        self.tile_global_best();
        let m = self.n * self.d;
        // (1 + 2α)·spread·unit16(u), as (1 + 2α)·2^-16·spread·level(u): the same bits.
        let width = (1.0 + 2.0 * alpha) * UNIT16;
        let child = &mut self.child[..m];
        let (pb, gb, us) = (&self.pb[..m], &self.gb_rows[..m], &self.r[..m]);
        let (lo, hi) = (&self.lower_rows[..m], &self.upper_rows[..m]);
        for k in 0..m {
            let (a, b) = (pb[k], gb[k]);
            // For non-NaN a, b (positions always are) the same bits as `if a <= b { a }
            // else { b }`, signed zeros included, in the operand order of one SSE2 `minpd`.
            let min = if b < a { b } else { a };
            // `b − a` when `a ≤ b`, else `a − b`: the same bits as |a − b|.
            let spread = (a - b).abs();
            let y = min - alpha * spread + width * spread * level(us[k]);
            child[k] = clamp(y, lo[k], hi[k]);
        }
    }

    /// Every other operator and partner, particle by particle, `u` (BLX-α) already in
    /// `r[..n·d]`.
    fn cross_row_by_row(&mut self, cx: Crossover, rng: &mut ChaCha8Rng) {
        let (n, d) = (self.n, self.d);
        for i in 0..n {
            let partner: &[f64] = match cx.partner {
                CrossoverPartner::GlobalBest => &self.gb,
                CrossoverPartner::RandomPersonalBest if n > 1 => {
                    let mut k = rng.random_range(0..n - 1);
                    if k >= i {
                        k += 1;
                    }
                    &self.pb[k * d..(k + 1) * d]
                }
                CrossoverPartner::RandomPersonalBest => &self.gb,
            };
            let parent = &self.pb[i * d..(i + 1) * d];
            let child = &mut self.child[i * d..(i + 1) * d];
            match cx.operator {
                CrossoverOperator::Arithmetic => {
                    let lambda: f64 = rng.random();
                    for ((c, &a), &b) in child.iter_mut().zip(parent).zip(partner) {
                        *c = lambda * a + (1.0 - lambda) * b;
                    }
                }
                CrossoverOperator::Uniform => {
                    let mut bits = 0u64;
                    for (j, ((c, &a), &b)) in child.iter_mut().zip(parent).zip(partner).enumerate()
                    {
                        if j % 64 == 0 {
                            bits = rng.random::<u64>();
                        }
                        *c = if bits & 1 == 1 { b } else { a };
                        bits >>= 1;
                    }
                }
                CrossoverOperator::Blend { alpha } => {
                    let us = &self.r[i * d..(i + 1) * d];
                    let genes = child
                        .iter_mut()
                        .zip(parent.iter().zip(partner))
                        .zip(us)
                        .zip(self.lower.iter().zip(&self.upper));
                    for (((c, (&a, &b)), &u), (&lo, &hi)) in genes {
                        let (min, spread) = if a <= b { (a, b - a) } else { (b, a - b) };
                        let y = min - alpha * spread + (1.0 + 2.0 * alpha) * spread * unit16(u);
                        *c = clamp(y, lo, hi);
                    }
                }
            }
        }
    }

    /// Eq. 1 for every particle, then the boundary rule: flat loops over all
    /// coordinates of the swarm (the compiler packs them into vector instructions), in
    /// blocks of [`MOVE_BLOCK`] coordinates so that re-sampling only revisits the rare
    /// blocks where a coordinate left its bounds.
    fn move_particles(&mut self, t: usize, rng: &mut ChaCha8Rng) {
        let w = self.config.inertia.weight(t, self.config.iterations);
        let scaled = (w, self.config.c1 * UNIT16, self.config.c2 * UNIT16);
        rng.fill(&mut self.r[..]);
        self.tile_global_best();
        let m = self.n * self.d;
        let (r1, r2) = self.r.split_at(m);
        let limited = self.config.velocity_limit.is_some();
        let mut start = 0;
        // Clamping needs no second look: one block.
        let block = match self.config.boundary {
            Boundary::Clamp => m,
            Boundary::Resample => MOVE_BLOCK,
        };
        while start < m {
            let end = (start + block).min(m);
            let x = &mut self.x[start..end];
            let v = &mut self.v[start..end];
            let (pb, gb) = (&self.pb[start..end], &self.gb_rows[start..end]);
            let (r1, r2) = (&r1[start..end], &r2[start..end]);
            let vmax = &self.vmax_rows[start..end];
            let (lo, hi) = (&self.lower_rows[start..end], &self.upper_rows[start..end]);
            match (self.config.boundary, limited) {
                (Boundary::Clamp, false) => {
                    eq1::<false, true>(scaled, x, v, pb, gb, r1, r2, vmax, lo, hi);
                }
                (Boundary::Clamp, true) => {
                    eq1::<true, true>(scaled, x, v, pb, gb, r1, r2, vmax, lo, hi);
                }
                (Boundary::Resample, limited) => {
                    let out = if limited {
                        eq1::<true, false>(scaled, x, v, pb, gb, r1, r2, vmax, lo, hi)
                    } else {
                        eq1::<false, false>(scaled, x, v, pb, gb, r1, r2, vmax, lo, hi)
                    };
                    if out {
                        // In coordinate order: the random stream is that of one loop.
                        for ((xk, &l), &h) in x.iter_mut().zip(lo).zip(hi) {
                            if *xk < l || *xk > h {
                                *xk = l + (h - l) * rng.random::<f64>();
                            }
                        }
                    }
                }
            }
            start = end;
        }
    }
}

/// Rows of `xs` (`d` coordinates each) that cost less than their personal best replace
/// it. Returns whether one of them is also better than `gb_cost`.
///
/// In groups of 64 rows: the comparisons first, without branches, into a bit mask (which
/// rows improve is unpredictable, about half of RCPSO's crossover children, and
/// mispredicted branches made a row-by-row loop 12% of an RCPSO run); then each run of
/// consecutive improving rows is copied at once (in basic PSO most rows improve in most
/// iterations: a few large copies instead of one per row).
fn keep_better(
    d: usize,
    xs: &[f64],
    costs: &[f64],
    pb: &mut [f64],
    pb_cost: &mut [f64],
    gb_cost: f64,
) -> bool {
    let mut improved = false;
    let groups = costs.chunks(64).zip(pb_cost.chunks_mut(64));
    for (group, (cs, pcs)) in groups.enumerate() {
        let mut mask = 0u64;
        for (i, (&c, pc)) in cs.iter().zip(pcs.iter_mut()).enumerate() {
            // `better` with non-short-circuit operators.
            let wins = (c < *pc) | (pc.is_nan() & !c.is_nan());
            let beats_global = (c < gb_cost) | (gb_cost.is_nan() & !c.is_nan());
            *pc = if wins { c } else { *pc };
            improved |= wins & beats_global;
            mask |= u64::from(wins) << i;
        }
        let base = group * 64;
        while mask != 0 {
            let start = mask.trailing_zeros() as usize;
            let len = (!(mask >> start)).trailing_zeros() as usize;
            let (a, b) = ((base + start) * d, (base + start + len) * d);
            pb[a..b].copy_from_slice(&xs[a..b]);
            // Adding the lowest set bit carries through (and so clears) the lowest run.
            mask &= mask.wrapping_add(mask & mask.wrapping_neg());
        }
    }
    improved
}

/// Coordinates moved together by [`ParticleSwarm`]'s Eq. 1 loop.
const MOVE_BLOCK: usize = 32;

/// Eq. 1 on a block of consecutive coordinates of the swarm (all slices the same
/// length: positions, velocities, personal bests, global bests, r1, r2, velocity limits,
/// lower and upper bounds) with `(ω, c1·2^-16, c2·2^-16)`, the velocity limited to
/// `±vmax` if `LIMITED`, the position clamped to the bounds if `CLAMP`. Returns whether
/// a position is out of bounds (always false if `CLAMP`).
///
/// Not inlined, and every slice its own argument: the compiler then knows that the
/// mutable ones alias nothing and vectorizes without run-time overlap checks (which it
/// otherwise failed, falling back to scalar code).
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn eq1<const LIMITED: bool, const CLAMP: bool>(
    (w, c1, c2): (f64, f64, f64),
    x: &mut [f64],
    v: &mut [f64],
    pb: &[f64],
    gb: &[f64],
    r1: &[u16],
    r2: &[u16],
    vmax: &[f64],
    lo: &[f64],
    hi: &[f64],
) -> bool {
    let m = x.len();
    let (x, v) = (&mut x[..m], &mut v[..m]);
    let (pb, gb, r1, r2) = (&pb[..m], &gb[..m], &r1[..m], &r2[..m]);
    let (vmax, lo, hi) = (&vmax[..m], &lo[..m], &hi[..m]);
    let mut out = false;
    for k in 0..m {
        let xk = x[k];
        let mut vel =
            w * v[k] + c1 * level(r1[k]) * (pb[k] - xk) + c2 * level(r2[k]) * (gb[k] - xk);
        if LIMITED {
            vel = clamp(vel, -vmax[k], vmax[k]);
        }
        v[k] = vel;
        let moved = xk + vel;
        if CLAMP {
            x[k] = clamp(moved, lo[k], hi[k]);
        } else {
            x[k] = moved;
            out |= (moved < lo[k]) | (moved > hi[k]);
        }
    }
    out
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
        self.gb.clear();
        self.gb.resize(d, 0.0);
        self.gb_rows.clear();
        self.gb_rows.resize(n * d, 0.0);
        self.gb_rows_stale = true;
        for (rows, single) in [
            (&mut self.vmax_rows, &self.vmax),
            (&mut self.lower_rows, &self.lower),
            (&mut self.upper_rows, &self.upper),
        ] {
            rows.clear();
            for _ in 0..n {
                rows.extend_from_slice(single);
            }
        }
        self.r.clear();
        self.r.resize(2 * n * d, 0);
        // Random coding: uniform positions; velocities such that x + v is uniform too
        // (SPSO 2011), within the velocity limit.
        for (x, v) in self.x.chunks_exact_mut(d).zip(self.v.chunks_exact_mut(d)) {
            for j in 0..d {
                let (lo, r) = (self.lower[j], self.range[j]);
                x[j] = lo + r * rng.random::<f64>();
                let target = lo + r * rng.random::<f64>();
                v[j] = clamp(target - x[j], -self.vmax[j], self.vmax[j]);
            }
        }
        problem.cost_batch(&self.x, &mut self.cost);
        self.pb.copy_from_slice(&self.x);
        self.pb_cost.copy_from_slice(&self.cost);
        self.refresh_global_best();
        let (mean, std) = mean_std(&self.cost);
        Ok(Step {
            evaluations: n as u64,
            mean,
            std,
        })
    }

    fn next_iter(&mut self, problem: &P, t: usize, rng: &mut ChaCha8Rng) -> Step {
        let mut evaluations = 0;
        if let Some(cx) = self.config.crossover {
            evaluations += self.crossover(problem, cx, rng);
        }
        self.move_particles(t, rng);
        problem.cost_batch(&self.x, &mut self.cost);
        evaluations += self.n as u64;
        let improved = keep_better(
            self.d,
            &self.x,
            &self.cost,
            &mut self.pb,
            &mut self.pb_cost,
            self.gb_cost,
        );
        if improved {
            self.refresh_global_best();
        }
        let (mean, std) = mean_std(&self.cost);
        Step {
            evaluations,
            mean,
            std,
        }
    }

    fn best_cost(&self) -> f64 {
        ParticleSwarm::best_cost(self)
    }

    fn best_position(&self) -> &[f64] {
        ParticleSwarm::best_position(self)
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
                            .personal_bests()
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
