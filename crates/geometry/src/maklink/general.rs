//! MAKLINK on any free space ([`maklink_space`]): the rule of [`super`] with the rings
//! of a [`FreeSpace`] in place of the obstacles and the walls.
//!
//! # The rule, generalized
//! Every ring vertex is a *corner* with the two ring edges bounding its free wedge:
//! holes as they run (free outside), outer rings reversed (free inside). A corner needs
//! links while it has a free sector above 180° (a convex corner of a hole, a reflex
//! corner of an outer ring). Candidates from such a corner: the ring vertices it sees
//! through free space, and its perpendicular feet on outer-ring edges (strictly inside
//! the edge; the generalization of "perpendicular onto a wall"). A link touches rings
//! only at its own ends, never crosses or overlaps an accepted link, and is accepted,
//! shortest first, only if it splits a free sector above 180° at one of its vertex
//! ends. Ties in length go by corner indices (holes of every component first, then the
//! outer rings, each in ring order), feet after vertices, then by `foot_rank`.
//!
//! Convex corners of outer rings (free angle below 180°: a rectangle's corners) are not
//! vertex candidates in the first passes: they play the part of the bounds' corners in
//! the rectangular rule, which are wall points there. With the widened candidates (as
//! in [`super`]: every corner of the current subdivision, that is every outer-ring
//! vertex and every link end on an outer-ring edge, for the corners still unresolved)
//! the construction always completes. On a rectangular map without pinned links this is
//! the rectangular construction step for step: the same candidates in the same order,
//! the same sliver and clearance tests, the same passes, the same order of ties (two
//! feet of one vertex at the same distance: left, right, bottom, top), so the same
//! links.
//!
//! # Pinches and contacts
//! Rings may touch at points ([`FreeSpace`] allows it). A ring vertex lying inside
//! another ring's edge first splits that edge there, so every contact is a shared
//! vertex; at a point shared by several ring vertices each free wedge is a corner of
//! its own (bounded by one ring's edge and the next ring edge counter-clockwise), and a
//! link ending there belongs to the wedge its direction lies in. Pinches are thus
//! handled, not refused.
//!
//! # Feet off slanted edges
//! A foot on an axis-parallel edge is exact. On a slanted edge the rounded projection
//! may miss the edge's line; it is then moved towards its vertex by a few units in the
//! last place until it lies on the edge or on its free side, so links never leave the
//! free space (the cells may then leave out a sliver of area about 10⁻¹⁶ of the edge's
//! length squared).

use std::cmp::{Ordering, Reverse};
use std::collections::BinaryHeap;

use foldhash::{HashMap, HashMapExt, HashSet, HashSetExt};

use rstar::primitives::{GeomWithData, Rectangle};
use rstar::{AABB, RTree};

use super::build::{MIN_SINE, distance_to_segment, shares_end_only};
use super::cells::Subdivision;
use super::cone::Streams;
use super::fan::Fan;
use super::index::SegmentIndex;
use super::{Decomposition, Link, LinkKind, MaklinkError};
use crate::predicates::{Orientation, SegmentContact, on_segment, orient, segment_contact};
use crate::space::{FreeSpace, RingId};
use crate::{Point, Polygon, point_key};

/// A ring of the free space, with the vertices inserted where other rings touch it.
struct Ring {
    points: Vec<Point>,
    outer: bool,
    component: usize,
    id: RingId,
    /// Per vertex: its index in the free space's ring (`None` for an inserted one).
    original: Vec<Option<usize>>,
}

/// A ring edge: free space on the left of `a -> b` for outer rings, on the right for
/// holes.
#[derive(Clone, Copy, Debug)]
struct Edge {
    a: Point,
    b: Point,
    outer: bool,
}

/// An end of a link while it is being built.
#[derive(Clone, Copy, Debug, PartialEq)]
enum End {
    /// A ring vertex position (several corners at a pinch).
    At(usize),
    /// A point on (or, rounded, just beside) an outer-ring edge.
    OnEdge(usize, Point),
}

/// A link accepted by the construction.
struct Built {
    from: End,
    to: End,
    kind: LinkKind,
}

/// Which candidates a pass considers, and how it tests them (as in [`super::build`]).
#[derive(Clone, Copy, Debug)]
struct Pass {
    skip_slivers: bool,
    wall_points: bool,
}

#[derive(Clone, Copy, Debug)]
enum Kind {
    /// A corner to a ring vertex position.
    Pair(usize, usize),
    /// A corner to its perpendicular foot on an outer-ring edge.
    Foot(usize, usize, Point),
    /// A corner to a corner of the subdivision (its index in the pass's list is in
    /// the candidate's key).
    WallPoint(usize, End),
}

/// A candidate in the global queue (ordered as [`super::build`]'s).
type Candidate = super::queue::Candidate<Kind>;

/// The free space while links are added.
struct Space {
    rings: Vec<Ring>,
    /// Distinct ring vertex positions.
    positions: Vec<Point>,
    /// Corners at each position.
    corners_at: Vec<Vec<usize>>,
    /// Per corner: position, ring, vertex index in the ring.
    corner_pos: Vec<usize>,
    corner_ring: Vec<(usize, usize)>,
    /// Per corner: the positions of its ring neighbours.
    neighbours: Vec<[usize; 2]>,
    /// Per corner: a convex corner of an outer ring (free angle below 180°).
    convex_outer: Vec<bool>,
    fans: Vec<Fan>,
    edges: Vec<Edge>,
    edge_index: SegmentIndex,
    accepted: SegmentIndex,
    links: Vec<Built>,
}

/// An edge box and its (ring, edge index).
type EdgeBox = GeomWithData<Rectangle<[f64; 2]>, (usize, usize)>;

/// The rings of `space`: every component's holes first, then the outer rings.
fn collect_rings(space: &FreeSpace) -> Vec<Ring> {
    let ring = |points: &Polygon, outer, component, id| Ring {
        points: points.vertices().to_vec(),
        outer,
        component,
        id,
        original: (0..points.len()).map(Some).collect(),
    };
    let mut rings = Vec::new();
    for (c, comp) in space.components().iter().enumerate() {
        for (h, hole) in comp.holes().iter().enumerate() {
            rings.push(ring(hole, false, c, RingId::Hole(h)));
        }
    }
    for (c, comp) in space.components().iter().enumerate() {
        rings.push(ring(comp.outer(), true, c, RingId::Outer));
    }
    rings
}

/// Orders points on the segment `a -> b` from `a` (exact on axis-parallel edges).
fn along(a: Point, b: Point) -> impl Fn(&Point) -> f64 {
    move |p: &Point| {
        (if a.y == b.y {
            (p.x - a.x) * (b.x - a.x).signum()
        } else if a.x == b.x {
            (p.y - a.y) * (b.y - a.y).signum()
        } else {
            (p - a).dot(&(b - a))
        }) + 0.0
    }
}

/// Inserts, into every ring edge, the vertices of other rings lying strictly inside it.
///
/// # Complexity
/// O(n log n) expected for n ring vertices (an R-tree of edge boxes).
fn split_contacts(rings: &mut [Ring]) {
    let boxes: Vec<EdgeBox> = rings
        .iter()
        .enumerate()
        .flat_map(|(r, ring)| {
            let n = ring.points.len();
            (0..n).map(move |i| {
                let (a, b) = (ring.points[i], ring.points[(i + 1) % n]);
                GeomWithData::new(Rectangle::from_corners([a.x, a.y], [b.x, b.y]), (r, i))
            })
        })
        .collect();
    let tree = RTree::bulk_load(boxes);
    let mut inserts: HashMap<(usize, usize), Vec<Point>> = HashMap::new();
    for (r, ring) in rings.iter().enumerate() {
        for &p in &ring.points {
            for e in tree.locate_in_envelope_intersecting(&AABB::from_point([p.x, p.y])) {
                let (r2, i) = e.data;
                let other = &rings[r2].points;
                let (a, b) = (other[i], other[(i + 1) % other.len()]);
                if r2 != r && p != a && p != b && on_segment(a, b, p) {
                    inserts.entry((r2, i)).or_default().push(p);
                }
            }
        }
    }
    if inserts.is_empty() {
        return;
    }
    for (r, ring) in rings.iter_mut().enumerate() {
        let n = ring.points.len();
        let mut points = Vec::with_capacity(n);
        let mut original = Vec::with_capacity(n);
        for i in 0..n {
            points.push(ring.points[i]);
            original.push(ring.original[i]);
            if let Some(extra) = inserts.get_mut(&(r, i)) {
                let key = along(ring.points[i], ring.points[(i + 1) % n]);
                extra.sort_by(|p, q| key(p).total_cmp(&key(q)));
                extra.dedup();
                points.extend(extra.iter().copied());
                original.extend(extra.iter().map(|_| None));
            }
        }
        ring.points = points;
        ring.original = original;
    }
}

/// The order of a vertex's feet at the same distance: nearer horizontal first, then
/// towards negative coordinates (on axis-parallel walls: left, right, bottom, top, as
/// the rectangular construction tries them), then by edge index.
fn foot_rank(p: Point, foot: Point) -> usize {
    let d = foot - p;
    2 * usize::from(d.y.abs() > d.x.abs()) + usize::from(d.x + d.y > 0.0)
}

/// Compares the counter-clockwise angles, in [0°, 360°), from `v -> start` to `v -> a`
/// and to `v -> b` (exact).
fn ccw_from(v: Point, start: Point, a: Point, b: Point) -> Ordering {
    let half = |d: Point| match orient(v, start, d) {
        Orientation::Left => 0u8,
        Orientation::Right => 1,
        Orientation::Collinear => u8::from((d - v).dot(&(start - v)) < 0.0),
    };
    half(a).cmp(&half(b)).then_with(|| match orient(v, a, b) {
        Orientation::Left => Ordering::Less,
        Orientation::Right => Ordering::Greater,
        Orientation::Collinear => Ordering::Equal,
    })
}

impl Space {
    fn new(space: &FreeSpace) -> Space {
        let mut rings = collect_rings(space);
        split_contacts(&mut rings);
        let mut positions = Vec::new();
        let mut by_position: HashMap<(u64, u64), usize> = HashMap::new();
        let mut corners_at: Vec<Vec<usize>> = Vec::new();
        let (mut corner_pos, mut corner_ring, mut convex_outer) =
            (Vec::new(), Vec::new(), Vec::new());
        let mut fans = Vec::new();
        let mut edges = Vec::new();
        let mut pos_of = |p: Point, positions: &mut Vec<Point>, at: &mut Vec<Vec<usize>>| {
            *by_position.entry(point_key(p)).or_insert_with(|| {
                positions.push(p);
                at.push(Vec::new());
                positions.len() - 1
            })
        };
        let mut neighbour_points = Vec::new();
        for (r, ring) in rings.iter().enumerate() {
            let vs = &ring.points;
            let n = vs.len();
            for i in 0..n {
                let (u, v, w) = (vs[(i + n - 1) % n], vs[i], vs[(i + 1) % n]);
                let c = corner_pos.len();
                let pos = pos_of(v, &mut positions, &mut corners_at);
                corners_at[pos].push(c);
                corner_pos.push(pos);
                corner_ring.push((r, i));
                convex_outer.push(ring.outer && orient(u, v, w) == Orientation::Left);
                fans.push(if ring.outer {
                    Fan::new(w, u)
                } else {
                    Fan::new(u, w)
                });
                neighbour_points.push([u, w]);
                edges.push(Edge {
                    a: v,
                    b: w,
                    outer: ring.outer,
                });
            }
        }
        let neighbours = neighbour_points
            .iter()
            .map(|&[u, w]| [by_position[&point_key(u)], by_position[&point_key(w)]])
            .collect();
        // At a pinch, each corner's free wedge runs from its first ray to the nearest
        // last ray of any corner there, counter-clockwise.
        for (pos, here) in corners_at.iter().enumerate() {
            if here.len() < 2 {
                continue;
            }
            let v = positions[pos];
            let rays: Vec<(Point, Point)> = here
                .iter()
                .map(|&c| (fans[c].rays()[0], fans[c].rays()[1]))
                .collect();
            for (k, &c) in here.iter().enumerate() {
                let first = rays[k].0;
                let last = rays
                    .iter()
                    .map(|&(_, l)| l)
                    .min_by(|&x, &y| ccw_from(v, first, x, y))
                    .unwrap_or(rays[k].1);
                fans[c] = Fan::new(first, last);
            }
        }
        let edge_index = SegmentIndex::new(edges.iter().map(|e| (e.a, e.b)).collect());
        Space {
            rings,
            positions,
            corners_at,
            corner_pos,
            corner_ring,
            neighbours,
            convex_outer,
            fans,
            edges,
            edge_index,
            accepted: SegmentIndex::new(Vec::new()),
            links: Vec::new(),
        }
    }

    fn point(&self, end: End) -> Point {
        match end {
            End::At(pos) => self.positions[pos],
            End::OnEdge(_, p) => p,
        }
    }

    fn needs_link(&self, c: usize) -> bool {
        self.fans[c].has_reflex(self.positions[self.corner_pos[c]])
    }

    /// The corner and free sector at a vertex end holding the direction to `towards`
    /// (`Ok(None)` at an edge point on whose free side `towards` lies).
    fn sector(&self, end: End, towards: Point) -> Result<Option<(usize, usize)>, ()> {
        match end {
            End::At(pos) => {
                let v = self.positions[pos];
                self.corners_at[pos]
                    .iter()
                    .find_map(|&c| self.fans[c].sector_of(v, towards).map(|s| Some((c, s))))
                    .ok_or(())
            }
            End::OnEdge(e, _) => {
                let edge = self.edges[e];
                (orient(edge.a, edge.b, towards) == Orientation::Left)
                    .then_some(None)
                    .ok_or(())
            }
        }
    }

    /// Whether the segment between two ends meets a ring edge anywhere but at its
    /// ends (edges at a vertex end are left to the sector test; the edge an edge point
    /// lies on is skipped), or passes closer than `clearance` to a vertex of an edge
    /// that is not at its ends.
    fn hits_ring(&self, a: End, b: End, clearance: f64) -> bool {
        let (pa, pb) = (self.point(a), self.point(b));
        let incident = |e: usize, (c, d): (Point, Point)| {
            [a, b].iter().any(|end| match *end {
                End::At(pos) => {
                    let p = self.positions[pos];
                    c == p || d == p
                }
                End::OnEdge(f, _) => e == f,
            })
        };
        !self.edge_index.for_each_near(pa, pb, |e, (c, d)| {
            incident(e, (c, d))
                || (segment_contact(pa, pb, c, d) == SegmentContact::Disjoint
                    && (clearance == 0.0
                        || (distance_to_segment(c, pa, pb) > clearance
                            && distance_to_segment(d, pa, pb) > clearance)))
        })
    }

    /// Whether the segment crosses or overlaps an accepted link (sharing an end is fine).
    fn hits_link(&self, a: Point, b: Point) -> bool {
        !self
            .accepted
            .for_each_near(a, b, |_, (c, d)| match segment_contact(a, b, c, d) {
                SegmentContact::Disjoint => true,
                SegmentContact::Proper => false,
                SegmentContact::Touch => shares_end_only(a, b, c, d),
            })
    }

    /// As [`super::build`]'s sliver test: the candidate leaves a vertex end within a
    /// sine of [`MIN_SINE`] of a ring edge or link there.
    fn is_sliver(&self, a: End, b: End) -> bool {
        let (pa, pb) = (self.point(a), self.point(b));
        [(a, pb), (b, pa)].iter().any(|&(end, towards)| match end {
            End::At(pos) => {
                let v = self.positions[pos];
                let d = towards - v;
                self.corners_at[pos].iter().any(|&c| {
                    self.fans[c].rays().iter().any(|&r| {
                        let e = r - v;
                        d.dot(&e) > 0.0 && d.perp(&e).abs() <= MIN_SINE * d.norm() * e.norm()
                    })
                })
            }
            End::OnEdge(..) => false,
        })
    }

    fn check(&self, a: End, b: End, clearance: f64) -> Option<[Option<(usize, usize)>; 2]> {
        let (pa, pb) = (self.point(a), self.point(b));
        let sa = self.sector(a, pb).ok()?;
        let sb = self.sector(b, pa).ok()?;
        if self.hits_ring(a, b, clearance) || self.hits_link(pa, pb) {
            return None;
        }
        Some([sa, sb])
    }

    /// Accepts `a - b` if it is free, crosses no link, makes no sliver (when skipping
    /// them) and splits a free sector above 180° at a vertex end; returns how many
    /// corners no longer need a link.
    fn try_accept(&mut self, a: End, b: End, kind: LinkKind, skip_slivers: bool) -> usize {
        if skip_slivers && self.is_sliver(a, b) {
            return 0;
        }
        let clearance = if skip_slivers {
            super::index::clearance(self.point(a), self.point(b))
        } else {
            0.0
        };
        let Some(mut sectors) = self.check(a, b, clearance) else {
            return 0;
        };
        let reflex = |&(c, s): &(usize, usize)| {
            self.fans[c].sector_is_reflex(self.positions[self.corner_pos[c]], s)
        };
        if !sectors.iter().flatten().any(reflex) {
            return 0;
        }
        let (mut from, mut to) = (a, b);
        if let [Some((ca, _)), Some((cb, _))] = sectors
            && cb < ca
        {
            (from, to) = (b, a);
            sectors.swap(0, 1);
        }
        let was = sectors.map(|s| s.is_some_and(|(c, _)| self.needs_link(c)));
        let (pf, pt) = (self.point(from), self.point(to));
        for ((c, s), towards) in [(sectors[0], pt), (sectors[1], pf)]
            .into_iter()
            .filter_map(|(s, q)| s.map(|s| (s, q)))
        {
            self.fans[c].split(s, towards);
        }
        self.accepted.push(pf, pt);
        self.links.push(Built { from, to, kind });
        sectors
            .iter()
            .zip(was)
            .filter(|&(s, was)| was && s.is_some_and(|(c, _)| !self.needs_link(c)))
            .count()
    }

    /// The widened candidates: the positions of convex outer-ring corners (in corner
    /// order), then the edge-point ends of the accepted links (in link order), once each.
    fn wall_points(&self) -> Vec<End> {
        let mut seen = HashSet::new();
        let corners = (0..self.corner_pos.len())
            .filter(|&c| self.convex_outer[c])
            .map(|c| End::At(self.corner_pos[c]));
        let ends = self
            .links
            .iter()
            .flat_map(|l| [l.from, l.to])
            .filter(|e| matches!(e, End::OnEdge(..)));
        corners
            .chain(ends)
            .filter(|&e| seen.insert(point_key(self.point(e))))
            .collect()
    }

    /// The perpendicular feet of `p` strictly inside outer-ring edges, with the edge.
    fn feet(&self, p: Point) -> Vec<(usize, Point)> {
        let mut out = Vec::new();
        for (e, edge) in self.edges.iter().enumerate() {
            if !edge.outer || orient(edge.a, edge.b, p) != Orientation::Left {
                continue;
            }
            let (a, b) = (edge.a, edge.b);
            let mut foot = if a.y == b.y {
                Point::new(p.x, a.y)
            } else if a.x == b.x {
                Point::new(a.x, p.y)
            } else {
                let t = (p - a).dot(&(b - a)) / (b - a).norm_squared();
                if !(t > 0.0 && t < 1.0) {
                    continue;
                }
                a + (b - a) * t
            };
            // Onto the edge's line or its free side (see the module docs).
            let mut step = f64::EPSILON;
            while orient(a, b, foot) == Orientation::Right && step < 1e-10 {
                foot += (p - foot) * step;
                step *= 2.0;
            }
            let key = along(a, b);
            let inside = key(&foot) > key(&a) && key(&foot) < key(&b);
            if inside && orient(a, b, foot) != Orientation::Right && foot != a && foot != b {
                out.push((e, foot));
            }
        }
        out
    }

    /// Pushes the next pair candidate of corner `g`'s nearest-first stream (only
    /// directions inside a reflex sector of `g`, towards positions whose corners see
    /// `g` from their free side; see [`super::build`]).
    fn push_next(
        &self,
        heap: &mut BinaryHeap<Reverse<Candidate>>,
        g: usize,
        streams: &mut Streams,
    ) {
        let here = self.corner_pos[g];
        let v = self.positions[here];
        let fan = &self.fans[g];
        let rays = fan.rays();
        let free = (rays[0], rays[rays.len() - 1]);
        while let Some(q) = streams.next(g, v, free) {
            if q == here || self.neighbours[g].contains(&q) {
                continue;
            }
            let w = self.positions[q];
            let in_reflex = fan
                .sector_of(v, w)
                .is_some_and(|i| fan.sector_is_reflex(v, i));
            let seen = self.corners_at[q]
                .iter()
                .any(|&c| self.fans[c].sector_of(w, v).is_some());
            if !in_reflex || !seen {
                continue;
            }
            let h = self.corners_at[q][0];
            heap.push(Reverse(Candidate {
                length: nalgebra::distance(&v, &w),
                key: (0, g.min(h), g.max(h)),
                kind: Kind::Pair(g, q),
            }));
            return;
        }
    }

    /// One shortest-first pass over the candidates of the corners needing a link.
    fn greedy(&mut self, pass: Pass) -> Vec<usize> {
        let n = self.corner_pos.len();
        // Vertex candidates: every position but convex outer-ring corners alone there.
        let tree = RTree::bulk_load(
            (0..self.positions.len())
                .filter(|&q| self.corners_at[q].iter().any(|&c| !self.convex_outer[c]))
                .map(|q| GeomWithData::new([self.positions[q].x, self.positions[q].y], q))
                .collect(),
        );
        let mut streams = Streams::new(&tree, n);
        let mut heap = BinaryHeap::new();
        let mut needy = 0usize;
        let mut needy_ids = Vec::new();
        let mut wall_points = if pass.wall_points {
            self.wall_points()
        } else {
            Vec::new()
        };
        let mut wall_point_keys: HashSet<_> = wall_points
            .iter()
            .map(|&e| point_key(self.point(e)))
            .collect();
        for g in 0..n {
            if !self.needs_link(g) {
                continue;
            }
            needy += 1;
            needy_ids.push(g);
            let p = self.positions[self.corner_pos[g]];
            for (i, &end) in wall_points.iter().enumerate() {
                heap.push(Reverse(Candidate {
                    length: nalgebra::distance(&p, &self.point(end)),
                    key: (2, g, i),
                    kind: Kind::WallPoint(g, end),
                }));
            }
            for (e, foot) in self.feet(p) {
                heap.push(Reverse(Candidate {
                    length: nalgebra::distance(&p, &foot),
                    key: (1, g, foot_rank(p, foot) * self.edges.len() + e),
                    kind: Kind::Foot(g, e, foot),
                }));
            }
            let rays = self.fans[g].rays();
            streams.open(g, p, (rays[0], rays[rays.len() - 1]));
            self.push_next(&mut heap, g, &mut streams);
        }
        while needy > 0 {
            let Some(Reverse(cand)) = heap.pop() else {
                break;
            };
            let (g, b, kind, source) = match cand.kind {
                Kind::Pair(g, q) => (g, End::At(q), LinkKind::Obstacle, Some(g)),
                Kind::Foot(g, e, foot) => (g, End::OnEdge(e, foot), LinkKind::Wall, None),
                Kind::WallPoint(g, end) => {
                    let kind = match end {
                        End::At(_) => LinkKind::Obstacle,
                        End::OnEdge(..) => LinkKind::Wall,
                    };
                    (g, end, kind, None)
                }
            };
            let a = End::At(self.corner_pos[g]);
            let before = self.links.len();
            if self.needs_link(g)
                || matches!(b, End::At(q) if self.corners_at[q].iter().any(|&c| self.needs_link(c)))
            {
                needy -= self.try_accept(a, b, kind, pass.skip_slivers);
            }
            let accepted = self.links.len() > before;
            if let End::OnEdge(..) = b
                && accepted
                && pass.wall_points
                && wall_point_keys.insert(point_key(self.point(b)))
            {
                let i = wall_points.len();
                wall_points.push(b);
                let q = self.point(b);
                for &h in needy_ids.iter().filter(|&&h| self.needs_link(h)) {
                    let p = self.positions[self.corner_pos[h]];
                    heap.push(Reverse(Candidate {
                        length: nalgebra::distance(&p, &q),
                        key: (2, h, i),
                        kind: Kind::WallPoint(h, b),
                    }));
                }
            }
            if let Some(g) = source {
                if self.needs_link(g) {
                    self.push_next(&mut heap, g, &mut streams);
                } else {
                    streams.close(g);
                }
            }
        }
        (0..n).filter(|&g| self.needs_link(g)).collect()
    }

    /// The four passes of [`super::build`]: sliver-free then exact, vertex candidates
    /// then widened. Returns the corners still needing a link (none, but for a bug).
    fn complete(&mut self) -> Vec<usize> {
        let mut unresolved = Vec::new();
        for (skip_slivers, wall_points) in
            [(true, false), (false, false), (true, true), (false, true)]
        {
            unresolved = self.greedy(Pass {
                skip_slivers,
                wall_points,
            });
            if unresolved.is_empty() {
                break;
            }
        }
        unresolved
    }

    /// The faces of the subdivision by the rings (outer edges split at link ends) and
    /// the links, as convex polygons.
    fn cells(&self) -> Result<Vec<Polygon>, MaklinkError> {
        let mut sub = Subdivision::new();
        let mut stops: HashMap<usize, Vec<Point>> = HashMap::new();
        for l in &self.links {
            for end in [l.from, l.to] {
                if let End::OnEdge(e, p) = end {
                    stops.entry(e).or_default().push(p);
                }
            }
        }
        for (e, edge) in self.edges.iter().enumerate() {
            if !edge.outer {
                sub.edge(edge.b, edge.a, false, None);
                continue;
            }
            let mut points = vec![edge.a, edge.b];
            points.extend(stops.get(&e).into_iter().flatten().copied());
            let key = along(edge.a, edge.b);
            points.sort_by(|p, q| key(p).total_cmp(&key(q)));
            points.dedup();
            for w in points.windows(2) {
                sub.edge(w[0], w[1], false, None);
            }
        }
        for (i, l) in self.links.iter().enumerate() {
            sub.edge(self.point(l.from), self.point(l.to), true, Some(i));
        }
        sub.sort_fans();
        let faces = sub
            .faces()
            .map_err(|problem| MaklinkError::DegenerateCell { problem })?;
        Ok(faces.into_iter().map(|c| c.polygon).collect())
    }
}

/// The MAKLINK decomposition of any free space: see the [module docs](self) for the
/// rule, pinches and rounding.
///
/// The cells are the faces of the subdivision by the rings and the links, handed to
/// [`Decomposition::from_cells`] (which checks them convex and conforming, and gives
/// the rings as it traces them: the outer rings then hold the links' edge ends as
/// vertices). The links are then put back in the order of acceptance (shortest first),
/// oriented as built (from the lower corner, or from the vertex to the edge point), of
/// kind [`LinkKind::Obstacle`] (vertex to vertex) or [`LinkKind::Wall`] (vertex to a
/// point on an outer-ring edge), with their ends as [`Decomposition::from_cells`] names
/// them.
///
/// # Errors
/// [`MaklinkError::UnresolvedCorner`], [`MaklinkError::DegenerateCell`],
/// [`MaklinkError::Cells`] or [`MaklinkError::LinkNotShared`]: bugs, not expected for
/// a valid [`FreeSpace`].
///
/// # Complexity
/// O(n log n) to set up for n ring vertices; each corner needing a link streams its
/// nearest vertices lazily, and tests feet on every outer-ring edge (O(n) each, so
/// O(n²) in all on maps with many outer-ring vertices); each candidate costs an
/// index query. The worst case is O(n²) candidates, each O(log n + k) for k edges
/// and links near it.
pub fn maklink_space(space: &FreeSpace) -> Result<Decomposition, MaklinkError> {
    let mut s = Space::new(space);
    if let Some(&c) = s.complete().first() {
        let (r, i) = s.corner_ring[c];
        let ring = &s.rings[r];
        return Err(MaklinkError::UnresolvedCorner {
            component: ring.component,
            ring: ring.id,
            vertex: ring.original[i],
        });
    }
    let polygons = s.cells()?;
    let mut dec = Decomposition::from_cells(polygons)?;
    // Back to the order of acceptance, as built.
    let key = |a: Point, b: Point| {
        let (ka, kb) = (point_key(a), point_key(b));
        (ka.min(kb), ka.max(kb))
    };
    let shared: HashMap<_, usize> = dec
        .links
        .iter()
        .enumerate()
        .map(|(j, l)| (key(l.from, l.to), j))
        .collect();
    let mut new_index = vec![usize::MAX; dec.links.len()];
    let mut links = Vec::with_capacity(s.links.len());
    for (i, built) in s.links.iter().enumerate() {
        let (from, to) = (s.point(built.from), s.point(built.to));
        let j = *shared
            .get(&key(from, to))
            .ok_or(MaklinkError::LinkNotShared { link: i })?;
        new_index[j] = i;
        let old = dec.links[j];
        let ends = if old.from == from {
            old.ends
        } else {
            [old.ends[1], old.ends[0]]
        };
        links.push(Link {
            from,
            to,
            kind: built.kind,
            ends,
        });
    }
    if let Some(j) = new_index.iter().position(|&i| i == usize::MAX) {
        // A shared edge that is no link: two cells overlap along a ring edge.
        return Err(MaklinkError::LinkNotShared { link: j });
    }
    for cell in &mut dec.cells {
        for l in &mut cell.links {
            *l = new_index[*l];
        }
    }
    dec.links = links;
    Ok(dec)
}

#[cfg(test)]
mod tests;
