//! The global optimum: the shortest collision-free path from start to goal over all
//! corridors.
//!
//! Queries ([`Navigator`], [`global_shortest_path`]) run the Polyanya search (Cui,
//! Harabor and Grastien, IJCAI 2017; the private `polyanya` module) over the convex
//! cells: view cones from a root (the start or a bend corner) pushed through the cells'
//! links in order of g + a lower bound through the link to the goal, so only the cells
//! near the optimal path are touched. The previous search stays as a reference
//! ([`visibility_graph_shortest_path`]): A* over the reduced visibility graph (start,
//! goal and the convex obstacle vertices; an edge only where its line is tangent to the
//! obstacle at each obstacle-vertex end), discovered lazily by pushing each node's view
//! cones through the cells (the private `visibility` module). Both give the same paths
//! (a property test compares them). Touching obstacle boundaries (sliding along an
//! edge, passing through a vertex) is allowed; entering an obstacle's interior is not.

use std::collections::BinaryHeap;
use std::sync::Mutex;

use rcpso_geometry::predicates::{Orientation, orient};
use rcpso_geometry::{Decomposition, Point};
use serde::{Deserialize, Serialize};

use crate::corridor::Corridor;
use crate::error::{DecompositionError, PlanError};
use crate::mesh::Mesh;
use crate::network::check_finite;
use crate::polyanya::{Cells, Least, Limits, Scratch, Stop, push_link, search};
use crate::visibility::{Expander, Node, Nodes};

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
/// Building the mesh costs O(sum over cells of edges x links of the cell), linear in
/// practice, plus O(c log c) to order c cells; then one query of [`Navigator`]: the
/// Polyanya search expands the nodes (a root's view into one cell) whose g + h is below
/// the optimal length, each at the cost of its cell's size, each corner a root once per
/// improvement of its g, with O(log N) per open-list operation; in practice the cells
/// near the optimal path. (Polyanya's worst case is exponential in theory: a cone tree
/// per root.) The corridor costs O(links) plus the fans at the bends.
pub fn global_shortest_path(
    decomposition: &Decomposition,
    start: Point,
    goal: Point,
) -> Result<GlobalPath, PlanError> {
    check_finite(start, goal)?;
    Navigator::new(decomposition)?.shortest_path(start, goal)
}

/// Many shortest-path queries on one decomposition: the mesh (cell adjacency, corners,
/// a point-location index, the cells in flat arrays) is built once, then each query
/// runs the Polyanya search (Cui, Harabor and Grastien, IJCAI 2017) on it, reusing its
/// arrays from query to query (behind a mutex: a `Navigator` can be shared between
/// threads; a query that finds them in use allocates its own).
///
/// ```
/// use rcpso_graph::geometry::{Decomposition, Point, Polygon};
/// use rcpso_graph::Navigator;
///
/// let square = |x: f64, y: f64| Polygon::new(vec![
///     Point::new(x, y), Point::new(x + 1.0, y), Point::new(x + 1.0, y + 1.0), Point::new(x, y + 1.0),
/// ]).unwrap();
/// // An L-shaped room of three unit squares.
/// let d = Decomposition::from_cells(vec![square(0.0, 0.0), square(1.0, 0.0), square(0.0, 1.0)]).unwrap();
/// let navigator = Navigator::new(&d).unwrap();
/// let (start, corner, goal) = (Point::new(1.8, 0.2), Point::new(1.0, 1.0), Point::new(0.5, 1.9));
/// let path = navigator.shortest_path(start, goal).unwrap();
/// assert_eq!(path.points, vec![start, corner, goal]); // round the inner corner
/// // Touching the corner is allowed: in sight of each other across it.
/// let straight = navigator.shortest_path(Point::new(1.5, 0.5), Point::new(0.5, 1.5)).unwrap();
/// assert!((straight.length - 2f64.sqrt()).abs() < 1e-12);
/// ```
#[derive(Debug)]
pub struct Navigator<'d> {
    mesh: Mesh<'d>,
    cells: Cells,
    scratch: Mutex<Scratch>,
    max_work: u64,
}

impl<'d> Navigator<'d> {
    /// The mesh of `decomposition`, checked.
    ///
    /// # Errors
    /// [`PlanError::InvalidDecomposition`] when the cells are not a consistent cell
    /// complex.
    ///
    /// # Complexity
    /// O(sum over cells of edges x links of the cell), linear in practice, plus
    /// O(c log c) to order c cells along a Z-order curve, and a point-location grid of
    /// about c buckets (each cell listed in the buckets its box meets).
    pub fn new(decomposition: &'d Decomposition) -> Result<Self, PlanError> {
        let mesh = Mesh::new(decomposition)?;
        let cells = Cells::new(&mesh);
        Ok(Navigator {
            mesh,
            cells,
            scratch: Mutex::new(Scratch::default()),
            max_work: u64::MAX,
        })
    }

    /// This navigator with a work budget per query: a query that has done more than
    /// `units` units of work without reaching the goal stops with
    /// [`PlanError::SearchBudget`] instead of running on. Without one (the default,
    /// `u64::MAX`) a query always runs to its end; see [`Navigator::shortest_path`] for
    /// how long that can take.
    ///
    /// A unit is a cell vertex looked at: each search node of the Polyanya search, and
    /// each view cone of the visibility-graph search it hands over to, counts the
    /// vertices of the cell it looks into. Polyanya counts the whole cell also where it
    /// looks at fewer of its vertices (a cone in a cell of more than six vertices is
    /// placed by bisection, O(log m) plus the vertices in view), so the count is an
    /// upper bound on the vertices looked at.
    #[must_use]
    pub fn with_max_work(mut self, units: u64) -> Self {
        self.max_work = units;
        self
    }

    /// The work budget per query ([`Navigator::with_max_work`]).
    pub fn max_work(&self) -> u64 {
        self.max_work
    }

    /// The shortest collision-free path from `start` to `goal`, with its corridor (see
    /// [`global_shortest_path`]).
    ///
    /// # Errors
    /// As [`global_shortest_path`], and [`PlanError::SearchBudget`] past the budget of
    /// [`Navigator::with_max_work`].
    ///
    /// # Complexity
    /// Point location O(cells in the point's grid bucket), then the search: each
    /// expansion costs the size of one cell, each open-list operation O(log N); it
    /// expands the search nodes whose f = g + h is below the optimal length (each
    /// corner as a root once per improvement of its g), in practice the cells near the
    /// optimal path. Past eight nodes per cell vertex (many thin cells round one
    /// obstacle: each bend's view crosses O(n) cells) it hands over to the
    /// visibility-graph search, O(n³) for n cell vertices in the worst case. Either way
    /// at most [`Navigator::max_work`] units. The corridor costs O(links) plus the fans
    /// at the bends.
    pub fn shortest_path(&self, start: Point, goal: Point) -> Result<GlobalPath, PlanError> {
        check_finite(start, goal)?;
        let mut own = None;
        let mut guard = self.scratch.try_lock().ok();
        let scratch = match guard.as_deref_mut() {
            Some(s) => s,
            None => own.insert(Scratch::default()),
        };
        let limits = Limits {
            hand_over: self.cells.hand_over,
            budget: self.max_work,
        };
        let found = search(&self.mesh, &self.cells, scratch, start, goal, limits);
        drop(guard);
        match found {
            Ok(found) => Ok(assemble(
                self.mesh.dec,
                start,
                goal,
                found.points,
                found.links,
            )),
            // Polyanya's cones multiply on meshes of many thin cells round one obstacle
            // (MAKLINK's wall links round a circle of n vertices: each bend's view
            // crosses O(n) cells); past `hand_over` nodes the visibility-graph search,
            // which gives the same path bit for bit (tests/it/reference.rs), takes
            // over on the same mesh, with what is left of the budget (and a cap per
            // expansion for broken meshes).
            Err(Stop::HandOver { work }) => {
                let mut expander = Expander::new(&self.mesh, work, self.max_work);
                visibility_on_mesh(&self.mesh, &mut expander, start, goal)
            }
            Err(Stop::Plan(e)) => Err(e),
        }
    }
}

/// The path through `points` with its corridor of `links`.
fn assemble(
    decomposition: &Decomposition,
    start: Point,
    goal: Point,
    points: Vec<Point>,
    links: Vec<usize>,
) -> GlobalPath {
    let length = points
        .windows(2)
        .map(|w| nalgebra::distance(&w[0], &w[1]))
        .sum();
    let corridor = Corridor::new(
        start,
        goal,
        links
            .iter()
            .map(|&l| (decomposition.links[l].from, decomposition.links[l].to))
            .collect(),
    );
    GlobalPath {
        length,
        points,
        links,
        corridor,
    }
}

/// [`global_shortest_path`] by the previous search, kept as a reference for tests: A*
/// over the reduced visibility graph (start, goal and the convex obstacle vertices),
/// discovered lazily by pushing each node's view cones through the cells.
///
/// # Errors
/// As [`global_shortest_path`].
///
/// # Complexity
/// A* expands each of the n + 2 nodes at most once; an expansion costs time
/// proportional to the view cones it pushes (about the size of the node's visibility
/// region in practice, O(n^2) in the worst case), plus O(log n) per relaxed edge; the
/// corridor costs one more expansion per path piece. Worst case O(n^3).
pub fn visibility_graph_shortest_path(
    decomposition: &Decomposition,
    start: Point,
    goal: Point,
) -> Result<GlobalPath, PlanError> {
    check_finite(start, goal)?;
    let mesh = Mesh::new(decomposition)?;
    let mut expander = Expander::new(&mesh, 0, u64::MAX);
    visibility_on_mesh(&mesh, &mut expander, start, goal)
}

/// [`visibility_graph_shortest_path`] on a mesh already built, with `expander`'s
/// budget.
fn visibility_on_mesh(
    mesh: &Mesh<'_>,
    expander: &mut Expander,
    start: Point,
    goal: Point,
) -> Result<GlobalPath, PlanError> {
    let nodes = Nodes::new(mesh, start, goal)?;
    let path = astar(&nodes, expander)?;
    let points: Vec<Point> = path.iter().map(|&v| nodes.position(v)).collect();
    let links = corridor_links(&nodes, expander, &path)?;
    Ok(assemble(mesh.dec, start, goal, points, links))
}

/// A* over the lazily expanded reduced visibility graph: the node sequence from start
/// to goal.
fn astar(nodes: &Nodes<'_, '_>, expander: &mut Expander) -> Result<Vec<Node>, PlanError> {
    let mesh = nodes.mesh;
    let goal = nodes.position(Node::Goal);
    let convex: Vec<bool> = (0..mesh.corners.len()).map(|id| mesh.is_bend(id)).collect();
    let mut g = vec![f64::INFINITY; nodes.len()];
    // Set when a node is pushed, so every node popped but the start has one.
    let mut parent: Vec<Option<Node>> = vec![None; nodes.len()];
    let mut closed = vec![false; nodes.len()];
    let mut heap = BinaryHeap::new();
    g[nodes.index(Node::Start)] = 0.0;
    heap.push(Open {
        f: nalgebra::distance(&nodes.position(Node::Start), &goal),
        key: Node::Start,
    });
    while let Some(Least { key: u, .. }) = heap.pop() {
        let ui = nodes.index(u);
        if closed[ui] {
            continue;
        }
        closed[ui] = true;
        if u == Node::Goal {
            let mut path = vec![u];
            let mut v = u;
            while let Some(p) = parent[nodes.index(v)] {
                path.push(p);
                v = p;
            }
            path.reverse();
            return Ok(path);
        }
        let q = nodes.position(u);
        let gu = g[ui];
        let tangent_u = match u {
            Node::Vertex(id) => Some(mesh.neighbours(id)),
            Node::Start | Node::Goal => None,
        };
        expander.expand(nodes, u, None, |v, _| {
            let vi = nodes.index(v);
            if v == u || closed[vi] {
                return false;
            }
            let pv = nodes.position(v);
            if let Node::Vertex(id) = v {
                if !convex[id] {
                    return false;
                }
                let (a, b) = mesh.neighbours(id);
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
            if d < g[vi] {
                g[vi] = d;
                parent[vi] = Some(u);
                heap.push(Open {
                    f: d + nalgebra::distance(&pv, &goal),
                    key: v,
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

/// The links the path `path` crosses, in order: for each straight piece, the cells its
/// view cone passes; at each bend, the links fanning out of the bend vertex between
/// the cell the path arrives in and the one it leaves by.
fn corridor_links(
    nodes: &Nodes<'_, '_>,
    expander: &mut Expander,
    path: &[Node],
) -> Result<Vec<usize>, PlanError> {
    let mut links: Vec<usize> = Vec::new();
    let push = push_link;
    let mut arrival: Option<usize> = None;
    for w in path.windows(2) {
        let (u, v) = (w[0], w[1]);
        let mut found = None;
        expander.expand(nodes, u, Some(nodes.position(v)), |seen, frame| {
            let hit = seen == v;
            if hit {
                found = Some(frame);
            }
            hit
        })?;
        let Some(frame) = found else {
            return Err(DecompositionError::UntraceablePiece {
                from: nodes.position(u),
                to: nodes.position(v),
            }
            .into());
        };
        let (departure, chain, here) = expander.chain(frame);
        if let Some(a) = arrival
            && let Node::Vertex(id) = u
        {
            for l in nodes.mesh.fan(id, a, departure).unwrap_or_default() {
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

/// An entry of the A* open list: the smallest `f` pops first (of equal `f`, the first
/// node in [`Node`]'s order).
type Open = Least<Node>;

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
    fn inconsistent_decompositions_are_typed_errors() {
        let mut dec = two_cells(true);
        dec.cells[0].links.push(3);
        assert_eq!(
            global_shortest_path(&dec, pt(0.5, 0.5), pt(1.5, 0.5)),
            Err(PlanError::InvalidDecomposition(
                DecompositionError::MissingLink {
                    cell: 0,
                    link: 3,
                    links: 1
                }
            ))
        );
        let mut dec = two_cells(true);
        dec.cells.push(dec.cells[1].clone());
        let err = global_shortest_path(&dec, pt(0.5, 0.5), pt(1.5, 0.5)).unwrap_err();
        assert_eq!(
            err.to_string(),
            "inconsistent decomposition: link 0 bounds 3 cells (0, 1, 2), a link bounds at most two"
        );
    }

    #[test]
    fn same_point() {
        let dec = two_cells(true);
        let path = global_shortest_path(&dec, pt(0.5, 0.5), pt(0.5, 0.5)).unwrap();
        assert_eq!(path.length, 0.0);
    }
}
