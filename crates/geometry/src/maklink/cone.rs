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

use foldhash::{HashMap, HashMapExt};

use rstar::primitives::GeomWithData;
use rstar::{AABB, ParentNode, RTree, RTreeNode};

use crate::Point;
use crate::predicates::{Orientation, orient};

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

/// A subtree or a vertex, by the squared distance of its box from the point.
struct Entry<'t> {
    distance_2: f64,
    node: &'t RTreeNode<Vertex>,
}

impl Entry<'_> {
    /// Subtrees before vertices at one distance, so that every vertex at that distance
    /// is known before the first is given; vertices then by id.
    fn order(&self) -> (bool, usize) {
        match self.node {
            RTreeNode::Leaf(v) => (true, v.data),
            RTreeNode::Parent(_) => (false, 0),
        }
    }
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
            .then_with(|| self.order().cmp(&other.order()))
    }
}

impl<'t> ConeStream<'t> {
    /// The stream of `tree`'s vertices from `at`. `free` are the first and last rays of
    /// the point's free angle (counter-clockwise): where that angle is above 180° (and
    /// short of a full turn), the wedge from the last to the first is skipped.
    pub(super) fn new(tree: &'t RTree<Vertex>, at: Point, free: (Point, Point)) -> Self {
        Self::with_heap(tree, at, free, BinaryHeap::new())
    }

    /// [`ConeStream::new`] on an empty heap to reuse (its allocation).
    fn with_heap(
        tree: &'t RTree<Vertex>,
        at: Point,
        free: (Point, Point),
        mut heap: BinaryHeap<Reverse<Entry<'t>>>,
    ) -> Self {
        heap.clear();
        let (first, last) = free;
        // A reflex angle short of a full turn leaves a convex wedge behind; a full turn
        // (both rays one way) leaves none.
        let behind = (orient(at, first, last) == Orientation::Right).then_some((last, first));
        let mut stream = ConeStream { at, behind, heap };
        stream.push_children(tree.root());
        stream
    }

    /// Pushes the children of `node` that do not lie behind the point.
    fn push_children(&mut self, node: &'t ParentNode<Vertex>) {
        let at = [self.at.x, self.at.y];
        for child in node.children() {
            let distance_2 = match child {
                RTreeNode::Parent(p) => {
                    let envelope = p.envelope();
                    if self.is_behind(&envelope) {
                        continue;
                    }
                    envelope.distance_2(&at)
                }
                RTreeNode::Leaf(v) => {
                    let &[x, y] = v.geom();
                    if self.is_point_behind(Point::new(x, y)) {
                        continue;
                    }
                    let (dx, dy) = (x - at[0], y - at[1]);
                    dx * dx + dy * dy
                }
            };
            self.heap.push(Reverse(Entry {
                distance_2,
                node: child,
            }));
        }
    }

    /// Whether the whole box lies strictly inside the wedge behind the point. The wedge
    /// is convex: the open half-plane left of its first ray and the one right of its
    /// last, and a box lies inside a half-plane when its corner deepest the other way
    /// does (the signs of exact differences pick that corner).
    fn is_behind(&self, envelope: &AABB<[f64; 2]>) -> bool {
        let Some((from, to)) = self.behind else {
            return false;
        };
        let (lo, hi) = (envelope.lower(), envelope.upper());
        let v = self.at;
        let pick = |low: f64, high: f64, take_high: bool| if take_high { high } else { low };
        // Least to the left of `v -> from`.
        let (fx, fy) = (from.x - v.x, from.y - v.y);
        let least_left = Point::new(pick(lo[0], hi[0], fy > 0.0), pick(lo[1], hi[1], fx < 0.0));
        // Least to the right of `v -> to`.
        let (tx, ty) = (to.x - v.x, to.y - v.y);
        let least_right = Point::new(pick(lo[0], hi[0], ty < 0.0), pick(lo[1], hi[1], tx > 0.0));
        orient(v, from, least_left) == Orientation::Left
            && orient(v, to, least_right) == Orientation::Right
    }

    /// Whether `p` lies strictly inside the wedge behind the point (convex: left of its
    /// first ray, right of its last).
    fn is_point_behind(&self, p: Point) -> bool {
        self.behind.is_some_and(|(from, to)| {
            orient(self.at, from, p) == Orientation::Left
                && orient(self.at, to, p) == Orientation::Right
        })
    }
}

impl<'t> Iterator for ConeStream<'t> {
    type Item = &'t Vertex;

    fn next(&mut self) -> Option<&'t Vertex> {
        while let Some(Reverse(entry)) = self.heap.pop() {
            match entry.node {
                RTreeNode::Leaf(v) => return Some(v),
                RTreeNode::Parent(p) => self.push_children(p),
            }
        }
        None
    }
}

/// How many vertices of a stream [`Streams`] keeps ready: most streams end (their
/// vertex gets its link) within the first few.
const BATCH: usize = 8;

/// The streams of many vertices of one tree, kept cheaply: a vertex's first [`BATCH`]
/// vertices are found at once with a heap shared by all (so a stream costs no
/// allocation of its own), and only a stream read past them is opened again as a
/// [`ConeStream`] (skipping what was read). A stream's sequence depends on nothing but
/// the tree's vertices, the point and the wedge skipped (every vertex not strictly
/// behind, by squared distance, then by id), so this gives what one [`ConeStream`] per
/// vertex would.
pub(super) struct Streams<'t> {
    tree: &'t RTree<Vertex>,
    /// [`BATCH`] slots per vertex: the ids of its stream's first vertices.
    batches: Vec<usize>,
    /// Per vertex: how many of its batch were read, and how many it holds (fewer than
    /// [`BATCH`]: the stream ends there).
    read: Vec<u8>,
    held: Vec<u8>,
    /// The streams read past their batch.
    reopened: HashMap<usize, ConeStream<'t>>,
    scratch: BinaryHeap<Reverse<Entry<'t>>>,
}

impl<'t> Streams<'t> {
    /// Room for the streams of `n` vertices (ids `0..n`), none open.
    pub(super) fn new(tree: &'t RTree<Vertex>, n: usize) -> Self {
        Streams {
            tree,
            batches: vec![0; n * BATCH],
            read: vec![0; n],
            held: vec![0; n],
            reopened: HashMap::new(),
            scratch: BinaryHeap::new(),
        }
    }

    /// Opens the stream of vertex `g` at `at` with free rays `free`, as
    /// [`ConeStream::new`].
    pub(super) fn open(&mut self, g: usize, at: Point, free: (Point, Point)) {
        let heap = std::mem::take(&mut self.scratch);
        let mut stream = ConeStream::with_heap(self.tree, at, free, heap);
        let slots = &mut self.batches[g * BATCH..(g + 1) * BATCH];
        let mut held = 0;
        for (slot, v) in slots.iter_mut().zip(stream.by_ref()) {
            *slot = v.data;
            held += 1;
        }
        self.read[g] = 0;
        self.held[g] = held;
        self.scratch = stream.heap;
    }

    /// The next vertex of `g`'s stream (opened with the same `at` and `free`), or
    /// `None` at its end or once closed.
    pub(super) fn next(&mut self, g: usize, at: Point, free: (Point, Point)) -> Option<usize> {
        let read = usize::from(self.read[g]);
        if read < usize::from(self.held[g]) {
            self.read[g] += 1;
            return Some(self.batches[g * BATCH + read]);
        }
        if read < BATCH {
            return None;
        }
        let tree = self.tree;
        let stream = self.reopened.entry(g).or_insert_with(|| {
            let mut stream = ConeStream::new(tree, at, free);
            stream.by_ref().take(BATCH).for_each(drop);
            stream
        });
        stream.next().map(|v| v.data)
    }

    /// Ends `g`'s stream: it gives nothing more.
    pub(super) fn close(&mut self, g: usize) {
        self.read[g] = 0;
        self.held[g] = 0;
        self.reopened.remove(&g);
    }
}

#[cfg(test)]
mod tests {
    use super::super::fan::strictly_inside;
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

    /// The two-corner box test agrees with "all four corners strictly inside" on
    /// random wedges and boxes, degenerate ones (boxes of zero width, corners on a
    /// ray) included.
    #[test]
    fn box_test_matches_the_four_corners() {
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            f64::from((state % 21) as u32) - 10.0
        };
        let t = tree(&[Point::new(0.0, 0.0)]);
        let mut pruned = 0;
        for _ in 0..20_000 {
            let at = Point::new(next(), next());
            let (first, last) = (Point::new(next(), next()), Point::new(next(), next()));
            if first == at || last == at {
                continue;
            }
            let stream = ConeStream::new(&t, at, (first, last));
            let (x0, x1, y0, y1) = (next(), next(), next(), next());
            let envelope = AABB::from_corners([x0.min(x1), y0.min(y1)], [x0.max(x1), y0.max(y1)]);
            let (lo, hi) = (envelope.lower(), envelope.upper());
            let corners = [
                Point::new(lo[0], lo[1]),
                Point::new(hi[0], lo[1]),
                Point::new(hi[0], hi[1]),
                Point::new(lo[0], hi[1]),
            ];
            let want =
                stream.behind.is_some() && corners.iter().all(|&c| stream.is_point_behind(c));
            assert_eq!(
                stream.is_behind(&envelope),
                want,
                "{at:?} {first:?} {last:?} {envelope:?}"
            );
            pruned += usize::from(want);
        }
        assert!(pruned > 1000, "{pruned}");
    }

    /// Many streams read in turns, some past their batch, some closed early, give
    /// what one `ConeStream` each gives.
    #[test]
    fn streams_match_one_cone_stream_each() {
        let points: Vec<Point> = (0..300)
            .map(|i| Point::new(f64::from(i % 19) * 1.5, f64::from(i % 23) - 3.0))
            .collect();
        let t = tree(&points);
        let free = |g: usize| {
            let p = points[g];
            // A reflex angle with its wedge behind pointing a different way per vertex.
            let a = f64::from(g as u32) * 0.7;
            let (c, s) = (a.cos(), a.sin());
            (
                Point::new(p.x + c - s, p.y + s + c),
                Point::new(p.x + c + s, p.y + s - c),
            )
        };
        let owners: Vec<usize> = (0..points.len()).step_by(7).collect();
        let mut streams = Streams::new(&t, points.len());
        let mut want: Vec<Vec<usize>> = Vec::new();
        for &g in &owners {
            streams.open(g, points[g], free(g));
            want.push(
                ConeStream::new(&t, points[g], free(g))
                    .map(|v| v.data)
                    .collect(),
            );
        }
        let mut got: Vec<Vec<usize>> = vec![Vec::new(); owners.len()];
        for round in 0..3 * BATCH {
            for (k, &g) in owners.iter().enumerate() {
                // Stream k reads k % 4 + 1 vertices a round; every fifth closes early.
                for _ in 0..k % 4 + 1 {
                    if k % 5 == 4 && round == BATCH / 2 {
                        streams.close(g);
                    }
                    if let Some(h) = streams.next(g, points[g], free(g)) {
                        got[k].push(h);
                    }
                }
            }
        }
        for (k, (got, want)) in got.iter().zip(&want).enumerate() {
            if k % 5 == 4 {
                assert!(got.len() < want.len() && want.starts_with(got), "{k}");
            } else {
                assert!(got.len() > BATCH, "{k}: {}", got.len());
                assert!(want.starts_with(got), "{k}: {got:?} {want:?}");
            }
        }
    }
}
