//! The global optimum: the shortest collision-free path from start to goal over all
//! corridors.
//!
//! A* over the reduced visibility graph (start, goal and the convex obstacle vertices;
//! an edge only where its line is tangent to the obstacle at each obstacle-vertex end),
//! with the graph discovered lazily: when a node is expanded, its visible vertices are
//! found by pushing view cones out through the convex cells of the decomposition
//! (the triangular-expansion idea of Bungiu et al., on convex cells). Cone bounds are
//! always rays through input points, so every visibility decision is an exact
//! orientation test. Touching obstacle boundaries (sliding along an edge, passing
//! through a vertex) is allowed; entering an obstacle's interior is not.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use rcpso_geometry::predicates::{Orientation, orient};
use rcpso_geometry::{Decomposition, Point};
use serde::{Deserialize, Serialize};

use crate::corridor::Corridor;
use crate::error::PlanError;
use crate::mesh::Mesh;
use crate::network::check_finite;

/// The shortest collision-free path and the corridor of free links it crosses.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GlobalPath {
    /// The path's length.
    pub length: f64,
    /// Start, the obstacle vertices the path bends at, goal.
    pub points: Vec<Point>,
    /// The free links the path crosses or touches, in path order (indices into the
    /// decomposition's links). Where the path wraps round an obstacle vertex, the links
    /// that fan out of that vertex between the cells before and after it are included.
    pub links: Vec<usize>,
    /// The corridor of those links, oriented as the decomposition gives them; its exact
    /// optimum ([`crate::exact_corridor`]) is this path.
    pub corridor: Corridor,
}

/// The shortest collision-free path from `start` to `goal` among the obstacles of
/// `decomposition`, with its corridor.
///
/// # Errors
/// [`PlanError::NonFinite`]; [`PlanError::StartNotFree`] / [`PlanError::GoalNotFree`]
/// for a point in no cell; [`PlanError::Unreachable`] when the goal cannot be reached
/// ("no collision-free path from start to goal"); [`PlanError::InvalidDecomposition`]
/// when the cells are not a consistent cell complex.
///
/// # Complexity
/// A* expands each node at most once; an expansion costs time proportional to the
/// view cones it pushes (about the size of the node's visibility region, O(n) in the
/// worst case for n obstacle vertices), plus O(log n) per relaxed edge. Worst case
/// O(n^2 log n); on cluttered maps far less, since visibility regions are small and A*
/// expands only nodes near the optimal path.
pub fn global_shortest_path(
    decomposition: &Decomposition,
    start: Point,
    goal: Point,
) -> Result<GlobalPath, PlanError> {
    check_finite(start, goal)?;
    let mesh = Mesh::new(decomposition)?;
    let start_cells = mesh.cells_containing(start);
    if start_cells.is_empty() {
        return Err(PlanError::StartNotFree(start));
    }
    let goal_cells = mesh.cells_containing(goal);
    if goal_cells.is_empty() {
        return Err(PlanError::GoalNotFree(goal));
    }
    let mut expander = Expander::new(&mesh, goal, &goal_cells);
    let nodes = astar(&mesh, &mut expander, start, goal, &start_cells)?;
    let n = mesh.vertices.len();
    let pos = |v: usize| match v {
        v if v == n => start,
        v if v == n + 1 => goal,
        v => mesh.vertex(v),
    };
    let points: Vec<Point> = nodes.iter().map(|&v| pos(v)).collect();
    let length = points
        .windows(2)
        .map(|w| nalgebra::distance(&w[0], &w[1]))
        .sum();
    let links = corridor_links(&mesh, &mut expander, &nodes, &start_cells, start, goal)?;
    let corridor = Corridor::new(
        start,
        goal,
        links
            .iter()
            .map(|&l| (decomposition.links[l].from, decomposition.links[l].to))
            .collect(),
    );
    Ok(GlobalPath {
        length,
        points,
        links,
        corridor,
    })
}

/// A* over the lazily expanded reduced visibility graph: the node sequence from start
/// (id n) to goal (id n + 1).
fn astar(
    mesh: &Mesh<'_>,
    expander: &mut Expander<'_, '_>,
    start: Point,
    goal: Point,
    start_cells: &[usize],
) -> Result<Vec<usize>, PlanError> {
    let n = mesh.vertices.len();
    let (s, t) = (n, n + 1);
    let pos = |v: usize| match v {
        v if v == s => start,
        v if v == t => goal,
        v => mesh.vertex(v),
    };
    let convex: Vec<bool> = mesh
        .vertices
        .iter()
        .map(|&(o, i)| mesh.dec.obstacles[o].is_convex_vertex(i))
        .collect();
    let mut g = vec![f64::INFINITY; n + 2];
    let mut parent = vec![usize::MAX; n + 2];
    let mut closed = vec![false; n + 2];
    let mut heap = BinaryHeap::new();
    g[s] = 0.0;
    heap.push(Open {
        f: nalgebra::distance(&start, &goal),
        node: s,
    });
    while let Some(Open { node: u, .. }) = heap.pop() {
        if closed[u] {
            continue;
        }
        closed[u] = true;
        if u == t {
            let mut path = vec![t];
            let mut v = t;
            while v != s {
                v = parent[v];
                if v == usize::MAX {
                    return Err(PlanError::InvalidDecomposition(
                        "broken A* parent chain".into(),
                    ));
                }
                path.push(v);
            }
            path.reverse();
            return Ok(path);
        }
        let q = pos(u);
        let gu = g[u];
        let tangent_u = (u < n).then(|| mesh.neighbours(u));
        let from = if u == s {
            Viewpoint::Point(start, start_cells)
        } else {
            Viewpoint::Vertex(u)
        };
        expander.expand(from, None, |seen, _| {
            let v = match seen {
                Seen::Goal => t,
                Seen::Vertex(v) => v,
            };
            if v == u || closed[v] {
                return false;
            }
            let pv = pos(v);
            if v < n {
                if !convex[v] {
                    return false;
                }
                let (a, b) = mesh.neighbours(v);
                if opposite(orient(q, pv, a), orient(q, pv, b)) {
                    return false;
                }
            }
            if let Some((a, b)) = tangent_u
                && opposite(orient(q, pv, a), orient(q, pv, b))
            {
                return false;
            }
            let d = gu + nalgebra::distance(&q, &pv);
            if d < g[v] {
                g[v] = d;
                parent[v] = u;
                heap.push(Open {
                    f: d + nalgebra::distance(&pv, &goal),
                    node: v,
                });
            }
            false
        })?;
    }
    Err(PlanError::Unreachable)
}

fn opposite(a: Orientation, b: Orientation) -> bool {
    matches!(
        (a, b),
        (Orientation::Left, Orientation::Right) | (Orientation::Right, Orientation::Left)
    )
}

/// The links the path `nodes` crosses, in order: for each straight piece, the cells its
/// view cone passes; at each bend, the links fanning out of the bend vertex between
/// the cell the path arrives in and the one it leaves by.
fn corridor_links(
    mesh: &Mesh<'_>,
    expander: &mut Expander<'_, '_>,
    nodes: &[usize],
    start_cells: &[usize],
    start: Point,
    goal: Point,
) -> Result<Vec<usize>, PlanError> {
    let n = mesh.vertices.len();
    let pos = |v: usize| match v {
        v if v == n => start,
        v if v == n + 1 => goal,
        v => mesh.vertex(v),
    };
    let mut links: Vec<usize> = Vec::new();
    let push = |links: &mut Vec<usize>, l: usize| {
        if links.last() == Some(&l) {
            links.pop();
        } else {
            links.push(l);
        }
    };
    let mut arrival: Option<usize> = None;
    for w in nodes.windows(2) {
        let (u, v) = (w[0], w[1]);
        let q = pos(u);
        let from = if u == n {
            Viewpoint::Point(q, start_cells)
        } else {
            Viewpoint::Vertex(u)
        };
        let mut found = None;
        expander.expand(from, Some(pos(v)), |seen, frame| {
            let hit = match seen {
                Seen::Goal => v == n + 1,
                Seen::Vertex(id) => id == v,
            };
            if hit {
                found = Some(frame);
            }
            hit
        })?;
        let Some(frame) = found else {
            return Err(PlanError::InvalidDecomposition(
                "a path piece found by A* cannot be traced through the cells".into(),
            ));
        };
        let (departure, chain, here) = expander.chain(frame);
        if let Some(a) = arrival
            && u < n
        {
            for l in fan(mesh, u, a, departure).unwrap_or_default() {
                push(&mut links, l);
            }
        }
        for l in chain {
            push(&mut links, l);
        }
        arrival = Some(here);
    }
    Ok(links)
}

/// The links out of obstacle vertex `v` between cells `from` and `to`, going round `v`
/// through free space; `None` if neither way round reaches `to`.
fn fan(mesh: &Mesh<'_>, v: usize, from: usize, to: usize) -> Option<Vec<usize>> {
    if from == to {
        return Some(Vec::new());
    }
    let limit = mesh.vertex_cells.get(v)?.len() + 1;
    for forward in [true, false] {
        let mut cur = from;
        let mut links = Vec::new();
        for _ in 0..limit {
            let Some(j) = mesh.vertex_id[cur].iter().position(|&id| id == Some(v)) else {
                break;
            };
            let m = mesh.vertex_id[cur].len();
            let e = if forward { j } else { (j + m - 1) % m };
            let Some(acr) = mesh.across[cur][e] else {
                break;
            };
            links.push(acr.link);
            cur = acr.cell;
            if cur == to {
                return Some(links);
            }
        }
    }
    None
}

/// An entry of the A* open list, ordered so the smallest `f` pops first.
#[derive(Clone, Copy, Debug)]
struct Open {
    f: f64,
    node: usize,
}

impl PartialEq for Open {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Open {}
impl PartialOrd for Open {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Open {
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .f
            .total_cmp(&self.f)
            .then_with(|| other.node.cmp(&self.node))
    }
}

/// What a view cone reached.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Seen {
    /// A flat obstacle-vertex id.
    Vertex(usize),
    /// The goal point.
    Goal,
}

/// A ray from the viewpoint `q`: towards a point, or away from it.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Ray {
    To(Point),
    Away(Point),
}

/// The turn from ray `a` to ray `b` seen from `q`, as `orient(q, a, b)` would give for
/// points on them (exact: an `Away` ray just flips the sign).
fn turn(q: Point, a: Ray, b: Ray) -> Orientation {
    let (pa, fa) = match a {
        Ray::To(p) => (p, false),
        Ray::Away(p) => (p, true),
    };
    let (pb, fb) = match b {
        Ray::To(p) => (p, false),
        Ray::Away(p) => (p, true),
    };
    let o = orient(q, pa, pb);
    if fa != fb {
        match o {
            Orientation::Left => Orientation::Right,
            Orientation::Right => Orientation::Left,
            Orientation::Collinear => Orientation::Collinear,
        }
    } else {
        o
    }
}

/// Whether ray `x` lies in the closed cone from `r` counter-clockwise to `l` (an angle
/// strictly between 0 and 180 degrees). Exact for any `x`.
fn member(q: Point, r: Ray, l: Ray, x: Ray) -> bool {
    turn(q, r, x) != Orientation::Right && turn(q, x, l) != Orientation::Right
}

/// A view cone inside one cell: the cell, the link it came in by, the cone's right and
/// left bounding rays (`None` for a root around a free point: the whole cell), whether
/// its bounds may be more than 180 degrees away from the cell's edges (a tangent wedge
/// at a root vertex), and the frame it came from.
#[derive(Clone, Copy, Debug)]
struct Frame {
    cell: usize,
    entry: usize,
    cone: Option<(Ray, Ray)>,
    wedge: bool,
    parent: usize,
}

const NONE: usize = usize::MAX;

/// Where a visibility expansion starts.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Viewpoint<'c> {
    /// A free point (start) and the cells whose closure holds it: everything in view.
    Point(Point, &'c [usize]),
    /// A convex obstacle vertex (flat id): only directions tangent to its obstacle,
    /// the two wedges between each edge and the other edge's extension.
    Vertex(usize),
}

/// View-cone expansion through the cells, with reusable buffers.
pub(crate) struct Expander<'m, 'd> {
    mesh: &'m Mesh<'d>,
    goal: Point,
    goal_cell: Vec<bool>,
    frames: Vec<Frame>,
    stack: Vec<usize>,
    cap: usize,
}

impl<'m, 'd> Expander<'m, 'd> {
    pub(crate) fn new(mesh: &'m Mesh<'d>, goal: Point, goal_cells: &[usize]) -> Self {
        let mut goal_cell = vec![false; mesh.dec.cells.len()];
        for &c in goal_cells {
            goal_cell[c] = true;
        }
        let edges: usize = mesh.across.iter().map(Vec::len).sum();
        Expander {
            mesh,
            goal,
            goal_cell,
            frames: Vec::new(),
            stack: Vec::new(),
            cap: edges.saturating_mul(edges).clamp(1 << 16, 1 << 22),
        }
    }

    /// Pushes view cones out from `from`, calling `seen` for every obstacle vertex and
    /// for the goal in view (a point may be reported more than once; from a vertex, only
    /// what lies in its tangent wedges). With `target`, only cones whose closure holds
    /// the direction to `target` are followed. `seen` returns `true` to stop.
    pub(crate) fn expand(
        &mut self,
        from: Viewpoint<'_>,
        target: Option<Point>,
        mut seen: impl FnMut(Seen, usize) -> bool,
    ) -> Result<(), PlanError> {
        let mesh = self.mesh;
        self.frames.clear();
        self.stack.clear();
        let q = match from {
            Viewpoint::Point(q, cells) => {
                for &c in cells.iter().rev() {
                    self.frames.push(Frame {
                        cell: c,
                        entry: NONE,
                        cone: None,
                        wedge: false,
                        parent: NONE,
                    });
                }
                q
            }
            Viewpoint::Vertex(id) => {
                let q = mesh.vertex(id);
                let (prev, next) = mesh.neighbours(id);
                let wedges = [
                    (Ray::To(prev), Ray::Away(next)),
                    (Ray::Away(prev), Ray::To(next)),
                ];
                for &c in mesh.vertex_cells[id].iter().rev() {
                    for w in wedges {
                        self.frames.push(Frame {
                            cell: c,
                            entry: NONE,
                            cone: Some(w),
                            wedge: true,
                            parent: NONE,
                        });
                    }
                }
                q
            }
        };
        self.stack.extend((0..self.frames.len()).rev());
        let in_cone = |(r, l): (Ray, Ray), x: Point| {
            turn(q, r, Ray::To(x)) != Orientation::Right
                && turn(q, l, Ray::To(x)) != Orientation::Left
        };
        while let Some(f) = self.stack.pop() {
            let frame = self.frames[f];
            let cell = frame.cell;
            let vs = mesh.dec.cells[cell].polygon.vertices();
            let m = vs.len();
            for (j, &x) in vs.iter().enumerate() {
                if let Some(id) = mesh.vertex_id[cell][j] {
                    let visible = match frame.cone {
                        None => x != q,
                        Some(cone) => in_cone(cone, x),
                    };
                    if visible && seen(Seen::Vertex(id), f) {
                        return Ok(());
                    }
                }
            }
            if self.goal_cell[cell] {
                let visible = match frame.cone {
                    None => true,
                    Some(cone) => in_cone(cone, self.goal),
                };
                if visible && seen(Seen::Goal, f) {
                    return Ok(());
                }
            }
            for j in 0..m {
                let Some(acr) = mesh.across[cell][j] else {
                    continue;
                };
                if acr.link == frame.entry {
                    continue;
                }
                let (a, b) = (Ray::To(vs[j]), Ray::To(vs[(j + 1) % m]));
                let (r, l) = match frame.cone {
                    None => (a, b),
                    Some((r, l)) if frame.wedge => {
                        // Bounds and edge may be far apart: intersect two cones exactly.
                        if turn(q, a, b) != Orientation::Left {
                            continue;
                        }
                        let nr = if member(q, a, b, r) {
                            r
                        } else if member(q, r, l, a) {
                            a
                        } else {
                            continue;
                        };
                        let nl = if member(q, a, b, l) {
                            l
                        } else if member(q, r, l, b) {
                            b
                        } else {
                            continue;
                        };
                        (nr, nl)
                    }
                    Some((r, l)) => (
                        if turn(q, r, a) == Orientation::Right {
                            r
                        } else {
                            a
                        },
                        if turn(q, l, b) == Orientation::Left {
                            l
                        } else {
                            b
                        },
                    ),
                };
                if turn(q, r, l) != Orientation::Left {
                    continue;
                }
                if let Some(t) = target
                    && !in_cone((r, l), t)
                {
                    continue;
                }
                if self.frames.len() >= self.cap {
                    return Err(PlanError::InvalidDecomposition(
                        "view-cone expansion does not terminate".into(),
                    ));
                }
                self.frames.push(Frame {
                    cell: acr.cell,
                    entry: acr.link,
                    cone: Some((r, l)),
                    wedge: false,
                    parent: f,
                });
                self.stack.push(self.frames.len() - 1);
            }
        }
        Ok(())
    }

    /// For a frame of the last expansion: the root cell, the links entered on the way
    /// (in order), and the frame's cell.
    fn chain(&self, mut f: usize) -> (usize, Vec<usize>, usize) {
        let here = self.frames[f].cell;
        let mut links = Vec::new();
        while self.frames[f].parent != NONE {
            links.push(self.frames[f].entry);
            f = self.frames[f].parent;
        }
        links.reverse();
        (self.frames[f].cell, links, here)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact_corridor;
    use crate::mesh::tests::{pt, two_cells};

    #[test]
    fn straight_across_the_link() {
        let dec = two_cells(true);
        let path = global_shortest_path(&dec, pt(0.5, 0.2), pt(1.5, 0.8)).unwrap();
        assert!((path.length - (1.0f64 + 0.36).sqrt()).abs() < 1e-12);
        assert_eq!(path.points, vec![pt(0.5, 0.2), pt(1.5, 0.8)]);
        assert_eq!(path.links, vec![0]);
        let o = exact_corridor(&path.corridor).unwrap();
        assert!((o.length - path.length).abs() < 1e-12);
    }

    #[test]
    fn errors() {
        let dec = two_cells(false);
        assert_eq!(
            global_shortest_path(&dec, pt(0.5, 0.5), pt(1.5, 0.5)),
            Err(PlanError::Unreachable)
        );
        let dec = two_cells(true);
        assert_eq!(
            global_shortest_path(&dec, pt(0.5, 0.5), pt(2.5, 0.5)),
            Err(PlanError::GoalNotFree(pt(2.5, 0.5)))
        );
        assert_eq!(
            global_shortest_path(&dec, pt(0.5, f64::INFINITY), pt(1.5, 0.5)),
            Err(PlanError::NonFinite)
        );
    }

    #[test]
    fn same_point() {
        let dec = two_cells(true);
        let path = global_shortest_path(&dec, pt(0.5, 0.5), pt(0.5, 0.5)).unwrap();
        assert_eq!(path.length, 0.0);
    }
}
