//! The exact optimum of a corridor: the shortest path through its links in order.
//!
//! Minimising `L(p)` over `p` in `[0, 1]^k` is a convex problem. For a sleeve (every two
//! consecutive portals bound a common convex cell) its optimum is the taut string through
//! the portals, which the funnel algorithm (Lee & Preparata; Chazelle) computes in linear
//! time: a deque holds the apex and the two concave chains of the funnel; each portal end
//! is pushed once and popped at most once.

use std::collections::VecDeque;

use rcpso_geometry::Point;
use rcpso_geometry::predicates::{Orientation, orient};
use serde::{Deserialize, Serialize};

use crate::corridor::Corridor;
use crate::error::CorridorError;

/// The exact optimum of a corridor.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CorridorOptimum {
    /// The optimal length, `corridor.length_at(&p)`.
    pub length: f64,
    /// The optimal parameter of each link, in `[0, 1]`.
    pub p: Vec<f64>,
    /// The path `start, ph_1, ..., ph_k, goal` at `p`.
    pub points: Vec<Point>,
    /// The taut path itself: start, the link ends it bends at, goal.
    pub bends: Vec<Point>,
}

/// A funnel vertex: a point and the 1-based index of the portal that brought it
/// (0 for the start, k + 1 for the goal).
#[derive(Clone, Copy, Debug)]
struct Tagged {
    pt: Point,
    tag: usize,
}

/// The shortest path from `corridor.start` to `corridor.goal` through the corridor's
/// links in order (the funnel algorithm over the links as portals).
///
/// Fans of links sharing an endpoint, optima at link ends (p = 0 or 1) and links whose
/// orientation is either way round are all handled. The result is exact (up to floating
/// point in the final intersections) when the corridor is a sleeve, as every corridor
/// this crate produces is; for other inputs it is a feasible parameter vector, not
/// necessarily optimal.
///
/// # Errors
/// [`CorridorError::NonFinite`] if a coordinate is NaN or infinite.
///
/// # Complexity
/// O(k) time and space for k links.
pub fn exact_corridor(corridor: &Corridor) -> Result<CorridorOptimum, CorridorError> {
    if !corridor.is_finite() {
        return Err(CorridorError::NonFinite);
    }
    let k = corridor.links.len();
    let portals = oriented_portals(corridor);
    let bends_tagged = funnel(corridor.start, corridor.goal, &portals);
    let p = crossings(corridor, &bends_tagged);
    let length = corridor.length_at(&p)?;
    let points = corridor.points_at(&p)?;
    debug_assert_eq!(p.len(), k);
    let mut bends: Vec<Point> = Vec::with_capacity(bends_tagged.len());
    for t in &bends_tagged {
        if bends.last() != Some(&t.pt) {
            bends.push(t.pt);
        }
    }
    Ok(CorridorOptimum {
        length,
        p,
        points,
        bends,
    })
}

/// Each link as `(left, right)` seen when travelling along the corridor.
fn oriented_portals(corridor: &Corridor) -> Vec<(Point, Point)> {
    let links = &corridor.links;
    let k = links.len();
    let mid = |i: usize| nalgebra::center(&links[i].0, &links[i].1);
    (0..k)
        .map(|i| {
            let (a, b) = links[i];
            // A point in the cell before the portal, then one in the cell after it.
            let behind = if i == 0 {
                corridor.start
            } else {
                nalgebra::center(&mid(i - 1), &mid(i))
            };
            match orient(behind, a, b) {
                Orientation::Right => return (a, b),
                Orientation::Left => return (b, a),
                Orientation::Collinear => {}
            }
            let ahead = if i + 1 == k {
                corridor.goal
            } else {
                nalgebra::center(&mid(i), &mid(i + 1))
            };
            match orient(ahead, a, b) {
                Orientation::Right => (b, a),
                _ => (a, b),
            }
        })
        .collect()
}

/// The funnel algorithm: the taut path's vertices, tagged with their portals.
fn funnel(start: Point, goal: Point, portals: &[(Point, Point)]) -> Vec<Tagged> {
    let mut f = Funnel {
        deque: VecDeque::with_capacity(portals.len() * 2 + 2),
        apex: 0,
        path: Vec::new(),
    };
    f.deque.push_back(Tagged { pt: start, tag: 0 });
    for (i, &(l, r)) in portals.iter().enumerate() {
        f.push_left(Tagged { pt: l, tag: i + 1 });
        f.push_right(Tagged { pt: r, tag: i + 1 });
    }
    f.push_left(Tagged {
        pt: goal,
        tag: portals.len() + 1,
    });
    // The rest of the path: apex, then the left chain out to the goal.
    let Funnel {
        deque,
        apex,
        mut path,
    } = f;
    path.extend(deque.iter().take(apex + 1).rev().copied());
    if path.last().is_none_or(|t| t.pt != goal) {
        path.push(Tagged {
            pt: goal,
            tag: portals.len() + 1,
        });
    }
    path
}

/// The deque `[l_t, ..., l_1, apex, r_1, ..., r_s]`; `apex` is the apex's index (the
/// length of the left chain). The left chain turns left going outward from the apex, the
/// right chain turns right.
struct Funnel {
    deque: VecDeque<Tagged>,
    apex: usize,
    path: Vec<Tagged>,
}

impl Funnel {
    fn push_left(&mut self, v: Tagged) {
        if self.deque.front().is_some_and(|f| f.pt == v.pt) {
            return;
        }
        loop {
            if self.apex > 0 {
                let (tip, prev) = (self.deque[0].pt, self.deque[1].pt);
                if orient(prev, tip, v.pt) == Orientation::Left {
                    break;
                }
                self.deque.pop_front();
                self.apex -= 1;
            } else {
                // Left chain empty: does v cross over the right chain?
                if self.deque.len() > 1
                    && orient(self.deque[0].pt, self.deque[1].pt, v.pt) == Orientation::Right
                {
                    if let Some(old) = self.deque.pop_front() {
                        self.path.push(old);
                    }
                    continue;
                }
                break;
            }
        }
        self.deque.push_front(v);
        self.apex += 1;
    }

    fn push_right(&mut self, v: Tagged) {
        if self.deque.back().is_some_and(|b| b.pt == v.pt) {
            return;
        }
        loop {
            let n = self.deque.len();
            if n > self.apex + 1 {
                let (tip, prev) = (self.deque[n - 1].pt, self.deque[n - 2].pt);
                if orient(prev, tip, v.pt) == Orientation::Right {
                    break;
                }
                self.deque.pop_back();
            } else {
                // Right chain empty: does v cross over the left chain?
                if self.apex > 0
                    && orient(self.deque[self.apex].pt, self.deque[self.apex - 1].pt, v.pt)
                        == Orientation::Left
                {
                    if let Some(old) = self.deque.pop_back() {
                        self.path.push(old);
                    }
                    self.apex -= 1;
                    continue;
                }
                break;
            }
        }
        self.deque.push_back(v);
    }
}

/// Where the taut path crosses each link, as the link's parameter.
fn crossings(corridor: &Corridor, path: &[Tagged]) -> Vec<f64> {
    let k = corridor.links.len();
    let mut p = Vec::with_capacity(k);
    let m = path.len();
    let mut j = 0;
    for (i, &(a, b)) in corridor.links.iter().enumerate() {
        let tag = i + 1;
        while j + 2 < m && path[j + 1].tag < tag {
            j += 1;
        }
        if m < 2 {
            p.push(0.5);
            continue;
        }
        let (c, d) = (path[j].pt, path[(j + 1).min(m - 1)].pt);
        let t = if c == a || d == a {
            0.0
        } else if c == b || d == b {
            1.0
        } else {
            line_parameter(a, b, c, d)
        };
        p.push(t);
    }
    p
}

/// The parameter on `a -> b` where the line `c d` meets it, clamped to `[0, 1]`.
fn line_parameter(a: Point, b: Point, c: Point, d: Point) -> f64 {
    let ab = b - a;
    let cd = d - c;
    let den = ab.x * cd.y - ab.y * cd.x;
    let ca = c - a;
    let t = if den != 0.0 {
        (ca.x * cd.y - ca.y * cd.x) / den
    } else {
        // Parallel: project the segment's midpoint.
        let len2 = ab.norm_squared();
        if len2 > 0.0 {
            (nalgebra::center(&c, &d) - a).dot(&ab) / len2
        } else {
            0.0
        }
    };
    if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pt(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn straight_through() {
        let c = Corridor::new(
            pt(0.0, 0.0),
            pt(4.0, 0.0),
            vec![(pt(1.0, -1.0), pt(1.0, 1.0)), (pt(3.0, 1.0), pt(3.0, -1.0))],
        );
        let o = exact_corridor(&c).unwrap();
        assert!((o.length - 4.0).abs() < 1e-12);
        assert!((o.p[0] - 0.5).abs() < 1e-12 && (o.p[1] - 0.5).abs() < 1e-12);
        assert_eq!(o.bends, vec![pt(0.0, 0.0), pt(4.0, 0.0)]);
    }

    #[test]
    fn bends_at_link_ends() {
        // A zig-zag: must bend at (1,1) then at (3,-1).
        let c = Corridor::new(
            pt(0.0, 3.0),
            pt(4.0, -3.0),
            vec![(pt(1.0, 1.0), pt(1.0, -1.0)), (pt(3.0, -1.0), pt(3.0, 1.0))],
        );
        let o = exact_corridor(&c).unwrap();
        assert_eq!(o.p, vec![0.0, 0.0]);
        let expected = (1.0f64 + 4.0).sqrt() + (4.0f64 + 4.0).sqrt() + (1.0f64 + 4.0).sqrt();
        assert!((o.length - expected).abs() < 1e-12);
        assert_eq!(o.bends.len(), 4);
    }

    #[test]
    fn empty_corridor() {
        let c = Corridor::new(pt(0.0, 0.0), pt(3.0, 4.0), vec![]);
        let o = exact_corridor(&c).unwrap();
        assert_eq!(o.length, 5.0);
        assert!(o.p.is_empty());
    }

    #[test]
    fn fan_around_a_shared_endpoint() {
        // Three links out of (0,0); the path wraps around it.
        let c = Corridor::new(
            pt(-2.0, 1.0),
            pt(2.0, 1.0),
            vec![
                (pt(0.0, 0.0), pt(-1.0, 3.0)),
                (pt(0.0, 3.0), pt(0.0, 0.0)),
                (pt(0.0, 0.0), pt(1.0, 3.0)),
            ],
        );
        let o = exact_corridor(&c).unwrap();
        // Straight line y = 1 crosses all three.
        assert!((o.length - 4.0).abs() < 1e-12, "{o:?}");
        let c = Corridor::new(pt(-2.0, -1.0), pt(2.0, -1.0), c.links.clone());
        let o = exact_corridor(&c).unwrap();
        assert!((o.length - 2.0 * 5f64.sqrt()).abs() < 1e-12, "{o:?}");
        assert_eq!(o.p, vec![0.0, 1.0, 0.0]);
    }

    /// A random sleeve of `k` portals: consecutive portals bound a strictly convex
    /// quadrilateral (or a triangle for a fan), the start lies behind the first and the
    /// goal ahead of the last; each link's orientation is drawn at random.
    pub(crate) fn random_sleeve(seed: u64, k: usize) -> Corridor {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        'again: loop {
            let mut theta: f64 = rng.random_range(-3.0..3.0);
            let dir = |t: f64| nalgebra::Vector2::new(t.cos(), t.sin());
            let start = pt(rng.random_range(-5.0..5.0), rng.random_range(-5.0..5.0));
            let mut c = start + dir(theta) * rng.random_range(0.2..3.0);
            let mut portals: Vec<(Point, Point)> = Vec::with_capacity(k);
            for i in 0..k {
                if i > 0 {
                    theta += rng.random_range(-0.8..0.8);
                    c += dir(theta) * rng.random_range(0.2..3.0);
                }
                let n = nalgebra::Vector2::new(-theta.sin(), theta.cos());
                let mut l = c + n * rng.random_range(0.05..3.0);
                let mut r = c - n * rng.random_range(0.05..3.0);
                if i > 0 && rng.random_bool(0.3) {
                    if rng.random_bool(0.5) {
                        l = portals[i - 1].0;
                    } else {
                        r = portals[i - 1].1;
                    }
                }
                portals.push((l, r));
            }
            let goal = c + dir(theta) * rng.random_range(0.2..3.0);
            if k > 0
                && (orient(start, portals[0].0, portals[0].1) != Orientation::Right
                    || orient(goal, portals[k - 1].0, portals[k - 1].1) != Orientation::Left)
            {
                continue 'again;
            }
            for w in portals.windows(2) {
                let mut ring = vec![w[0].0, w[0].1, w[1].1, w[1].0];
                ring.dedup();
                if ring.first() == ring.last() {
                    ring.pop();
                }
                if ring.len() < 3 {
                    continue 'again;
                }
                let m = ring.len();
                if (0..m).any(|j| {
                    orient(ring[j], ring[(j + 1) % m], ring[(j + 2) % m]) != Orientation::Left
                }) {
                    continue 'again;
                }
            }
            let links = portals
                .into_iter()
                .map(|(l, r)| if rng.random_bool(0.5) { (l, r) } else { (r, l) })
                .collect();
            return Corridor::new(start, goal, links);
        }
    }

    /// An independent solver: projected Newton on the smoothed length
    /// `sum sqrt(|P_j+1 - P_j|^2 + eps^2)` (its Hessian is tridiagonal), with Armijo
    /// backtracking and eps driven from 1e-1 down to 1e-10.
    pub(crate) fn projected_newton(c: &Corridor) -> Vec<f64> {
        let k = c.links.len();
        let mut p = vec![0.5; k];
        if k == 0 {
            return p;
        }
        let d: Vec<nalgebra::Vector2<f64>> = c.links.iter().map(|(a, b)| b - a).collect();
        let pos = |p: &[f64], j: usize| -> Point {
            if j == 0 {
                c.start
            } else if j == k + 1 {
                c.goal
            } else {
                c.links[j - 1].0 + d[j - 1] * p[j - 1]
            }
        };
        let value = |p: &[f64], e2: f64| -> f64 {
            (0..=k)
                .map(|j| ((pos(p, j + 1) - pos(p, j)).norm_squared() + e2).sqrt())
                .sum()
        };
        let mut eps = 1e-1;
        while eps > 1e-11 {
            let e2 = eps * eps;
            for _ in 0..100 {
                let mut g = vec![0.0; k];
                let mut diag = vec![1e-14; k];
                let mut off = vec![0.0; k.saturating_sub(1)];
                for j in 0..=k {
                    let u = pos(&p, j + 1) - pos(&p, j);
                    let r = (u.norm_squared() + e2).sqrt();
                    let h = (nalgebra::Matrix2::identity() - u * u.transpose() / (r * r)) / r;
                    if j < k {
                        // P_{j+1} is link j's point (0-based j).
                        g[j] += u.dot(&d[j]) / r;
                        diag[j] += d[j].dot(&(h * d[j]));
                    }
                    if j > 0 {
                        g[j - 1] -= u.dot(&d[j - 1]) / r;
                        diag[j - 1] += d[j - 1].dot(&(h * d[j - 1]));
                    }
                    if j > 0 && j < k {
                        off[j - 1] -= d[j - 1].dot(&(h * d[j]));
                    }
                }
                let free: Vec<bool> = (0..k)
                    .map(|i| !((p[i] <= 0.0 && g[i] > 0.0) || (p[i] >= 1.0 && g[i] < 0.0)))
                    .collect();
                // Thomas algorithm on the free variables (fixed ones decouple).
                let mut cp = vec![0.0; k];
                let mut dp = vec![0.0; k];
                for i in 0..k {
                    if !free[i] {
                        continue;
                    }
                    let (a, prev) = if i > 0 && free[i - 1] {
                        (off[i - 1], true)
                    } else {
                        (0.0, false)
                    };
                    let m = diag[i] - if prev { a * cp[i - 1] } else { 0.0 };
                    cp[i] = if i + 1 < k && free[i + 1] {
                        off[i] / m
                    } else {
                        0.0
                    };
                    dp[i] = (-g[i] - if prev { a * dp[i - 1] } else { 0.0 }) / m;
                }
                let mut step = vec![0.0; k];
                for i in (0..k).rev() {
                    if free[i] {
                        step[i] = dp[i]
                            - if i + 1 < k && free[i + 1] {
                                cp[i] * step[i + 1]
                            } else {
                                0.0
                            };
                    }
                }
                let f0 = value(&p, e2);
                let mut t = 1.0;
                let mut accepted = false;
                while t > 1e-20 {
                    let q: Vec<f64> = (0..k)
                        .map(|i| (p[i] + t * step[i]).clamp(0.0, 1.0))
                        .collect();
                    let decrease: f64 = (0..k).map(|i| g[i] * (q[i] - p[i])).sum();
                    if value(&q, e2) <= f0 + 1e-4 * decrease {
                        let moved = (0..k).map(|i| (q[i] - p[i]).abs()).fold(0.0, f64::max);
                        p = q;
                        accepted = moved > 1e-15;
                        break;
                    }
                    t *= 0.5;
                }
                if !accepted {
                    break;
                }
            }
            eps /= 10.0;
        }
        p
    }

    proptest::proptest! {
        #[test]
        fn funnel_matches_an_independent_solver(seed in proptest::prelude::any::<u64>(), k in 0usize..10) {
            let c = random_sleeve(seed, k);
            let o = exact_corridor(&c).unwrap();
            let p = projected_newton(&c);
            let solver = c.length_at(&p).unwrap();
            let scale = 1.0 + solver;
            // The solver's point is feasible, so the exact optimum cannot be above it...
            proptest::prop_assert!(o.length <= solver + 1e-9 * scale, "funnel {} > solver {}: {:?}", o.length, solver, c);
            // ...and the solver gets within a whisker of it.
            proptest::prop_assert!(solver - o.length <= 1e-6 * scale, "funnel {} < solver {}: {:?}", o.length, solver, c);
            proptest::prop_assert!(o.p.iter().all(|t| (0.0..=1.0).contains(t)));
            proptest::prop_assert_eq!(o.points.len(), k + 2);
        }
    }

    #[test]
    fn non_finite_is_an_error() {
        let c = Corridor::new(pt(f64::NAN, 0.0), pt(1.0, 1.0), vec![]);
        assert_eq!(exact_corridor(&c), Err(CorridorError::NonFinite));
    }
}
