//! A segment index over parry's BVH: which stored segments a query segment may meet.

use parry2d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};
use parry2d_f64::query::{Ray, RayCast};

use crate::Point;

/// Segments in a BVH, queried by segment. The filter is conservative: every box (stored
/// and query) is loosened by [`RELATIVE_MARGIN`] times the magnitude of its own
/// coordinates, so that rounding in the ray-box test can never hide a real contact; the
/// exact decision is the caller's, with [`crate::predicates`]. The margins are local:
/// a map whose walls lie far away keeps boxes as tight as one at the origin.
pub(crate) struct SegmentIndex {
    bvh: Bvh,
    segments: Vec<(Point, Point)>,
}

/// A box's margin as a fraction of the largest magnitude among its coordinates: some
/// 4,500 units in the last place, far above the few that the ray-box test rounds by.
pub(crate) const RELATIVE_MARGIN: f64 = 1e-12;

impl SegmentIndex {
    /// An index of `segments`.
    pub(crate) fn new(segments: Vec<(Point, Point)>) -> Self {
        let boxes: Vec<Aabb> = segments.iter().map(|&(a, b)| segment_box(a, b)).collect();
        let bvh = Bvh::from_leaves(BvhBuildStrategy::Binned, &boxes);
        SegmentIndex { bvh, segments }
    }

    /// Adds a segment; returns its index.
    pub(crate) fn push(&mut self, a: Point, b: Point) -> usize {
        let id = self.segments.len();
        self.bvh.insert(segment_box(a, b), id as u32);
        self.segments.push((a, b));
        id
    }

    /// Calls `visit(id, segment)` for each stored segment whose loosened box the query
    /// segment `ab` meets, until `visit` returns `false`. Returns `false` if stopped early.
    pub(crate) fn for_each_near(
        &self,
        a: Point,
        b: Point,
        mut visit: impl FnMut(usize, (Point, Point)) -> bool,
    ) -> bool {
        if self.segments.is_empty() {
            return true;
        }
        // The box test is exact (comparisons of exact bounds); the ray test rounds by a
        // few units in the last place of the query's and the box's coordinates, which
        // the box's own margin and the query's, added to the box here, cover.
        let query_box = segment_box(a, b);
        let query_margin = margin(a, b);
        let ray = Ray::new(a, b - a);
        for leaf in self.bvh.leaves(|node| {
            let aabb = node.aabb();
            aabb.intersects(&query_box)
                && aabb.loosened(query_margin).intersects_local_ray(&ray, 1.0)
        }) {
            let id = leaf as usize;
            if !visit(id, self.segments[id]) {
                return false;
            }
        }
        true
    }
}

/// The box of `ab`, loosened by its local margin (at least the smallest normal number,
/// for segments at the origin).
fn segment_box(a: Point, b: Point) -> Aabb {
    Aabb::new(
        Point::new(a.x.min(b.x), a.y.min(b.y)),
        Point::new(a.x.max(b.x), a.y.max(b.y)),
    )
    .loosened(margin(a, b))
}

/// [`RELATIVE_MARGIN`] times the largest coordinate magnitude of `a` and `b`.
fn margin(a: Point, b: Point) -> f64 {
    (RELATIVE_MARGIN * magnitude(a, b)).max(f64::MIN_POSITIVE)
}

/// The largest coordinate magnitude of `a` and `b`: the scale of their rounding.
fn magnitude(a: Point, b: Point) -> f64 {
    a.coords.abs().max().max(b.coords.abs().max())
}

/// How close a generated link `ab` may pass to an obstacle vertex that is not its end in
/// the passes that skip slivers: [`RELATIVE_CLEARANCE`] times the magnitude of its ends'
/// coordinates (the scale at which a cell's points round onto an obstacle), so local to
/// the link, not a fraction of the map's extent.
pub(crate) fn clearance(a: Point, b: Point) -> f64 {
    RELATIVE_CLEARANCE * magnitude(a, b)
}

/// See [`clearance`].
pub(crate) const RELATIVE_CLEARANCE: f64 = 1e-10;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_crossing_and_skips_far_segments() {
        let mut index = SegmentIndex::new(vec![
            (Point::new(0.0, 0.0), Point::new(10.0, 10.0)),
            (Point::new(100.0, 0.0), Point::new(110.0, 0.0)),
        ]);
        let pushed = index.push(Point::new(5.0, 0.0), Point::new(5.0, 1.0));
        assert_eq!(pushed, 2);
        let mut seen = Vec::new();
        index.for_each_near(Point::new(0.0, 10.0), Point::new(10.0, 0.0), |id, _| {
            seen.push(id);
            true
        });
        assert_eq!(seen, vec![0]);
        // The filter is by boxes: segment 0's box holds the query, so it may be offered
        // too; the far segment 1 never is.
        let mut seen = Vec::new();
        index.for_each_near(Point::new(4.0, 0.5), Point::new(6.0, 0.5), |id, _| {
            seen.push(id);
            true
        });
        seen.sort();
        assert!(seen.contains(&2) && !seen.contains(&1), "{seen:?}");
    }

    /// A wall 1e11 away: the query from it touches a small segment's end exactly, and
    /// the ray test, rounding at the wall's scale, must still offer it; a small query
    /// beside the small segments keeps the filter tight (boxes loosened by their own
    /// scale, not the map's).
    #[test]
    fn far_walls_keep_contacts_and_tight_boxes() {
        let index = SegmentIndex::new(vec![
            (Point::new(5.0, 5.0), Point::new(6.0, 7.0)),
            (Point::new(20.0, 0.0), Point::new(20.0, 1.0)),
        ]);
        let mut seen = Vec::new();
        index.for_each_near(Point::new(-1e11, -1e11), Point::new(10.0, 10.0), |id, _| {
            seen.push(id);
            true
        });
        assert_eq!(seen, vec![0]);
        let mut seen = Vec::new();
        index.for_each_near(
            Point::new(19.0, 1.0 + 1e-9),
            Point::new(21.0, 1.0 + 1e-9),
            |id, _| {
                seen.push(id);
                true
            },
        );
        assert!(seen.is_empty(), "{seen:?}");
    }
}
