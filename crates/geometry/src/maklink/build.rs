//! The greedy MAKLINK construction: pinned links first, then candidates shortest first.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use foldhash::{HashMap, HashSet, HashSetExt};

use rstar::RTree;
use rstar::primitives::GeomWithData;

use super::cone::Streams;
use super::fan::Fan;
use super::index::SegmentIndex;
use super::queue::{Kind, Queued};
use super::{Link, LinkEnd, LinkKind, PinnedLinkError, PinnedLinkProblem, Wall};
use crate::predicates::{Orientation, SegmentContact, orient, segment_contact};
use crate::{Bounds, PinnedLink, Point, Polygon, point_key};

/// An end of a link while it is being built.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum End {
    /// A vertex, by global vertex id.
    Vertex(usize),
    /// A point on a wall.
    Wall(Wall, Point),
}

/// Why a segment is not a free link.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Blocked {
    /// It leaves the free space at a vertex end, or meets an edge of this obstacle.
    Obstacle(usize),
    /// It crosses (or overlaps) the accepted link with this index.
    Link(usize),
}

/// The free space of a map while links are added: vertices with their fans, an index of
/// obstacle edges and one of accepted links.
pub(crate) struct FreeSpace<'a> {
    pub(crate) bounds: Bounds,
    pub(crate) obstacles: &'a [Polygon],
    /// Global vertex id of vertex 0 of each obstacle.
    offsets: Vec<usize>,
    /// Obstacle of each global vertex.
    owner: Vec<usize>,
    pub(crate) positions: Vec<Point>,
    fans: Vec<Fan>,
    by_position: HashMap<(u64, u64), usize>,
    /// Edge `g` runs from vertex `g` to the next vertex of its obstacle.
    edges: SegmentIndex,
    accepted: SegmentIndex,
    pub(crate) links: Vec<Link>,
}

/// The sine of the smallest angle a generated link may make with an edge or link at its
/// vertex end.
pub(super) const MIN_SINE: f64 = 1e-9;

impl<'a> FreeSpace<'a> {
    pub(crate) fn new(bounds: Bounds, obstacles: &'a [Polygon]) -> Self {
        let mut offsets = Vec::with_capacity(obstacles.len());
        let mut owner = Vec::new();
        let mut positions = Vec::new();
        let mut fans = Vec::new();
        let mut segments = Vec::new();
        for (o, poly) in obstacles.iter().enumerate() {
            offsets.push(positions.len());
            let vs = poly.vertices();
            let n = vs.len();
            for i in 0..n {
                owner.push(o);
                positions.push(vs[i]);
                fans.push(Fan::new(vs[(i + n - 1) % n], vs[(i + 1) % n]));
                segments.push((vs[i], vs[(i + 1) % n]));
            }
        }
        let by_position = positions
            .iter()
            .enumerate()
            .map(|(g, &p)| (point_key(p), g))
            .collect();
        FreeSpace {
            bounds,
            obstacles,
            offsets,
            owner,
            positions,
            fans,
            by_position,
            edges: SegmentIndex::new(segments),
            accepted: SegmentIndex::new(Vec::new()),
            links: Vec::new(),
        }
    }

    fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    fn local(&self, g: usize) -> (usize, usize) {
        let o = self.owner[g];
        (o, g - self.offsets[o])
    }

    /// The global id of the previous vertex on the same obstacle.
    fn prev(&self, g: usize) -> usize {
        let o = self.owner[g];
        let start = self.offsets[o];
        let n = self.obstacles[o].len();
        start + (g - start + n - 1) % n
    }

    fn next(&self, g: usize) -> usize {
        let o = self.owner[g];
        let start = self.offsets[o];
        let n = self.obstacles[o].len();
        start + (g - start + 1) % n
    }

    fn point(&self, end: End) -> Point {
        match end {
            End::Vertex(g) => self.positions[g],
            End::Wall(_, p) => p,
        }
    }

    fn link_end(&self, end: End) -> LinkEnd {
        match end {
            End::Vertex(g) => {
                let (obstacle, vertex) = self.local(g);
                LinkEnd::Vertex { obstacle, vertex }
            }
            End::Wall(w, _) => LinkEnd::Wall(w),
        }
    }

    /// What a point of a pinned link is: an obstacle vertex or a wall point.
    fn resolve(&self, p: Point) -> Option<End> {
        if let Some(&g) = self.by_position.get(&point_key(p)) {
            return Some(End::Vertex(g));
        }
        let b = &self.bounds;
        if !b.on_wall(p) {
            return None;
        }
        let wall = if p.x == b.min.x {
            Wall::Left
        } else if p.x == b.max.x {
            Wall::Right
        } else if p.y == b.min.y {
            Wall::Bottom
        } else {
            Wall::Top
        };
        Some(End::Wall(wall, p))
    }

    /// Whether `p` and `q` both lie on one wall (a segment between them runs along it).
    /// Corners lie on two walls, so this looks at the wall lines, not at the wall a
    /// point was filed under.
    fn along_one_wall(&self, p: Point, q: Point) -> bool {
        let b = &self.bounds;
        let on_vertical = |x: f64| x == b.min.x || x == b.max.x;
        let on_horizontal = |y: f64| y == b.min.y || y == b.max.y;
        b.on_wall(p)
            && b.on_wall(q)
            && ((p.x == q.x && on_vertical(p.x)) || (p.y == q.y && on_horizontal(p.y)))
    }

    /// Whether vertex `g` still has a free sector larger than 180°.
    fn needs_link(&self, g: usize) -> bool {
        self.fans[g].has_reflex(self.positions[g])
    }

    /// The free sector at a vertex end that holds the direction to `towards`.
    fn sector(&self, end: End, towards: Point) -> Result<Option<(usize, usize)>, Blocked> {
        match end {
            End::Vertex(g) => self.fans[g]
                .sector_of(self.positions[g], towards)
                .map(|s| Some((g, s)))
                .ok_or(Blocked::Obstacle(self.owner[g])),
            End::Wall(..) => Ok(None),
        }
    }

    /// Whether the segment between two ends meets an obstacle anywhere but at its ends'
    /// own vertices (which the sector tests cover), or passes closer than `clearance` to
    /// a vertex of an edge that is not incident to its ends.
    fn first_obstacle_hit(&self, a: End, b: End, clearance: f64) -> Option<usize> {
        let (pa, pb) = (self.point(a), self.point(b));
        let incident = |e: usize| {
            [a, b].iter().any(|end| match *end {
                End::Vertex(g) => e == g || e == self.prev(g),
                End::Wall(..) => false,
            })
        };
        let mut hit = None;
        self.edges.for_each_near(pa, pb, |e, (c, d)| {
            let clear = incident(e)
                || (segment_contact(pa, pb, c, d) == SegmentContact::Disjoint
                    && (clearance == 0.0
                        || (distance_to_segment(c, pa, pb) > clearance
                            && distance_to_segment(d, pa, pb) > clearance)));
            if clear {
                true
            } else {
                hit = Some(self.owner[e]);
                false
            }
        });
        hit
    }

    /// The first accepted link that the segment crosses or overlaps; sharing an end is fine.
    fn first_link_hit(&self, a: Point, b: Point) -> Option<usize> {
        let mut hit = None;
        self.accepted.for_each_near(a, b, |id, (c, d)| {
            let clear = match segment_contact(a, b, c, d) {
                SegmentContact::Disjoint => true,
                SegmentContact::Proper => false,
                SegmentContact::Touch => shares_end_only(a, b, c, d),
            };
            if !clear {
                hit = Some(id);
            }
            clear
        });
        hit
    }

    /// Whether a generated candidate would make a sliver: at a vertex end it leaves at
    /// an angle whose sine is below [`MIN_SINE`] from an obstacle edge or an accepted
    /// link there. Such a link is valid in exact arithmetic (the exact tests let it
    /// through) but its cell has next to no area and its midpoint rounds onto the
    /// obstacle; typical causes are points that are collinear in decimal but not in
    /// binary. Rejecting candidates keeps every other guarantee.
    fn is_sliver(&self, a: End, b: End) -> bool {
        let (pa, pb) = (self.point(a), self.point(b));
        [(a, pb), (b, pa)].iter().any(|&(end, towards)| match end {
            End::Vertex(g) => {
                let v = self.positions[g];
                let d = towards - v;
                self.fans[g].rays().iter().any(|&r| {
                    let e = r - v;
                    d.dot(&e) > 0.0 && d.perp(&e).abs() <= MIN_SINE * d.norm() * e.norm()
                })
            }
            End::Wall(..) => false,
        })
    }

    /// Checks a candidate link; on success returns the free sectors it splits at its
    /// vertex ends. `clearance` as in [`FreeSpace::first_obstacle_hit`].
    fn check(
        &self,
        a: End,
        b: End,
        clearance: f64,
    ) -> Result<[Option<(usize, usize)>; 2], Blocked> {
        let (pa, pb) = (self.point(a), self.point(b));
        let sa = self.sector(a, pb)?;
        let sb = self.sector(b, pa)?;
        if let Some(o) = self.first_obstacle_hit(a, b, clearance) {
            return Err(Blocked::Obstacle(o));
        }
        if let Some(l) = self.first_link_hit(pa, pb) {
            return Err(Blocked::Link(l));
        }
        Ok([sa, sb])
    }

    fn insert(&mut self, from: End, to: End, kind: LinkKind, sectors: [Option<(usize, usize)>; 2]) {
        let (pf, pt) = (self.point(from), self.point(to));
        if let Some((g, s)) = sectors[0] {
            self.fans[g].split(s, pt);
        }
        if let Some((g, s)) = sectors[1] {
            self.fans[g].split(s, pf);
        }
        self.accepted.push(pf, pt);
        self.links.push(Link {
            from: pf,
            to: pt,
            kind,
            ends: [self.link_end(from), self.link_end(to)],
        });
    }

    /// Adds the pinned links, in order, checking each.
    pub(crate) fn pin(&mut self, pinned: &[PinnedLink]) -> Result<(), PinnedLinkError> {
        for (index, link) in pinned.iter().enumerate() {
            let fail = |problem| PinnedLinkError { index, problem };
            let from = self
                .resolve(link.from)
                .ok_or(fail(PinnedLinkProblem::LooseEnd { end: 0 }))?;
            let to = self
                .resolve(link.to)
                .ok_or(fail(PinnedLinkProblem::LooseEnd { end: 1 }))?;
            let along_one_wall = self.along_one_wall(link.from, link.to);
            if link.from == link.to || along_one_wall {
                return Err(fail(PinnedLinkProblem::Degenerate));
            }
            // An overlap with an earlier pinned link is named as such (the sector test
            // below would see it as leaving the free space).
            if let Some(other) = self.first_link_hit(link.from, link.to) {
                return Err(fail(PinnedLinkProblem::Crosses { other }));
            }
            let sectors = self.check(from, to, 0.0).map_err(|blocked| match blocked {
                Blocked::Obstacle(obstacle) => fail(PinnedLinkProblem::CutsObstacle { obstacle }),
                Blocked::Link(other) => fail(PinnedLinkProblem::Crosses { other }),
            })?;
            self.insert(from, to, LinkKind::Pinned, sectors);
        }
        Ok(())
    }

    /// Completes the decomposition: candidates shortest first, each accepted if it is free,
    /// crosses no accepted link and splits a sector larger than 180° at a vertex end.
    ///
    /// The first pass skips slivers ([`FreeSpace::is_sliver`] and the clearance test);
    /// if that leaves a vertex without a link (obstacles closer than about 10⁻⁸ of the
    /// map's size, or arcs of a tiny robot radius), a second pass finishes with the exact
    /// tests alone, so the skipping never makes a map undecomposable.
    ///
    /// If a vertex still needs a link after that, the candidates are widened (two more
    /// passes, skipping slivers and then exact): a vertex may then also link to any
    /// *wall point* of the subdivision, that is a corner of the bounds or the wall end
    /// of an accepted link (a pinned link from a corner or from a wall at an angle, most
    /// often). This is needed where a pinned link passes close by a vertex: everything
    /// the vertex sees past the link's side is then within a sliver of directions, and
    /// there may be no vertex or perpendicular foot among them. With every corner of
    /// every face a candidate, the construction cannot get stuck: a free sector above
    /// 180° at a vertex `v` of a face always holds the direction of a corner of that face
    /// that `v` sees (rotate a ray inside the sector until it meets one; a single edge
    /// cannot fill more than 180° of directions), so some candidate splits it, and each
    /// split leaves smaller sectors. Maps that decompose in the first two passes (every
    /// map we know of without wall-ended pinned links) never reach the wider ones, so
    /// their links do not change.
    ///
    /// Returns the vertices still needing a link if candidates run out (none, by the
    /// argument above; the caller reports it as a bug).
    pub(crate) fn complete(&mut self) -> Vec<usize> {
        let passes = [
            Pass {
                skip_slivers: true,
                wall_points: false,
            },
            Pass {
                skip_slivers: false,
                wall_points: false,
            },
            Pass {
                skip_slivers: true,
                wall_points: true,
            },
            Pass {
                skip_slivers: false,
                wall_points: true,
            },
        ];
        let mut unresolved = Vec::new();
        for pass in passes {
            unresolved = self.greedy(pass);
            if unresolved.is_empty() {
                break;
            }
        }
        unresolved
    }

    /// The wall points of the subdivision so far: the corners of the bounds, then the
    /// wall ends of the accepted links, each once, in that order.
    fn wall_points(&self) -> Vec<(Wall, Point)> {
        let mut seen = HashSet::new();
        let corners = self.bounds.corners();
        let link_ends = self
            .links
            .iter()
            .flat_map(|l| [(l.ends[0], l.from), (l.ends[1], l.to)]);
        corners
            .iter()
            .filter_map(|&c| match self.resolve(c) {
                Some(End::Wall(w, p)) => Some((w, p)),
                _ => None,
            })
            .chain(link_ends.filter_map(|(end, p)| match end {
                LinkEnd::Wall(w) => Some((w, p)),
                // MAKLINK's links end at obstacle vertices and walls only.
                LinkEnd::Vertex { .. } | LinkEnd::Boundary { .. } | LinkEnd::Inner => None,
            }))
            .filter(|&(_, p)| seen.insert(point_key(p)))
            .collect()
    }

    /// One shortest-first pass over the candidates of the vertices that still need a
    /// link; see [`FreeSpace::complete`].
    fn greedy(&mut self, pass: Pass) -> Vec<usize> {
        let skip_slivers = pass.skip_slivers;
        let n = self.vertex_count();
        let tree = RTree::bulk_load(
            self.positions
                .iter()
                .enumerate()
                .map(|(g, p)| GeomWithData::new([p.x, p.y], g))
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
        let mut wall_point_keys: HashSet<_> =
            wall_points.iter().map(|&(_, p)| point_key(p)).collect();
        // The streams open in the tree's order, so that one opening finds the nodes
        // the last one walked still in cache. The order of pushes changes no pop: no
        // two candidates are equal in the queue's order.
        for g in tree.iter().map(|v| v.data) {
            if !self.needs_link(g) {
                continue;
            }
            needy += 1;
            needy_ids.push(g);
            let p = self.positions[g];
            for (i, &(_, q)) in wall_points.iter().enumerate() {
                heap.push(Reverse(Queued::new(
                    nalgebra::distance(&p, &q),
                    Kind::WallPoint(g, i),
                )));
            }
            self.push_foot(&mut heap, g, None);
            streams.open(g, p, self.free_rays(g));
            self.push_next(&mut heap, g, &mut streams);
        }
        needy_ids.sort_unstable();
        while needy > 0 {
            let Some(Reverse(cand)) = heap.pop() else {
                break;
            };
            let kind = cand.kind();
            let (a, b, source) = match kind {
                Kind::Wall(g, w) => {
                    let (wall, foot) = self.wall_feet(self.positions[g])[w];
                    (End::Vertex(g), End::Wall(wall, foot), None)
                }
                Kind::WallPoint(g, i) => {
                    let (wall, q) = wall_points[i];
                    (End::Vertex(g), End::Wall(wall, q), None)
                }
                Kind::Pair(g, h) => (End::Vertex(g), End::Vertex(h), Some(g)),
            };
            let accepted_before = self.links.len();
            needy -= self.try_accept(a, b, skip_slivers);
            // A new wall point is a new candidate for every vertex still needing a link.
            let accepted = self.links.len() > accepted_before;
            if let End::Wall(wall, q) = b
                && accepted
                && pass.wall_points
                && wall_point_keys.insert(point_key(q))
            {
                let i = wall_points.len();
                wall_points.push((wall, q));
                for &g in needy_ids.iter().filter(|&&g| self.needs_link(g)) {
                    let p = self.positions[g];
                    heap.push(Reverse(Queued::new(
                        nalgebra::distance(&p, &q),
                        Kind::WallPoint(g, i),
                    )));
                }
            }
            if let Kind::Wall(g, w) = kind
                && self.needs_link(g)
            {
                self.push_foot(&mut heap, g, Some(w));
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

    /// Accepts the generated candidate `a - b` if it is free, crosses no accepted link,
    /// makes no sliver and splits a free sector larger than 180° at a vertex end.
    /// Returns how many vertices no longer need a link thanks to it.
    fn try_accept(&mut self, a: End, b: End, skip_slivers: bool) -> usize {
        let ends = [a, b];
        let was_needy = ends.map(|e| matches!(e, End::Vertex(g) if self.needs_link(g)));
        if !was_needy.contains(&true) || (skip_slivers && self.is_sliver(a, b)) {
            return 0;
        }
        let clearance = if skip_slivers {
            super::index::clearance(self.point(a), self.point(b))
        } else {
            0.0
        };
        let Ok(sectors) = self.check(a, b, clearance) else {
            return 0;
        };
        let splits_reflex = sectors
            .iter()
            .flatten()
            .any(|&(g, i)| self.fans[g].sector_is_reflex(self.positions[g], i));
        if !splits_reflex {
            return 0;
        }
        let (from, to) = self.orient_generated(a, b);
        let kind = match b {
            End::Wall(..) => LinkKind::Wall,
            End::Vertex(_) => LinkKind::Obstacle,
        };
        let sectors = if from == a {
            sectors
        } else {
            [sectors[1], sectors[0]]
        };
        self.insert(from, to, kind, sectors);
        ends.iter()
            .zip(was_needy)
            .filter(|&(end, was)| was && matches!(*end, End::Vertex(g) if !self.needs_link(g)))
            .count()
    }

    /// Pushes the next vertex-vertex candidate of `g`'s nearest-first stream.
    ///
    /// Only directions inside a free sector of `g` larger than 180° are pushed. This
    /// changes no outcome: sectors only ever split, so a skipped pair can never split
    /// such a sector at `g`; if it is accepted, it is for the other end's sake, and that
    /// end, still needing a link, streams the same pair with the same key. Pairs that
    /// leave the other end through its obstacle are skipped too (they never become
    /// free).
    fn push_next(&self, heap: &mut BinaryHeap<Reverse<Queued>>, g: usize, streams: &mut Streams) {
        let (prev, next) = (self.prev(g), self.next(g));
        let v = self.positions[g];
        let fan = &self.fans[g];
        let free = self.free_rays(g);
        while let Some(h) = streams.next(g, v, free) {
            if h == g || h == prev || h == next {
                continue;
            }
            let w = self.positions[h];
            let in_reflex = fan
                .sector_of(v, w)
                .is_some_and(|i| fan.sector_is_reflex(v, i));
            // The far end must see `g` through its own free side. The union of a
            // vertex's free sectors never changes (links only split them), so a pair
            // that fails this now fails it for good.
            if !in_reflex || self.fans[h].sector_of(w, v).is_none() {
                continue;
            }
            let d = nalgebra::distance(&self.positions[g], &self.positions[h]);
            heap.push(Reverse(Queued::new(d, Kind::Pair(g, h))));
            return;
        }
    }

    /// The first and last rays of `g`'s fan (its polygon neighbours: they bound the
    /// union of its free sectors, which links never change).
    fn free_rays(&self, g: usize) -> (Point, Point) {
        let rays = self.fans[g].rays();
        (rays[0], rays[rays.len() - 1])
    }

    /// Pushes the wall foot of `g` that follows wall `after` (the first if `None`) in
    /// the queue's order (by length, then by wall).
    ///
    /// A vertex's feet go into the queue one at a time, the next once the last has
    /// been popped, which pops them in the order that the four pushed at once would
    /// pop (a merge of sorted sequences); a vertex that no longer needs a link pushes no
    /// more, since its feet could not be accepted.
    fn push_foot(&self, heap: &mut BinaryHeap<Reverse<Queued>>, g: usize, after: Option<usize>) {
        let p = self.positions[g];
        let feet = self
            .wall_feet(p)
            .map(|(_, foot)| nalgebra::distance(&p, &foot));
        let mut order = [0, 1, 2, 3];
        order.sort_by(|&i, &j| feet[i].total_cmp(&feet[j]).then(i.cmp(&j)));
        let next = match after {
            None => Some(0),
            Some(w) => order.iter().position(|&i| i == w).map(|k| k + 1),
        };
        if let Some(&w) = next.and_then(|k| order.get(k)) {
            heap.push(Reverse(Queued::new(feet[w], Kind::Wall(g, w))));
        }
    }

    /// The perpendicular feet of `p` on the four walls.
    fn wall_feet(&self, p: Point) -> [(Wall, Point); 4] {
        let b = &self.bounds;
        [
            (Wall::Left, Point::new(b.min.x, p.y)),
            (Wall::Right, Point::new(b.max.x, p.y)),
            (Wall::Bottom, Point::new(p.x, b.min.y)),
            (Wall::Top, Point::new(p.x, b.max.y)),
        ]
    }

    /// Orientation of a generated link: from the vertex on the obstacle listed first (the
    /// lower vertex index on one obstacle); a wall link runs from its vertex to the wall.
    fn orient_generated(&self, a: End, b: End) -> (End, End) {
        match (a, b) {
            (End::Vertex(g), End::Vertex(h)) if self.local(h) < self.local(g) => (b, a),
            _ => (a, b),
        }
    }
}

/// The distance from `p` to the segment `ab`.
pub(super) fn distance_to_segment(p: Point, a: Point, b: Point) -> f64 {
    let ab = b - a;
    let t = ((p - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
    nalgebra::distance(&p, &(a + ab * t))
}

/// For touching segments: whether they only share an end, without overlapping.
pub(super) fn shares_end_only(a: Point, b: Point, c: Point, d: Point) -> bool {
    let (shared, p, q) = if a == c {
        (a, b, d)
    } else if a == d {
        (a, b, c)
    } else if b == c {
        (b, a, d)
    } else if b == d {
        (b, a, c)
    } else {
        return false;
    };
    // Overlap: the two other ends lie on the same ray from the shared end.
    !(orient(shared, p, q) == Orientation::Collinear && (p - shared).dot(&(q - shared)) > 0.0)
}

/// Which candidates a pass of [`FreeSpace::greedy`] considers, and how it tests them.
#[derive(Clone, Copy, Debug)]
struct Pass {
    /// Skip slivers ([`FreeSpace::is_sliver`] and the clearance test).
    skip_slivers: bool,
    /// Also link vertices to the wall points of the subdivision
    /// ([`FreeSpace::wall_points`]).
    wall_points: bool,
}
