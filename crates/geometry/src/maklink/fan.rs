//! Angular sectors around a point, decided with exact orientation tests.

use crate::Point;
use crate::predicates::{Orientation, orient};

/// Whether the direction `v -> q` lies strictly inside the sector swept counter-clockwise
/// from the ray `v -> a` to the ray `v -> b` (rays from `v` through `a` and `b`).
///
/// Exact for any sector size, including reflex ones and exactly 180°. A direction along
/// either bounding ray is not strictly inside.
pub(crate) fn strictly_inside(v: Point, a: Point, b: Point, q: Point) -> bool {
    let oa = orient(v, a, q);
    let ob = orient(v, b, q);
    match orient(v, a, b) {
        // Convex sector: left of the first ray, right of the second.
        Orientation::Left => oa == Orientation::Left && ob == Orientation::Right,
        // Straight (180°) or degenerate: the open half-plane to the left of `v -> a`.
        Orientation::Collinear => {
            if same_direction(v, a, b) {
                // A full turn: everything but the ray itself.
                !(oa == Orientation::Collinear && same_direction(v, a, q))
            } else {
                oa == Orientation::Left
            }
        }
        // Reflex sector: not in the closed convex complement swept from `b` to `a`.
        Orientation::Right => {
            let in_closed_complement = (ob == Orientation::Left
                || (ob == Orientation::Collinear && same_direction(v, b, q)))
                && (oa == Orientation::Right
                    || (oa == Orientation::Collinear && same_direction(v, a, q)));
            !in_closed_complement
        }
    }
}

/// Whether the sector swept counter-clockwise from `v -> a` to `v -> b` is larger than 180°.
pub(crate) fn is_reflex(v: Point, a: Point, b: Point) -> bool {
    match orient(v, a, b) {
        Orientation::Right => true,
        Orientation::Left => false,
        // Exactly 180° is not larger than 180°; a full turn is.
        Orientation::Collinear => same_direction(v, a, b),
    }
}

/// For `a` and `b` collinear with `v`: whether they lie on the same side of `v`.
fn same_direction(v: Point, a: Point, b: Point) -> bool {
    (a - v).dot(&(b - v)) > 0.0
}

/// The incident directions at an obstacle vertex, counter-clockwise over its free side:
/// first the previous polygon vertex, then the links in angular order, last the next
/// polygon vertex. Consecutive entries bound the vertex's free sectors.
#[derive(Clone, Debug)]
pub(crate) struct Fan {
    rays: Vec<Point>,
}

impl Fan {
    /// The fan of a polygon vertex with neighbours `prev` and `next` (counter-clockwise).
    pub(crate) fn new(prev: Point, next: Point) -> Self {
        Fan {
            rays: vec![prev, next],
        }
    }

    /// The rays: previous vertex, links counter-clockwise, next vertex.
    pub(crate) fn rays(&self) -> &[Point] {
        &self.rays
    }

    /// The free sector strictly containing direction `v -> q`, if any.
    pub(crate) fn sector_of(&self, v: Point, q: Point) -> Option<usize> {
        self.rays
            .windows(2)
            .position(|w| strictly_inside(v, w[0], w[1], q))
    }

    /// Whether sector `i` is larger than 180°.
    pub(crate) fn sector_is_reflex(&self, v: Point, i: usize) -> bool {
        is_reflex(v, self.rays[i], self.rays[i + 1])
    }

    /// Whether any free sector is larger than 180°.
    pub(crate) fn has_reflex(&self, v: Point) -> bool {
        (0..self.rays.len() - 1).any(|i| self.sector_is_reflex(v, i))
    }

    /// Splits sector `i` by the direction towards `q`.
    pub(crate) fn split(&mut self, i: usize, q: Point) {
        self.rays.insert(i + 1, q);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn convex_reflex_and_straight_sectors() {
        let o = p(0.0, 0.0);
        let east = p(1.0, 0.0);
        let north = p(0.0, 1.0);
        let west = p(-1.0, 0.0);
        // 90° from east to north.
        assert!(strictly_inside(o, east, north, p(1.0, 1.0)));
        assert!(!strictly_inside(o, east, north, p(-1.0, 1.0)));
        assert!(!strictly_inside(o, east, north, p(2.0, 0.0)));
        // 270° from north to east (the long way).
        assert!(strictly_inside(o, north, east, p(-1.0, -1.0)));
        assert!(strictly_inside(o, north, east, p(-1.0, 0.0)));
        assert!(!strictly_inside(o, north, east, p(1.0, 1.0)));
        assert!(!strictly_inside(o, north, east, p(0.0, 5.0)));
        assert!(strictly_inside(o, north, east, p(0.0, -5.0)));
        assert!(is_reflex(o, north, east));
        assert!(!is_reflex(o, east, north));
        // 180° from east to west.
        assert!(strictly_inside(o, east, west, p(0.0, 1.0)));
        assert!(!strictly_inside(o, east, west, p(0.0, -1.0)));
        assert!(!is_reflex(o, east, west));
    }

    #[test]
    fn fan_splits_the_free_side() {
        // Corner (0,0) of the square [0,1]^2 listed counter-clockwise: prev (0,1), next (1,0).
        let v = p(0.0, 0.0);
        let mut fan = Fan::new(p(0.0, 1.0), p(1.0, 0.0));
        assert!(fan.has_reflex(v));
        assert_eq!(fan.sector_of(v, p(0.5, 0.5)), None, "into the obstacle");
        let i = fan.sector_of(v, p(-1.0, -1.0)).unwrap();
        assert!(fan.sector_is_reflex(v, i));
        fan.split(i, p(-1.0, -1.0));
        assert!(!fan.has_reflex(v), "two 135° sectors remain");
    }
}
