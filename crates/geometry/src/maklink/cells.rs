//! The free cells: faces of the planar subdivision of the bounds by obstacle edges,
//! walls and free links, traced with a half-edge walk.

use foldhash::{HashMap, HashMapExt};
use std::cmp::Ordering;

use super::{Cell, Link, LinkEnd, Wall};
use crate::polygon::PolygonError;
use crate::predicates::{Orientation, orient};
use crate::{Bounds, Point, Polygon, point_key};

/// One direction of an edge of the subdivision, as seen from its tail node.
#[derive(Clone, Copy, Debug)]
struct HalfEdge {
    head: usize,
    /// Whether free space lies to the left of this direction (the cells are traced
    /// along these only).
    free_on_left: bool,
    /// The link this edge is, if it is one.
    link: Option<usize>,
}

pub(super) struct Subdivision {
    points: Vec<Point>,
    by_position: HashMap<(u64, u64), usize>,
    /// Outgoing half-edges of each node, counter-clockwise by direction.
    out: Vec<Vec<HalfEdge>>,
}

impl Subdivision {
    /// An empty subdivision.
    pub(super) fn new() -> Self {
        Subdivision {
            points: Vec::new(),
            by_position: HashMap::new(),
            out: Vec::new(),
        }
    }

    fn node(&mut self, p: Point) -> usize {
        *self.by_position.entry(point_key(p)).or_insert_with(|| {
            self.points.push(p);
            self.out.push(Vec::new());
            self.points.len() - 1
        })
    }

    /// Adds the edge `a -b` with free space on the left of `a -> b` (and, if
    /// `both_sides_free`, on the left of `b -> a` too).
    pub(super) fn edge(&mut self, a: Point, b: Point, both_sides_free: bool, link: Option<usize>) {
        let (na, nb) = (self.node(a), self.node(b));
        self.out[na].push(HalfEdge {
            head: nb,
            free_on_left: true,
            link,
        });
        self.out[nb].push(HalfEdge {
            head: na,
            free_on_left: both_sides_free,
            link,
        });
    }

    pub(super) fn sort_fans(&mut self) {
        for (v, fan) in self.out.iter_mut().enumerate() {
            let c = self.points[v];
            let points = &self.points;
            fan.sort_by(|x, y| angular_cmp(c, points[x.head], points[y.head]));
        }
    }

    /// Traces every face to the left of free half-edges.
    pub(super) fn faces(&self) -> Result<Vec<Cell>, PolygonError> {
        let mut seen: Vec<Vec<bool>> = self.out.iter().map(|f| vec![false; f.len()]).collect();
        let mut cells = Vec::new();
        // A face has at most as many sides as the subdivision has half-edges.
        let limit: usize = self.out.iter().map(Vec::len).sum();
        for start in 0..self.out.len() {
            for first in 0..self.out[start].len() {
                if seen[start][first] || !self.out[start][first].free_on_left {
                    continue;
                }
                let mut ring = Vec::new();
                let mut links = Vec::new();
                let (mut tail, mut slot) = (start, first);
                for _ in 0..=limit {
                    if seen[tail][slot] {
                        break;
                    }
                    seen[tail][slot] = true;
                    let he = self.out[tail][slot];
                    ring.push(self.points[tail]);
                    if let Some(l) = he.link {
                        links.push(l);
                    }
                    // At the head, turn to the next half-edge clockwise from the way back.
                    let head = he.head;
                    let back = self.out[head]
                        .iter()
                        .position(|h| h.head == tail)
                        .unwrap_or(0);
                    let n = self.out[head].len();
                    slot = (back + n - 1) % n;
                    tail = head;
                }
                cells.push(Cell {
                    polygon: Polygon::new(ring)?,
                    links,
                });
            }
        }
        Ok(cells)
    }
}

/// Orders directions from `c` counter-clockwise, starting from the positive x axis.
fn angular_cmp(c: Point, a: Point, b: Point) -> Ordering {
    let half = |p: Point| {
        let d = p - c;
        u8::from(!(d.y > 0.0 || (d.y == 0.0 && d.x > 0.0)))
    };
    half(a).cmp(&half(b)).then_with(|| match orient(c, a, b) {
        Orientation::Left => Ordering::Less,
        Orientation::Right => Ordering::Greater,
        Orientation::Collinear => Ordering::Equal,
    })
}

/// The free cells of the subdivision of `bounds` by `obstacles` and `links`.
///
/// # Errors
/// A face that is not a valid [`Polygon`] (should not happen for a valid subdivision).
///
/// # Complexity
/// O(E log E) for E = vertices + links.
pub(crate) fn trace_cells(
    bounds: &Bounds,
    obstacles: &[Polygon],
    links: &[Link],
) -> Result<Vec<Cell>, PolygonError> {
    let mut sub = Subdivision::new();
    for poly in obstacles {
        // Counter-clockwise: the obstacle is on the left of `a -> b`, free space on the
        // left of `b -> a`.
        for (a, b) in poly.edges() {
            sub.edge(b, a, false, None);
        }
    }
    for (i, link) in links.iter().enumerate() {
        sub.edge(link.from, link.to, true, Some(i));
    }
    // Walls, counter-clockwise, split where links end on them.
    let corners = bounds.corners();
    let walls = [
        (Wall::Bottom, corners[0], corners[1]),
        (Wall::Right, corners[1], corners[2]),
        (Wall::Top, corners[2], corners[3]),
        (Wall::Left, corners[3], corners[0]),
    ];
    for (wall, a, b) in walls {
        let mut stops = vec![a, b];
        for link in links {
            for (end, p) in link.ends.iter().zip([link.from, link.to]) {
                if *end == LinkEnd::Wall(wall) {
                    stops.push(p);
                }
            }
        }
        // Counter-clockwise along the wall, by the one coordinate that varies on it:
        // exact, where a projection onto the wall's direction would round points a
        // tiny distance apart (1e-15 from a corner on a wall of length 360) to the same
        // key and could leave them out of order.
        let along = |p: &Point| {
            (match wall {
                Wall::Bottom => p.x,
                Wall::Right => p.y,
                Wall::Top => -p.x,
                Wall::Left => -p.y,
            }) + 0.0
        };
        stops.sort_by(|p, q| along(p).total_cmp(&along(q)));
        stops.dedup();
        for w in stops.windows(2) {
            sub.edge(w[0], w[1], false, None);
        }
    }
    sub.sort_fans();
    sub.faces()
}
