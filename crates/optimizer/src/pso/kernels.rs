//! The swarm's hot loops: Eq. 1, the personal-best comparisons and select, BLX-α with
//! the global best, the random factors and the global best's index.
//!
//! Every kernel takes the whole swarm, stored coordinate after coordinate, and works
//! through one coordinate's particles at a time in blocks ([`walk_blocks`]): the global
//! best and the bounds are then plain numbers and the particles vector lanes. The
//! kernels are compiled for SSE2, AVX2 and AVX-512 and chosen at run time
//! (`simd_kernel!`); every clone does the same IEEE operations in the same order (Rust
//! never fuses multiply-adds on its own), so every clone gives the same bits.

/// Compiles the kernel `fn` that follows for SSE2 (x86-64's baseline), AVX2 and AVX-512,
/// and picks the clone at run time by what the processor has. (`multiversion` adds Ice
/// Lake's AVX-512 extensions, VBMI2, GFNI and the rest, to every AVX-512 target, to avoid
/// the older processors that slow down on 512-bit instructions: those, and processors
/// without AVX-512, take the AVX2 clone.)
///
/// With the crate feature `static-dispatch` the clone is picked at compile time instead,
/// from the target features the build enables: the SSE2 clone in a plain build,
/// the AVX2 one with `RUSTFLAGS="-C target-feature=+avx2"`, the AVX-512 one with
/// `-C target-cpu=native` on a processor that has Ice Lake's extensions. That is how CI
/// runs the clones this processor would not pick.
macro_rules! simd_kernel {
    ($dispatcher:literal, $kernel:item) => {
        #[multiversion::multiversion(
                            targets("x86_64+avx512f+avx512vl+avx512dq+avx512bw", "x86_64+avx2"),
                            dispatcher = $dispatcher
                        )]
        $kernel
    };
    ($kernel:item) => {
        #[cfg(not(feature = "static-dispatch"))]
        simd_kernel!("default", $kernel);
        #[cfg(feature = "static-dispatch")]
        simd_kernel!("static", $kernel);
    };
}

/// Lanes of the wide blocks of the vector kernels: one AVX-512 vector of `f64`.
const WIDE: usize = 8;

/// Lanes of the narrow blocks: one AVX2 vector of `f64`.
const NARROW: usize = 4;

/// A kernel on one coordinate of the swarm, one block of particles at a time.
trait Blocks {
    /// Particles `start..start + L`. Each block is a loop of fixed length over values
    /// copied into arrays: the compiler then knows that nothing aliases the mutable
    /// slices and emits straight-line vector code of the clone's width.
    fn block<const L: usize>(&mut self, start: usize);
}

/// Works `kernel` through particles `0..n` in blocks of [`WIDE`], then at most one of
/// [`NARROW`], then one by one (blocks of one).
///
/// The compiler turns each block into whole vector instructions (one AVX-512 instruction
/// per operation on a wide block, two AVX2 or four SSE2 ones). A plain loop over all `n`
/// is vectorized at the widest width only and leaves the remainder to scalar code: 4 of
/// the paper's 60 particles with AVX-512, which then cost a third as much as the other 56.
///
/// One walker for the three block kernels; measured against the three walks written out
/// by hand it was no slower (see `docs/optimizer-speed.md`).
#[inline(always)]
fn walk_blocks(n: usize, kernel: &mut impl Blocks) {
    let wide = n / WIDE * WIDE;
    let narrow = wide + (n - wide) / NARROW * NARROW;
    let mut start = 0;
    while start < wide {
        kernel.block::<WIDE>(start);
        start += WIDE;
    }
    if start < narrow {
        kernel.block::<NARROW>(start);
        start += NARROW;
    }
    for i in start..n {
        kernel.block::<1>(i);
    }
}

/// `a` is a better cost than `b` (NaN is worse than everything).
#[inline]
pub(super) fn better(a: f64, b: f64) -> bool {
    a < b || (b.is_nan() && !a.is_nan())
}

/// `x` put into `[lo, hi]` (`lo <= hi`), by plain comparisons that compile to min/max.
#[inline(always)]
pub(super) fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    let y = if x < lo { lo } else { x };
    if y > hi { hi } else { y }
}

/// The random factors r1, r2 of Eq. 1 come from 16 random bits each (65,536 equally
/// spaced levels, midpoints): a quarter of the random bytes of 53-bit draws, which would
/// otherwise dominate the run time, and no measurable effect on the search.
#[inline(always)]
pub(super) fn unit16(bits: u16) -> f64 {
    level(bits) * UNIT16
}

/// The spacing of [`unit16`]'s levels, 2^-16.
pub(super) const UNIT16: f64 = 1.0 / 65536.0;

/// `unit16(bits) / UNIT16`. Since multiplying by a power of two is exact,
/// `(c · UNIT16) · level(bits)` is bit for bit `c · unit16(bits)` (barring subnormals): the
/// hot loops pre-scale their coefficients and save a multiplication per random factor.
#[inline(always)]
fn level(bits: u16) -> f64 {
    f64::from(bits) + 0.5
}

simd_kernel! {
    /// `a[i] = c1 · unit16(r1[i])` and `b[i] = c2 · unit16(r2[i])`, computed as
    /// `(c · 2^-16) · level(bits[i])`: the same bits (a multiplication by a power of two
    /// is exact), one multiplication fewer. Both arrays in one call (for one factor per
    /// particle, a call per array costs about as much as the work).
    pub(super) fn factors(
        (c1, r1, a): (f64, &[u16], &mut [f64]),
        (c2, r2, b): (f64, &[u16], &mut [f64]),
    ) {
        for (c, bits, out) in [(c1, r1, a), (c2, r2, b)] {
            let scaled = c * UNIT16;
            for (f, &r) in out.iter_mut().zip(bits) {
                *f = scaled * level(r);
            }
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
pub(super) fn argmin(costs: &[f64]) -> usize {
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

/// Particles whose cost is better than their personal best's take their position as
/// personal best (`xs` and `pb` coordinate after coordinate, `costs.len()` particles).
/// Returns whether one of them is also better than `gb_cost`.
///
/// Branch-free: the comparisons first, into `wins` (which particles improve is
/// unpredictable, about half of RCPSO's crossover children, and mispredicted branches
/// cost more than the work), then a select per coordinate of the swarm.
pub(super) fn keep_better(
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

simd_kernel! {
    /// [`keep_better`]'s comparisons: `pb_cost` takes the better of itself and `costs`,
    /// `wins` tells which particles won, and the result whether one of them also beats
    /// `gb_cost`, whether any won and whether all did.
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
}

simd_kernel! {
    /// `pb[j·n + i] = xs[j·n + i]` for every coordinate `j` where `mask[i]` is all ones,
    /// unchanged where it is zero (`n = mask.len()`): a bitwise select, the shape that
    /// vectorizes, a coordinate at a time in blocks ([`walk_blocks`]).
    fn select(mask: &[u64], xs: &[f64], pb: &mut [f64]) {
        let n = mask.len();
        for (pb, xs) in pb.chunks_exact_mut(n).zip(xs.chunks_exact(n)) {
            let (pb, xs) = (&mut pb[..n], &xs[..n]);
            walk_blocks(n, &mut SelectColumn { mask, xs, pb });
        }
    }
}

/// [`select`] on one coordinate (every slice the same length).
struct SelectColumn<'a> {
    mask: &'a [u64],
    xs: &'a [f64],
    pb: &'a mut [f64],
}

impl Blocks for SelectColumn<'_> {
    #[inline(always)]
    fn block<const L: usize>(&mut self, start: usize) {
        let end = start + L;
        let (mask, xs, pb) = (
            &self.mask[start..end],
            &self.xs[start..end],
            &mut self.pb[start..end],
        );
        let old: [u64; L] = std::array::from_fn(|i| pb[i].to_bits());
        let new: [f64; L] = std::array::from_fn(|i| {
            f64::from_bits((xs[i].to_bits() & mask[i]) | (old[i] & !mask[i]))
        });
        pb.copy_from_slice(&new);
    }
}

/// The particles as Eq. 1 moves them, coordinate after coordinate: positions `x` and
/// velocities `v` (updated), personal bests `pb`, and the factors `c1·r1` in `a` and
/// `c2·r2` in `b`, one per particle (the same for all coordinates) or one per coordinate
/// of the swarm.
pub(super) struct Moving<'a> {
    pub(super) x: &'a mut [f64],
    pub(super) v: &'a mut [f64],
    pub(super) pb: &'a [f64],
    pub(super) a: &'a [f64],
    pub(super) b: &'a [f64],
}

/// One value per coordinate: the global best, the velocity limit and the bounds.
#[derive(Clone, Copy)]
pub(super) struct Coordinates<'a> {
    pub(super) gb: &'a [f64],
    pub(super) vmax: &'a [f64],
    pub(super) lo: &'a [f64],
    pub(super) hi: &'a [f64],
}

impl Coordinates<'_> {
    /// Coordinate `j`'s values.
    #[inline(always)]
    fn at(&self, j: usize) -> Coordinate {
        Coordinate {
            gb: self.gb[j],
            vmax: self.vmax[j],
            lo: self.lo[j],
            hi: self.hi[j],
        }
    }
}

/// One coordinate's global best, velocity limit and bounds.
#[derive(Debug, Clone, Copy)]
struct Coordinate {
    /// The global best's coordinate.
    gb: f64,
    /// The velocity limit (+∞ for none).
    vmax: f64,
    /// The lower bound.
    lo: f64,
    /// The upper bound.
    hi: f64,
}

simd_kernel! {
    /// Eq. 1 for every particle with inertia `w`, a coordinate of the swarm at a time,
    /// the velocity limited to `±vmax` if `LIMITED`, the position clamped to the bounds if
    /// `CLAMP`. `out[j]` tells whether a position left coordinate `j`'s bounds (always
    /// false if `CLAMP`).
    pub(super) fn eq1<const LIMITED: bool, const CLAMP: bool>(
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
            let column = Moving { x, v, pb, a, b };
            out[j] = eq1_column::<LIMITED, CLAMP>(w, c.at(j), column);
        }
    }
}

/// [`eq1`] on one coordinate `c`, the particles' positions, velocities, personal bests
/// and factors all the same length, in blocks ([`walk_blocks`]).
#[inline(always)]
fn eq1_column<const LIMITED: bool, const CLAMP: bool>(
    w: f64,
    c: Coordinate,
    m: Moving<'_>,
) -> bool {
    let n = m.x.len();
    let mut column = Eq1Column::<LIMITED, CLAMP> {
        w,
        c,
        m: Moving {
            x: m.x,
            v: &mut m.v[..n],
            pb: &m.pb[..n],
            a: &m.a[..n],
            b: &m.b[..n],
        },
        out: false,
    };
    walk_blocks(n, &mut column);
    column.out
}

/// [`eq1_column`]'s state: whether a position left the bounds so far in `out`.
struct Eq1Column<'a, const LIMITED: bool, const CLAMP: bool> {
    w: f64,
    c: Coordinate,
    m: Moving<'a>,
    out: bool,
}

impl<const LIMITED: bool, const CLAMP: bool> Blocks for Eq1Column<'_, LIMITED, CLAMP> {
    #[inline(always)]
    fn block<const L: usize>(&mut self, start: usize) {
        let end = start + L;
        let (w, Coordinate { gb, vmax, lo, hi }) = (self.w, self.c);
        let m = &mut self.m;
        let (x, v) = (&mut m.x[start..end], &mut m.v[start..end]);
        let (pb, a, b) = (&m.pb[start..end], &m.a[start..end], &m.b[start..end]);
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
        v.copy_from_slice(&vel);
        if CLAMP {
            x.copy_from_slice(&moved.map(|m| clamp(m, lo, hi)));
        } else {
            x.copy_from_slice(&moved);
            self.out |= moved
                .iter()
                .fold(false, |out, &m| out | (m < lo) | (m > hi));
        }
    }
}

simd_kernel! {
    /// BLX-α of every personal best in `pb` with the global best, random bits `us`, into
    /// `child` (the three coordinate after coordinate), put into the bounds, a coordinate
    /// at a time in blocks ([`walk_blocks`]); `width` is `(1 + 2α)·2^-16`.
    pub(super) fn blend(
        alpha: f64,
        width: f64,
        c: Coordinates<'_>,
        pb: &[f64],
        us: &[u16],
        child: &mut [f64],
    ) {
        let n = child.len() / c.gb.len().max(1);
        let columns = child
            .chunks_exact_mut(n)
            .zip(pb.chunks_exact(n).zip(us.chunks_exact(n)));
        for (j, (child, (pb, us))) in columns.enumerate() {
            let (child, pb, us) = (&mut child[..n], &pb[..n], &us[..n]);
            let c = c.at(j);
            walk_blocks(n, &mut BlendColumn { alpha, width, c, pb, us, child });
        }
    }
}

/// [`blend`] on one coordinate `c` (every slice the same length).
struct BlendColumn<'a> {
    alpha: f64,
    width: f64,
    c: Coordinate,
    pb: &'a [f64],
    us: &'a [u16],
    child: &'a mut [f64],
}

impl Blocks for BlendColumn<'_> {
    #[inline(always)]
    fn block<const L: usize>(&mut self, start: usize) {
        let end = start + L;
        let (alpha, width, Coordinate { gb, lo, hi, .. }) = (self.alpha, self.width, self.c);
        let (pb, us) = (&self.pb[start..end], &self.us[start..end]);
        let y: [f64; L] = std::array::from_fn(|i| {
            let a = pb[i];
            // For non-NaN a, gb (positions always are) the same bits as `if a <= gb { a }
            // else { gb }`, signed zeros included, in the operand order of one SSE2 `minpd`.
            let min = if gb < a { gb } else { a };
            // `gb − a` when `a ≤ gb`, else `a − gb`: the same bits as |a − gb|.
            let spread = (a - gb).abs();
            clamp(min - alpha * spread + width * spread * level(us[i]), lo, hi)
        });
        self.child[start..end].copy_from_slice(&y);
    }
}

simd_kernel! {
    /// The clone the swarm kernels run: `"avx512"`, `"avx2"` or `"sse2"` (dispatched like
    /// every kernel: the first call in a process detects the processor's features).
    pub(crate) fn selected_clone() -> &'static str {
        multiversion::target::match_target! {
            "x86_64+avx512f+avx512vl+avx512dq+avx512bw" => "avx512",
            "x86_64+avx2" => "avx2",
            _ => "sse2",
        }
    }
}

#[cfg(test)]
mod tests {
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    use super::*;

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

    /// Eq. 1, the select and BLX-α in blocks of 8 and 4 and one by one give, for every
    /// swarm size, what one plain loop over the particles gives, bit for bit.
    #[test]
    fn blocked_kernels_match_plain_loops() {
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
            let c = Coordinate {
                gb: 0.4,
                vmax: 0.05,
                lo: 0.0,
                hi: 1.0,
            };
            let Coordinate { gb, vmax, lo, hi } = c;
            let (gbs, vmaxs, los, his) = ([gb], [vmax], [lo], [hi]);
            let cs = Coordinates {
                gb: &gbs,
                vmax: &vmaxs,
                lo: &los,
                hi: &his,
            };
            for limited in [false, true] {
                for clamped in [false, true] {
                    let (mut x, mut v) = (x0.clone(), v0.clone());
                    let m = Moving {
                        x: &mut x,
                        v: &mut v,
                        pb: &pb,
                        a: &a,
                        b: &b,
                    };
                    let out = match (limited, clamped) {
                        (false, false) => eq1_column::<false, false>(w(), c, m),
                        (false, true) => eq1_column::<false, true>(w(), c, m),
                        (true, false) => eq1_column::<true, false>(w(), c, m),
                        (true, true) => eq1_column::<true, true>(w(), c, m),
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
                    // The dispatched kernel (the clone this processor has, or the one the
                    // build forces), one coordinate of n particles, gives the same bits.
                    let (mut x2, mut v2, mut out2) = (x0.clone(), v0.clone(), [false]);
                    let swarm = Moving {
                        x: &mut x2,
                        v: &mut v2,
                        pb: &pb,
                        a: &a,
                        b: &b,
                    };
                    match (limited, clamped) {
                        (false, false) => eq1::<false, false>(w(), swarm, cs, &mut out2),
                        (false, true) => eq1::<false, true>(w(), swarm, cs, &mut out2),
                        (true, false) => eq1::<true, false>(w(), swarm, cs, &mut out2),
                        (true, true) => eq1::<true, true>(w(), swarm, cs, &mut out2),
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
            let (alpha, width) = (1.0, 3.0 * UNIT16);
            let mut child = vec![f64::NAN; n];
            blend(alpha, width, cs, &pb, &us, &mut child);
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
    fn clamp_and_better() {
        assert_eq!(clamp(-1.0, 0.0, 1.0), 0.0);
        assert_eq!(clamp(2.0, 0.0, 1.0), 1.0);
        assert_eq!(clamp(0.25, 0.0, 1.0), 0.25);
        assert!(better(1.0, 2.0) && !better(2.0, 1.0) && !better(1.0, 1.0));
        assert!(better(1.0, f64::NAN) && !better(f64::NAN, 1.0) && !better(f64::NAN, f64::NAN));
        assert!(unit16(0) > 0.0 && unit16(u16::MAX) < 1.0);
    }

    /// The clone the kernels run is the one the dispatch rule says: the widest the
    /// processor has (AVX-512 only with Ice Lake's extensions, the list `multiversion`
    /// adds), or with the `static-dispatch` feature the widest the build's target
    /// features enable (SSE2 in a plain build). `--nocapture` shows it.
    #[test]
    #[cfg(target_arch = "x86_64")]
    fn the_kernels_run_the_expected_clone() {
        use std::arch::is_x86_feature_detected as has;
        let (avx512, avx2) = if cfg!(feature = "static-dispatch") {
            let avx512 = cfg!(all(
                target_feature = "avx512bitalg",
                target_feature = "avx512bw",
                target_feature = "avx512cd",
                target_feature = "avx512dq",
                target_feature = "avx512f",
                target_feature = "avx512ifma",
                target_feature = "avx512vbmi",
                target_feature = "avx512vbmi2",
                target_feature = "avx512vl",
                target_feature = "avx512vnni",
                target_feature = "avx512vpopcntdq",
                target_feature = "gfni",
                target_feature = "vaes",
                target_feature = "vpclmulqdq",
            ));
            (avx512, cfg!(target_feature = "avx2"))
        } else {
            let avx512 = has!("avx512bitalg")
                && has!("avx512bw")
                && has!("avx512cd")
                && has!("avx512dq")
                && has!("avx512f")
                && has!("avx512ifma")
                && has!("avx512vbmi")
                && has!("avx512vbmi2")
                && has!("avx512vl")
                && has!("avx512vnni")
                && has!("avx512vpopcntdq")
                && has!("gfni")
                && has!("vaes")
                && has!("vpclmulqdq");
            (avx512, has!("avx2"))
        };
        let expected = match (avx512, avx2) {
            (true, _) => "avx512",
            (false, true) => "avx2",
            (false, false) => "sse2",
        };
        #[allow(clippy::print_stdout)]
        {
            println!("the swarm kernels run the {} clone", selected_clone());
        }
        assert_eq!(selected_clone(), expected);
        assert_eq!(crate::simd_clone(), expected);
    }
}
