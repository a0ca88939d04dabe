//! Robust geometric predicates: every sign that decides topology goes through here.
//!
//! Orientation uses Shewchuk's adaptive-precision `orient2d` (the `robust` crate), so
//! the answer is the exact sign of the determinant for the given `f64` inputs.

use crate::Point;

/// The side of a directed line a point lies on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Orientation {
    /// Counter-clockwise turn: the point is to the left.
    Left,
    /// Clockwise turn: the point is to the right.
    Right,
    /// The three points are exactly collinear.
    Collinear,
}

/// Exact orientation of `c` with respect to the directed line `a -> b`.
pub fn orient(a: Point, b: Point, c: Point) -> Orientation {
    let det = robust::orient2d(coord(a), coord(b), coord(c));
    if det > 0.0 {
        Orientation::Left
    } else if det < 0.0 {
        Orientation::Right
    } else {
        Orientation::Collinear
    }
}

/// The adaptive-precision determinant itself: positive when `a, b, c` turn left.
/// Its sign is exact; its magnitude is twice the signed triangle area.
pub fn orient_det(a: Point, b: Point, c: Point) -> f64 {
    robust::orient2d(coord(a), coord(b), coord(c))
}

fn coord(p: Point) -> robust::Coord<f64> {
    robust::Coord { x: p.x, y: p.y }
}

/// How two closed segments meet.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SegmentContact {
    /// No common point.
    Disjoint,
    /// They cross at a single point interior to both.
    Proper,
    /// They share a point that is an endpoint of at least one of them, or they overlap
    /// collinearly.
    Touch,
}

/// Exact classification of how segments `a0a1` and `b0b1` meet.
pub fn segment_contact(a0: Point, a1: Point, b0: Point, b1: Point) -> SegmentContact {
    let o1 = orient(a0, a1, b0);
    let o2 = orient(a0, a1, b1);
    let o3 = orient(b0, b1, a0);
    let o4 = orient(b0, b1, a1);
    use Orientation::{Collinear, Left, Right};
    let straddles =
        |x: Orientation, y: Orientation| matches!((x, y), (Left, Right) | (Right, Left));
    if straddles(o1, o2) && straddles(o3, o4) {
        return SegmentContact::Proper;
    }
    let touches = (o1 == Collinear && on_collinear_segment(a0, a1, b0))
        || (o2 == Collinear && on_collinear_segment(a0, a1, b1))
        || (o3 == Collinear && on_collinear_segment(b0, b1, a0))
        || (o4 == Collinear && on_collinear_segment(b0, b1, a1));
    if touches {
        SegmentContact::Touch
    } else {
        SegmentContact::Disjoint
    }
}

/// Whether `p`, known to be collinear with `a` and `b`, lies on the closed segment `ab`.
pub fn on_collinear_segment(a: Point, b: Point, p: Point) -> bool {
    p.x >= a.x.min(b.x) && p.x <= a.x.max(b.x) && p.y >= a.y.min(b.y) && p.y <= a.y.max(b.y)
}

/// Whether `p` lies on the closed segment `ab` (exact).
pub fn on_segment(a: Point, b: Point, p: Point) -> bool {
    orient(a, b, p) == Orientation::Collinear && on_collinear_segment(a, b, p)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn orientation_signs() {
        assert_eq!(
            orient(p(0.0, 0.0), p(1.0, 0.0), p(0.0, 1.0)),
            Orientation::Left
        );
        assert_eq!(
            orient(p(0.0, 0.0), p(1.0, 0.0), p(0.0, -1.0)),
            Orientation::Right
        );
        assert_eq!(
            orient(p(0.0, 0.0), p(1.0, 1.0), p(3.0, 3.0)),
            Orientation::Collinear
        );
    }

    #[test]
    fn orientation_is_exact_near_degeneracy() {
        // A naive determinant gets this wrong: the point is a hair off the line.
        let a = p(0.5, 0.5);
        let b = p(12.0, 12.0);
        let c = p(24.0, 24.000000000000004);
        assert_eq!(orient(a, b, c), Orientation::Left);
    }

    #[test]
    fn segment_contacts() {
        let o = p(0.0, 0.0);
        assert_eq!(
            segment_contact(o, p(2.0, 2.0), p(0.0, 2.0), p(2.0, 0.0)),
            SegmentContact::Proper
        );
        assert_eq!(
            segment_contact(o, p(2.0, 2.0), p(1.0, 1.0), p(2.0, 0.0)),
            SegmentContact::Touch
        );
        assert_eq!(
            segment_contact(o, p(1.0, 0.0), p(2.0, 0.0), p(3.0, 0.0)),
            SegmentContact::Disjoint
        );
        assert_eq!(
            segment_contact(o, p(2.0, 0.0), p(1.0, 0.0), p(3.0, 0.0)),
            SegmentContact::Touch
        );
    }
}
