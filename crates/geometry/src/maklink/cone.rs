//! Nearest-first streams of the vertices a vertex could link to: rstar's tree walked
//! best-first, without the subtrees that lie wholly behind the vertex.
//!
//! A vertex that needs a link has a free angle above 180°, so what lies behind it (the
//! obstacle's side, swept from its last free ray to its first) is a convex wedge. A box
//! of the tree inside that open wedge holds no vertex the stream's owner could link to,
//! and is never opened. Without this, a vertex of a convex obstacle with n vertices (a
//! circle) streams through all n of them, none of which it sees: O(n²) in all.

use std::cmp::{Ordering, Reverse};
use std::collections::BinaryHeap;

use rstar::primitives::GeomWithData;
use rstar::{AABB, ParentNode, RTree, RTreeNode};

use super::fan::strictly_inside;
use crate::Point;

/// A vertex of the tree: its position and its id.
pub(super) type Vertex = GeomWithData<[f64; 2], usize>;

/// The vertices of a tree in order of distance from a point (ties by id), skipping every
/// subtree inside a convex wedge at that point.
pub(super) struct ConeStream<'t> {
    at: Point,
    /// The wedge behind the point, swept counter-clockwise from the ray towards the
    /// first to the ray towards the second; `None` where there is none to skip.
    behind: Option<(Point, Point)>,
    heap: BinaryHeap<Reverse<Entry<'t>>>,
}

enum Item<'t> {
    Node(&'t ParentNode<Vertex>),
    Leaf(&'t Vertex),
}

struct Entry<'t> {
    distance_2: f64,
    /// Nodes before leaves at one distance, so that every leaf at that distance is
    /// known before the first is given; leaves then by id.
    order: (bool, usize),
    item: Item<'t>,
}

impl PartialEq for Entry<'_> {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Entry<'_> {}
impl PartialOrd for Entry<'_> {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Entry<'_> {
    fn cmp(&self, other: &Self) -> Ordering {
        self.distance_2
            .total_cmp(&other.distance_2)
            .then(self.order.cmp(&other.order))
    }
}

impl<'t> ConeStream<'t> {
    /// The stream of `tree`'s vertices from `at`. `free` are the first and last rays of
    /// the point's free angle (counter-clockwise): where that angle is above 180°, the
    /// wedge from the last to the first is skipped.
    pub(super) fn new(tree: &'t RTree<Vertex>, at: Point, free: (Point, Point)) -> Self {
        let (first, last) = free;
        let behind = super::fan::is_reflex(at, first, last).then_some((last, first));
        let mut stream = ConeStream {
            at,
            behind,
            heap: BinaryHeap::new(),
        };
        stream.push_node(tree.root());
        stream
    }

    fn push_node(&mut self, node: &'t ParentNode<Vertex>) {
        let envelope = node.envelope();
        if self.is_behind(&envelope) {
            return;
        }
        let distance_2 = envelope.distance_2(&[self.at.x, self.at.y]);
        self.heap.push(Reverse(Entry {
            distance_2,
            order: (false, 0),
            item: Item::Node(node),
        }));
    }

    /// Whether the whole box lies strictly inside the wedge behind the point (the wedge
    /// is convex, so its four corners decide).
    fn is_behind(&self, envelope: &AABB<[f64; 2]>) -> bool {
        let (lo, hi) = (envelope.lower(), envelope.upper());
        [
            Point::new(lo[0], lo[1]),
            Point::new(hi[0], lo[1]),
            Point::new(hi[0], hi[1]),
            Point::new(lo[0], hi[1]),
        ]
        .iter()
        .all(|&c| self.is_point_behind(c))
    }

    /// Whether `p` lies strictly inside the wedge behind the point.
    fn is_point_behind(&self, p: Point) -> bool {
        self.behind
            .is_some_and(|(from, to)| strictly_inside(self.at, from, to, p))
    }
}

impl<'t> Iterator for ConeStream<'t> {
    type Item = &'t Vertex;

    fn next(&mut self) -> Option<&'t Vertex> {
        while let Some(Reverse(entry)) = self.heap.pop() {
            match entry.item {
                Item::Leaf(v) => return Some(v),
                Item::Node(node) => {
                    for child in node.children() {
                        match child {
                            RTreeNode::Parent(p) => self.push_node(p),
                            RTreeNode::Leaf(v) => {
                                let &[x, y] = v.geom();
                                if self.is_point_behind(Point::new(x, y)) {
                                    continue;
                                }
                                let (dx, dy) = (x - self.at.x, y - self.at.y);
                                self.heap.push(Reverse(Entry {
                                    distance_2: dx * dx + dy * dy,
                                    order: (true, v.data),
                                    item: Item::Leaf(v),
                                }));
                            }
                        }
                    }
                }
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tree(points: &[Point]) -> RTree<Vertex> {
        RTree::bulk_load(
            points
                .iter()
                .enumerate()
                .map(|(i, p)| GeomWithData::new([p.x, p.y], i))
                .collect(),
        )
    }

    /// Without a wedge, the stream is every vertex nearest first, ties by id.
    #[test]
    fn nearest_first_with_ties_by_id() {
        let points: Vec<Point> = (0..200)
            .map(|i| Point::new(f64::from(i % 17) - 8.0, f64::from(i % 13) - 6.0))
            .collect();
        let t = tree(&points);
        let at = Point::new(0.25, 0.5);
        // A straight angle: nothing is skipped.
        let free = (Point::new(1.0, 0.5), Point::new(-1.0, 0.5));
        let got: Vec<usize> = ConeStream::new(&t, at, free).map(|v| v.data).collect();
        let mut want: Vec<usize> = (0..points.len()).collect();
        want.sort_by(|&a, &b| {
            let d = |i: usize| {
                let q = points[i] - at;
                q.x * q.x + q.y * q.y
            };
            d(a).total_cmp(&d(b)).then(a.cmp(&b))
        });
        assert_eq!(got, want);
    }

    /// With a reflex free angle, exactly the vertices strictly behind are skipped, the
    /// rest come in the same order.
    #[test]
    fn skips_exactly_what_lies_strictly_behind() {
        let n = 400;
        let points: Vec<Point> = (0..n)
            .map(|i| {
                let a = std::f64::consts::TAU * f64::from(i) / f64::from(n);
                Point::new(50.0 * a.cos(), 50.0 * a.sin())
            })
            .chain((0..50).map(|i| Point::new(60.0 + f64::from(i), f64::from(i) - 25.0)))
            .collect();
        let t = tree(&points);
        // Vertex 0 of the circle (at (50, 0)), free outside: from the previous vertex
        // round to the next one, counter-clockwise over the outside.
        let at = points[0];
        let free = (points[n as usize - 1], points[1]);
        let got: Vec<usize> = ConeStream::new(&t, at, free).map(|v| v.data).collect();
        let all: Vec<usize> =
            ConeStream::new(&t, at, (Point::new(60.0, 1.0), Point::new(40.0, 1.0)))
                .map(|v| v.data)
                .collect();
        let want: Vec<usize> = all
            .into_iter()
            .filter(|&i| !strictly_inside(at, free.1, free.0, points[i]))
            .collect();
        assert_eq!(got, want);
        // Only the vertex itself, its two neighbours and the points outside remain.
        assert_eq!(got.len(), 3 + 50, "{got:?}");
    }
}
