//! A segment index over parry's BVH: which stored segments a query segment may meet.

use parry2d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};
use parry2d_f64::query::{Ray, RayCast};

use crate::Point;

/// Segments in a BVH, queried by segment. The filter is conservative: boxes are loosened
/// by a margin so that rounding in the box test can never hide a real contact; the exact
/// decision is the caller's, with [`crate::predicates`].
pub(crate) struct SegmentIndex {
    bvh: Bvh,
    segments: Vec<(Point, Point)>,
    margin: f64,
}

impl SegmentIndex {
    /// An index of `segments`, whose boxes are loosened by `margin` (map units).
    pub(crate) fn new(segments: Vec<(Point, Point)>, margin: f64) -> Self {
        let boxes: Vec<Aabb> = segments
            .iter()
            .map(|&(a, b)| segment_box(a, b, margin))
            .collect();
        let bvh = Bvh::from_leaves(BvhBuildStrategy::Binned, &boxes);
        SegmentIndex {
            bvh,
            segments,
            margin,
        }
    }

    /// Adds a segment; returns its index.
    pub(crate) fn push(&mut self, a: Point, b: Point) -> usize {
        let id = self.segments.len();
        self.bvh.insert(segment_box(a, b, self.margin), id as u32);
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
        let query_box = segment_box(a, b, self.margin);
        let ray = Ray::new(a, b - a);
        for leaf in self.bvh.leaves(|node| {
            let aabb = node.aabb();
            aabb.intersects(&query_box) && aabb.intersects_local_ray(&ray, 1.0)
        }) {
            let id = leaf as usize;
            if !visit(id, self.segments[id]) {
                return false;
            }
        }
        true
    }
}

fn segment_box(a: Point, b: Point, margin: f64) -> Aabb {
    Aabb::new(
        Point::new(a.x.min(b.x), a.y.min(b.y)),
        Point::new(a.x.max(b.x), a.y.max(b.y)),
    )
    .loosened(margin)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_crossing_and_skips_far_segments() {
        let mut index = SegmentIndex::new(
            vec![
                (Point::new(0.0, 0.0), Point::new(10.0, 10.0)),
                (Point::new(100.0, 0.0), Point::new(110.0, 0.0)),
            ],
            1e-7,
        );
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
}
