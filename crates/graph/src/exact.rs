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

    #[test]
    fn non_finite_is_an_error() {
        let c = Corridor::new(pt(f64::NAN, 0.0), pt(1.0, 1.0), vec![]);
        assert_eq!(exact_corridor(&c), Err(CorridorError::NonFinite));
    }
}
