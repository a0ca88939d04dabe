//! Shortest-path queries on the convex cells by the Polyanya search (Cui, Harabor and
//! Grastien, "Compromise-free Pathfinding on a Navigation Mesh", IJCAI 2017), written
//! from the paper's description.
//!
//! A search node is a root (the start, or an obstacle corner the path bends at) and the
//! view cone from it into one cell: either through an interval of a link (the part of
//! the link the root sees through its parent's cone), or, at a root, the whole cell (the
//! start's cells) or, at a bend, the view on past the corner in each cell round it.
//! Nodes are expanded in order of f = g + h: g is the length to the root, h the length
//! from the root through the interval to the goal (the goal mirrored across the link's
//! line when it is on the root's side), a lower bound, so the first goal popped is the
//! optimum. Expanding a node pushes its cone through the links of its cell (the
//! observable successors); every bend corner (a reflex corner of the free space) the
//! cone sees along a ray that touches the obstacle there, rather than running into it,
//! becomes a new root (the non-observable successors: the view from the ray's
//! extension round to the ring edge on the obstacle's side, in each cell round the
//! corner, cut to the cell's angle there). A bend is an open-list entry of its own
//! (f = g + its distance to the goal); its views are made when it comes off the list.
//! Pruning, as in the paper: a corner becomes a root again only when reached by a
//! strictly shorter g (root-level pruning; its older nodes are dropped when popped);
//! cells that lead nowhere (one link, no bend corner, not the goal's) are not entered
//! (dead ends); and a node with a single successor from the same root is expanded at
//! once, without the open list (intermediate expansions).
//!
//! Every topological decision (which side, which cone) is an exact orientation test on
//! input points: cone bounds are rays from the root through mesh vertices (or away from
//! them); only g and h are computed in floating point.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use rcpso_geometry::Point;
use rcpso_geometry::predicates::Orientation;

use crate::error::PlanError;
use crate::mesh::Mesh;
use crate::visibility::{Ray, clip, in_cone, orient_filtered, turn};

mod cells;

pub(crate) use cells::Cells;
use cells::{NONE, to_u32};

/// A root: where a path piece starts, the corner there (`NONE` for the start), the
/// length from the start, the node it was seen from and the view on past it (bounds
/// from the corner; unused at the start).
#[derive(Clone, Copy, Debug)]
struct Root {
    at: Point,
    corner: u32,
    g: f64,
    parent: u32,
    turn: (Ray, Ray),
}

/// A search node: the view from a root into a cell.
#[derive(Clone, Copy, Debug)]
struct Node {
    /// The cell the cone is in.
    cell: u32,
    /// The link the cone entered by (`NONE` at a root).
    link: u32,
    /// The node this one came from (`NONE` for the start's).
    parent: u32,
    /// Index into the roots.
    root: u32,
    /// Right and left bounds from the root; `None` for the whole cell.
    cone: Option<(Ray, Ray)>,
    /// Whether the bounds are a corner's tangent wedge (may be far from the cell).
    wedge: bool,
    /// The index in the cell of the edge the cone entered by, when it is the cell's
    /// only edge on that link and shared with the cell it came from; or, with
    /// [`AT_VERTEX`], of the vertex the root is at (a bend's view, a plain cone within
    /// the cell's angle there); else `NONE`.
    entry: u32,
}

/// What an open-list entry is, in the order ties pop.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Kind {
    /// The goal, seen from the node of that index.
    Goal,
    /// A root at a bend whose views are still to be made, by root index.
    Bend,
    /// A node, by index.
    Node,
}

/// An open-list entry: smallest `f` first, then the goal, a bend, a node, then the
/// oldest; packed into one integer whose largest value is that first (`BinaryHeap` is a
/// max-heap), so that a comparison is one integer comparison.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
struct Open(u128);

impl Open {
    /// The entry for `key` at `f` (the order of [`f64::total_cmp`], then of the key).
    fn new(f: f64, (kind, index): (Kind, u32)) -> Self {
        let bits = f.to_bits();
        // Monotone in `total_cmp`: negative values flipped, positive ones above them.
        let order = if bits >> 63 == 1 {
            !bits
        } else {
            bits | 1 << 63
        };
        let key = (kind as u64) << 32 | u64::from(index);
        Open(!(u128::from(order) << 64 | u128::from(key)))
    }

    /// The entry's key.
    fn key(self) -> (Kind, u32) {
        let key = !self.0 as u64;
        let kind = match key >> 32 {
            0 => Kind::Goal,
            1 => Kind::Bend,
            _ => Kind::Node,
        };
        (kind, key as u32)
    }
}

/// An entry of a max-heap open list ordered so that the smallest `f` pops first, of
/// equal `f` the smallest key.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Least<K> {
    pub f: f64,
    pub key: K,
}

impl<K: Ord> PartialEq for Least<K> {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl<K: Ord> Eq for Least<K> {}
impl<K: Ord> PartialOrd for Least<K> {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl<K: Ord> Ord for Least<K> {
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .f
            .total_cmp(&self.f)
            .then_with(|| other.key.cmp(&self.key))
    }
}

/// The per-query arrays, kept between queries.
#[derive(Debug, Default)]
pub(crate) struct Scratch {
    nodes: Vec<Node>,
    roots: Vec<Root>,
    open: BinaryHeap<Open>,
    /// Per corner: the shortest g it was reached by in this query.
    best: Vec<f64>,
    /// The corners whose `best` was set.
    touched: Vec<u32>,
    /// Per cell: whether it holds the goal.
    goal_cell: Vec<bool>,
    /// Successors of the node being expanded: (f, node).
    batch: Vec<(f64, Node)>,
    /// Nodes to expand now (a bend's views).
    stack: Vec<u32>,
    /// The work units done in this query.
    work: u64,
    /// The cells holding the start and the goal.
    start_cells: Vec<u32>,
    goal_cells: Vec<u32>,
}

/// Where a search stops short of an answer: at the node count where it hands over to
/// the visibility graph, or at the work budget.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Limits {
    /// Hand over past this many nodes.
    pub hand_over: usize,
    /// Stop past this many work units (cell vertices of the cells expanded).
    pub budget: u64,
}

/// Why a search ended without a path.
#[derive(Debug)]
pub(crate) enum Stop {
    /// No path, a point not free, or the work budget spent.
    Plan(PlanError),
    /// More than [`Limits::hand_over`] nodes, after `work` units.
    HandOver {
        /// The work units done.
        work: u64,
    },
}

impl From<PlanError> for Stop {
    fn from(e: PlanError) -> Self {
        Stop::Plan(e)
    }
}

/// The result of a search: the path's points (start, bends, goal) and the links it
/// crosses, in order (see [`crate::GlobalPath`]).
pub(crate) struct Found {
    pub points: Vec<Point>,
    pub links: Vec<usize>,
}

/// The shortest path from `start` to `goal`.
///
/// # Errors
/// [`PlanError::StartNotFree`] / [`PlanError::GoalNotFree`] for a point in no cell;
/// [`PlanError::Unreachable`]; [`PlanError::SearchBudget`] past [`Limits::budget`]
/// work units, a unit being a vertex of a cell expanded; [`Stop::HandOver`] past
/// [`Limits::hand_over`] nodes.
///
/// # Complexity
/// Each expansion costs O(size of the cell); the search expands the nodes whose f is
/// below the optimum, each root (corner) once per improvement of its g, with O(log N)
/// per open-list operation. Worst case exponential in theory as for Polyanya (a cone
/// tree per root); in practice it touches the cells near the optimal path only.
pub(crate) fn search(
    mesh: &Mesh<'_>,
    cells: &Cells,
    scratch: &mut Scratch,
    start: Point,
    goal: Point,
    limits: Limits,
) -> Result<Found, Stop> {
    let s = scratch;
    let mut start_cells = std::mem::take(&mut s.start_cells);
    let mut goal_cells = std::mem::take(&mut s.goal_cells);
    cells.locate(start, &mut start_cells);
    cells.locate(goal, &mut goal_cells);
    let found = if start_cells.is_empty() {
        Err(PlanError::StartNotFree(start).into())
    } else if goal_cells.is_empty() {
        Err(PlanError::GoalNotFree(goal).into())
    } else {
        s.nodes.clear();
        s.roots.clear();
        s.work = 0;
        s.open.clear();
        if s.best.len() != mesh.corners.len() {
            s.best = vec![f64::INFINITY; mesh.corners.len()];
        }
        if s.goal_cell.len() != cells.dead_end.len() {
            s.goal_cell = vec![false; cells.dead_end.len()];
        }
        for &c in &goal_cells {
            s.goal_cell[c as usize] = true;
        }
        let found = run(cells, s, start, &start_cells, goal, limits);
        for &c in &goal_cells {
            s.goal_cell[c as usize] = false;
        }
        for &id in &s.touched {
            s.best[id as usize] = f64::INFINITY;
        }
        s.touched.clear();
        found
    };
    s.start_cells = start_cells;
    s.goal_cells = goal_cells;
    let node = found?;
    // The chain of nodes back from the goal's: the roots are the path's points, the
    // links entered its corridor, with the fan of links round each bend between the
    // cell the path arrives in and the one it leaves by.
    let mut points = vec![goal];
    let mut at = node;
    let mut root = NONE;
    while at != NONE {
        let n = s.nodes[at as usize];
        if n.root != root {
            points.push(s.roots[n.root as usize].at);
            root = n.root;
        }
        s.stack.push(at);
        at = n.parent;
    }
    points.reverse();
    let mut links: Vec<usize> = Vec::new();
    let mut previous: Option<usize> = None;
    while let Some(at) = s.stack.pop() {
        let n = s.nodes[at as usize];
        let cell = cells.original[n.cell as usize] as usize;
        if n.link != NONE {
            push_link(&mut links, n.link as usize);
        } else if let (corner, Some(from)) = (s.roots[n.root as usize].corner, previous)
            && corner != NONE
        {
            for l in mesh.fan(corner as usize, from, cell).unwrap_or_default() {
                push_link(&mut links, l);
            }
        }
        previous = Some(cell);
    }
    Ok(Found { points, links })
}

/// Appends link `l` to a corridor's links, or takes it off again when the path comes
/// straight back across it.
pub(crate) fn push_link(links: &mut Vec<usize>, l: usize) {
    if links.last() == Some(&l) {
        links.pop();
    } else {
        links.push(l);
    }
}

/// The search itself: the node the goal was seen from.
fn run(
    cells: &Cells,
    s: &mut Scratch,
    start: Point,
    start_cells: &[u32],
    goal: Point,
    limits: Limits,
) -> Result<u32, Stop> {
    s.roots.push(Root {
        at: start,
        corner: NONE,
        g: 0.0,
        parent: NONE,
        turn: (Ray::To(start), Ray::To(start)),
    });
    let h0 = dist(start, goal);
    for &c in start_cells {
        push(
            s,
            h0,
            Node {
                cell: c,
                link: NONE,
                parent: NONE,
                root: 0,
                cone: None,
                wedge: false,
                entry: NONE,
            },
        );
    }
    let mut stack = std::mem::take(&mut s.stack);
    let found = loop {
        let Some((kind, index)) = s.open.pop().map(Open::key) else {
            break Err(PlanError::Unreachable.into());
        };
        stack.clear();
        match kind {
            Kind::Goal => break Ok(index),
            Kind::Node => stack.push(index),
            Kind::Bend => {
                let first = s.nodes.len();
                views(cells, s, index);
                stack.extend((first..s.nodes.len()).rev().map(to_u32));
            }
        }
        if let Err(e) = expand_all(cells, s, &mut stack, goal, limits) {
            break Err(e);
        }
    };
    s.stack = stack;
    found
}

/// Expands the nodes on `stack`, and at once every single successor from the same root.
///
/// # Errors
/// [`PlanError::SearchBudget`] past the budget, [`Stop::HandOver`] past the nodes
/// allowed.
fn expand_all(
    cells: &Cells,
    s: &mut Scratch,
    stack: &mut Vec<u32>,
    goal: Point,
    limits: Limits,
) -> Result<(), Stop> {
    while let Some(mut at) = stack.pop() {
        loop {
            let n = s.nodes[at as usize];
            let root = s.roots[n.root as usize];
            if root.corner != NONE && root.g > s.best[root.corner as usize] {
                break;
            }
            expand(cells, s, at, goal);
            s.work += cells.range(n.cell as usize).len() as u64;
            if s.work > limits.budget {
                return Err(PlanError::SearchBudget {
                    work: s.work,
                    budget: limits.budget,
                }
                .into());
            }
            if s.nodes.len() > limits.hand_over {
                return Err(Stop::HandOver { work: s.work });
            }
            // A single successor from the same root: expand it at once.
            match s.batch.as_slice() {
                [(_, only)] if only.root == n.root => {
                    let only = *only;
                    s.batch.clear();
                    s.nodes.push(only);
                    at = to_u32(s.nodes.len() - 1);
                }
                _ => {
                    let batch = std::mem::take(&mut s.batch);
                    for &(f, child) in &batch {
                        push(s, f, child);
                    }
                    s.batch = batch;
                    s.batch.clear();
                    break;
                }
            }
        }
    }
    Ok(())
}

fn push(s: &mut Scratch, f: f64, node: Node) {
    s.nodes.push(node);
    s.open
        .push(Open::new(f, (Kind::Node, to_u32(s.nodes.len() - 1))));
}

/// Expands node `at`: the goal if in view (onto the open list), new roots at the bend
/// corners in view (onto the open list), and the cones through the cell's links (into
/// `s.batch`).
fn expand(cells: &Cells, s: &mut Scratch, at: u32, goal: Point) {
    let n = s.nodes[at as usize];
    let root = s.roots[n.root as usize];
    let q = root.at;
    let cell = n.cell as usize;
    let range = cells.range(cell);
    let visible = |x: Point| match n.cone {
        None => x != q,
        Some(cone) => in_cone(q, cone, x),
    };
    if s.goal_cell[cell] && (n.cone.is_none() || visible(goal)) {
        s.open
            .push(Open::new(root.g + dist(q, goal), (Kind::Goal, at)));
    }
    if let (Some(cone), false) = (n.cone, n.wedge)
        && n.entry != NONE
    {
        expand_cone(cells, s, at, cone, n.entry, goal);
        return;
    }
    let entered = |k: usize| {
        let v = cells.vertices[k];
        n.link != NONE && v.link == n.link && v.shared
    };
    for k in range.clone() {
        let v = cells.vertices[k];
        let id = v.bend;
        let previous = if k == range.start {
            range.end - 1
        } else {
            k - 1
        };
        // The ends of the link the cone came in by were in the parent's view already.
        if id != NONE && id != root.corner && !entered(k) && !entered(previous) {
            let x = v.at;
            let g = root.g + dist(q, x);
            if g < s.best[id as usize]
                && visible(x)
                && let Some(turn) = round(cells, id, q, x)
            {
                bend(s, at, id, x, turn, g, goal);
            }
        }
        if v.across == NONE || v.link == n.link || (v.dead && !s.goal_cell[v.across as usize]) {
            continue;
        }
        let j = if k + 1 == range.end {
            range.start
        } else {
            k + 1
        };
        let (a, b) = (v.at, cells.vertices[j].at);
        let Some(cone) = clip(q, n.cone, n.wedge, a, b) else {
            continue;
        };
        let f = root.g + through(q, cone, a, b, goal);
        s.batch.push((
            f,
            Node {
                cell: v.across,
                link: v.link,
                parent: at,
                root: n.root,
                cone: Some(cone),
                wedge: false,
                entry: v.back(),
            },
        ));
    }
}

/// Marks [`Node::entry`] as a vertex.
const AT_VERTEX: u32 = 1 << 31;

/// The largest cell whose vertices [`expand_cone`] places one by one (past it, by
/// bisection).
const SMALL: usize = 6;

/// [`expand`] for a plain cone `(r, l)` that came in by edge `entry` of its cell (both
/// ends shared with the cell it came from), or, with [`AT_VERTEX`], from the root at
/// vertex `entry` of the cell (a bend's view): every vertex facing the cone is placed
/// against the two bounds once, and each edge's cut of the cone and the bend tests are
/// read off those places (the entry's ends lie within the bounds' closure by
/// construction). The same nodes as the general loop; in a cell of at most [`SMALL`]
/// vertices in the same order, in a larger one counter-clockwise from the entry, with
/// only the vertices in the cone and the edges that reach them visited.
#[allow(clippy::too_many_arguments)]
fn expand_cone(
    cells: &Cells,
    s: &mut Scratch,
    at: u32,
    (r, l): (Ray, Ray),
    entry: u32,
    goal: Point,
) {
    let n = s.nodes[at as usize];
    let root = s.roots[n.root as usize];
    let q = root.at;
    let range = cells.range(n.cell as usize);
    let vs = &cells.vertices[range];
    let m = vs.len();
    // From an edge: the vertices strictly between its right end and its left end
    // (counter-clockwise) face the cone. From a vertex (the root): all others do, and
    // its two edges are not crossed.
    let vertex = entry & AT_VERTEX != 0;
    let entry = (entry & !AT_VERTEX) as usize;
    let (left_end, right_end) = if vertex {
        (entry, entry)
    } else {
        (entry, (entry + 1) % m)
    };
    // A facing vertex right of the right bound is right of the left one too (the cone
    // spans less than 180 degrees and the cell lies before q in it): as the bisection's
    // `place` below, one test.
    let of = |v: &cells::Vertex| match turn(q, r, Ray::To(v.at)) {
        Orientation::Right => (Orientation::Right, Orientation::Right),
        pr => (pr, turn(q, l, Ray::To(v.at))),
    };
    let here = Here {
        cells,
        at,
        node: n,
        root,
        cone: (r, l),
        goal,
    };
    if m <= SMALL {
        let mut place = [(Orientation::Collinear, Orientation::Collinear); SMALL];
        for (i, v) in vs.iter().enumerate() {
            if i != left_end && i != right_end {
                place[i] = of(v);
            }
        }
        for i in 0..m {
            let j = if i + 1 == m { 0 } else { i + 1 };
            let ends = if vertex {
                (i == entry, false, false, i == entry || j == entry)
            } else {
                (
                    i == right_end || i == left_end,
                    i == right_end,
                    j == left_end,
                    false,
                )
            };
            here.visit(s, vs, i, j, place[i], place[j], ends);
        }
        return;
    }
    // Counter-clockwise from the entry's right end to its left end, the vertices seen
    // from q (outside the cell, beyond the entry) lie first right of the right bound,
    // then in the cone, then left of the left bound (the cell spans less than 180
    // degrees from q): find the run in the cone by bisection, and visit only it and the
    // edges that reach it, in that order.
    let index = |t: usize| {
        // right_end < m and t <= m.
        let i = right_end + t;
        if i >= m { i - m } else { i }
    };
    let right_of = |t: usize| turn(q, r, Ray::To(vs[index(t)].at)) == Orientation::Right;
    let left_of = |t: usize| turn(q, l, Ray::To(vs[index(t)].at)) == Orientation::Left;
    // The facing vertices: t in 1..last.
    let last = if vertex { m } else { m - 1 };
    let first = partition(1, last, right_of);
    let end = partition(1, last, |t| !left_of(t));
    let place = |t: usize| {
        if t == 0 || t == last {
            (Orientation::Collinear, Orientation::Collinear)
        } else if t < first {
            (Orientation::Right, Orientation::Right)
        } else if t >= end {
            (Orientation::Left, Orientation::Left)
        } else {
            of(&vs[index(t)])
        }
    };
    // Edges from t to t + 1 that can meet the cone; from a vertex, not its own two.
    let from = if vertex {
        first.max(2) - 1
    } else {
        first.max(1) - 1
    };
    let mut current = place(from);
    for t in from..=end.min(last - 1) {
        let next = place(t + 1);
        let ends = if vertex {
            (false, false, false, t + 1 == last)
        } else {
            (t == 0, t == 0, t + 1 == last, false)
        };
        here.visit(s, vs, index(t), index(t + 1), current, next, ends);
        current = next;
    }
}

/// What [`expand_cone`] expands: the node, its root and cone, and the goal.
struct Here<'c> {
    cells: &'c Cells,
    at: u32,
    node: Node,
    root: Root,
    cone: (Ray, Ray),
    goal: Point,
}

impl Here<'_> {
    /// Vertex `i` of the cell (a bend test) and its edge to vertex `j` (the cone's cut),
    /// given their places against the bounds; `ends`: whether `i` is an end of the
    /// entry (or the root), whether it is the entry's right end, whether `j` is its
    /// left end, whether the edge is one of the root's own (not crossed).
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn visit(
        &self,
        s: &mut Scratch,
        vs: &[cells::Vertex],
        i: usize,
        j: usize,
        place_i: (Orientation, Orientation),
        place_j: (Orientation, Orientation),
        (entry_end, right_end, left_end, own): (bool, bool, bool, bool),
    ) {
        let (q, (r, l), goal) = (self.root.at, self.cone, self.goal);
        let v = vs[i];
        let id = v.bend;
        let (pr, pl) = place_i;
        // In view first (its places are known), then g.
        if id != NONE
            && id != self.root.corner
            && !entry_end
            && pr != Orientation::Right
            && pl != Orientation::Left
        {
            let x = v.at;
            let g = self.root.g + dist(q, x);
            if g < s.best[id as usize]
                && let Some(turn) = round(self.cells, id, q, x)
            {
                bend(s, self.at, id, x, turn, g, goal);
            }
        }
        if own
            || v.link == self.node.link
            || v.across == NONE
            || (v.dead && !s.goal_cell[v.across as usize])
        {
            return;
        }
        let (a, b) = (v.at, vs[j].at);
        let keep_r = right_end || place_i.0 == Orientation::Right;
        let keep_l = left_end || place_j.1 == Orientation::Left;
        let open = match (keep_r, keep_l) {
            (true, true) => true,
            (true, false) => place_j.0 == Orientation::Left,
            (false, true) => place_i.1 == Orientation::Right,
            (false, false) => orient_filtered(q, a, b) == Orientation::Left,
        };
        if !open {
            return;
        }
        let cone = (
            if keep_r { r } else { Ray::To(a) },
            if keep_l { l } else { Ray::To(b) },
        );
        let f = self.root.g + through(q, cone, a, b, goal);
        s.batch.push((
            f,
            Node {
                cell: v.across,
                link: v.link,
                parent: self.at,
                root: self.node.root,
                cone: Some(cone),
                wedge: false,
                entry: v.back(),
            },
        ));
    }
}

/// The first `t` in `lo..hi` where `holds` fails (`hi` if none), for a `holds` that is
/// true on a prefix of `lo..hi`.
fn partition(mut lo: usize, mut hi: usize, holds: impl Fn(usize) -> bool) -> usize {
    while lo < hi {
        let mid = lo + (hi - lo) / 2;
        if holds(mid) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    lo
}

/// The view on past bend corner `id` (at `x`) for a ray from `q` that touches the
/// obstacle there: from the ray's extension round to the ring edge on the obstacle's
/// side; `None` when the ray runs head-on into the obstacle (no shortest path bends
/// there then).
fn round(cells: &Cells, id: u32, q: Point, x: Point) -> Option<(Ray, Ray)> {
    let (a, b) = cells.neighbours(id as usize);
    match (orient_filtered(q, x, a), orient_filtered(q, x, b)) {
        (Orientation::Right, Orientation::Left) | (Orientation::Left, Orientation::Right) => None,
        (Orientation::Right, _) | (Orientation::Collinear, Orientation::Right) => {
            Some((Ray::To(a), Ray::Away(q)))
        }
        _ => Some((Ray::Away(q), Ray::To(b))),
    }
}

/// A new root at bend corner `id` (at `x`), reached by `g` from node `at` along a ray
/// that touches the obstacle there, onto the open list; its views ([`views`]) are made
/// when it comes off it, if no shorter g reached the corner meanwhile.
fn bend(s: &mut Scratch, at: u32, id: u32, x: Point, turn: (Ray, Ray), g: f64, goal: Point) {
    let best = &mut s.best[id as usize];
    if best.is_infinite() {
        s.touched.push(id);
    }
    *best = g;
    s.roots.push(Root {
        at: x,
        corner: id,
        g,
        parent: at,
        turn,
    });
    s.open.push(Open::new(
        g + dist(x, goal),
        (Kind::Bend, to_u32(s.roots.len() - 1)),
    ));
}

/// The nodes of root `r` at a bend: the view on past the corner round the obstacle
/// (from the arriving ray's extension to the ring edge on the obstacle's side, the
/// paper's non-observable successors), in each cell round the corner, cut to the cell's
/// angle there; none if the root is stale.
fn views(cells: &Cells, s: &mut Scratch, r: u32) {
    let root = s.roots[r as usize];
    let id = root.corner as usize;
    if root.g > s.best[id] {
        return;
    }
    for view in cells.fan(id) {
        if view.dead && !s.goal_cell[view.cell as usize] {
            continue;
        }
        let (cone, wedge) = if view.flat {
            // A straight angle: the cell is the closed half-plane left of the corner's
            // next vertex, and the turn (under 180 degrees) meets it in a plain cone, cut
            // where it leaves; a degenerate cut keeps the tangent wedge.
            match half_plane(root.at, root.turn, view.right, view.left) {
                Cut::Cone(cone) => (cone, false),
                Cut::Wedge => (root.turn, true),
                Cut::Empty => continue,
            }
        } else {
            match clip(root.at, Some(root.turn), true, view.right, view.left) {
                Some(cone) => (cone, false),
                None => continue,
            }
        };
        s.nodes.push(Node {
            cell: view.cell,
            link: NONE,
            parent: root.parent,
            root: r,
            cone: Some(cone),
            wedge,
            entry: if wedge { NONE } else { view.vertex | AT_VERTEX },
        });
    }
}

/// What [`half_plane`] leaves of a cone.
enum Cut {
    /// A cone.
    Cone((Ray, Ray)),
    /// A single ray, or a cone that is not under 180 degrees: the tangent wedge is kept
    /// (corners along the ray are in view).
    Wedge,
    /// Nothing: the cone lies in the open half-plane on the other side, so no vertex of
    /// the cell but `x` is in it.
    Empty,
}

/// The part of cone `(r, l)` from `x` in the closed half-plane left of
/// the ray from `x` to `w`, whose boundary runs on through `x` to `u` (a straight angle
/// of a cell at `x`): each bound outside it replaced by the half-plane's boundary ray it
/// crosses, when the cone spans under 180 degrees. Exact.
fn half_plane(x: Point, (r, l): (Ray, Ray), w: Point, u: Point) -> Cut {
    if turn(x, r, l) != Orientation::Left {
        // No angle, or a straight one: the tangent wedge as it is.
        return Cut::Wedge;
    }
    let inside = |ray: Ray| turn(x, Ray::To(w), ray) != Orientation::Right;
    let (r_in, l_in) = (inside(r), inside(l));
    if !r_in && !l_in {
        return Cut::Empty;
    }
    let r = if r_in { r } else { Ray::To(w) };
    let l = if l_in { l } else { Ray::To(u) };
    if turn(x, r, l) == Orientation::Left {
        Cut::Cone((r, l))
    } else {
        Cut::Wedge
    }
}

/// The distance as the path's length adds it up (so ties break as there).
fn dist(a: Point, b: Point) -> f64 {
    nalgebra::distance(&a, &b)
}

/// The length from `q` to `t` through the interval of edge `a -> b` that the cone
/// `(r, l)` from `q` crosses, `t` mirrored across the edge's line when on `q`'s side
/// (the paper's heuristic; floating point, a lower bound up to rounding).
fn through(q: Point, (r, l): (Ray, Ray), a: Point, b: Point, t: Point) -> f64 {
    let e = b - a;
    let cross = |p: Point| e.x * (p.y - a.y) - e.y * (p.x - a.x);
    let (cq, ct) = (cross(q), cross(t));
    // q is left of a -> b; t on that side (or on the line) is mirrored to the other.
    let t = if ct >= 0.0 && cq > 0.0 {
        let n2 = e.x * e.x + e.y * e.y;
        let k = 2.0 * ct / n2;
        Point::new(t.x + k * e.y, t.y - k * e.x)
    } else {
        t
    };
    // Straight from q to t if the line crosses the interval, else round the end on
    // t's side (the length through a point of the interval is convex along it).
    let direction = |ray: Ray| match ray {
        Ray::To(p) => p - q,
        Ray::Away(p) => q - p,
    };
    let (dr, dl) = (direction(r), direction(l));
    let w = t - q;
    if dr.x * w.y - dr.y * w.x < 0.0 {
        let p = on_edge(q, r, a, b);
        dist(q, p) + dist(p, t)
    } else if dl.x * w.y - dl.y * w.x > 0.0 {
        let p = on_edge(q, l, a, b);
        dist(q, p) + dist(p, t)
    } else {
        dist(q, t)
    }
}

/// Where the ray `ray` from `q` meets the line of edge `a -> b`, clamped to the edge.
fn on_edge(q: Point, ray: Ray, a: Point, b: Point) -> Point {
    let d = match ray {
        Ray::To(p) if p == a || p == b => return p,
        Ray::To(p) => p - q,
        Ray::Away(p) => q - p,
    };
    let e = b - a;
    let den = d.x * e.y - d.y * e.x;
    if den == 0.0 {
        return a;
    }
    // q + t d = a + s e: s = cross(q - a, d) / cross(e, d)... solved for s.
    let w = q - a;
    let s = (w.x * d.y - w.y * d.x) / -den;
    let s = s.clamp(0.0, 1.0);
    Point::new(a.x + s * e.x, a.y + s * e.y)
}
