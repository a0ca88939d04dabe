//! Visibility through the convex cells: from a node (start, goal or a convex obstacle
//! vertex), view cones are pushed out across the links of the [`Mesh`] (the
//! triangular-expansion idea of Bungiu et al., on convex cells). Cone bounds are always
//! rays through input points, so every visibility decision is an exact orientation test.

use rcpso_geometry::Point;
use rcpso_geometry::predicates::{Orientation, orient};

use crate::error::{DecompositionError, PlanError};
use crate::mesh::Mesh;

/// A node of the reduced visibility graph.
///
/// The derived order (every vertex by id, then start, then goal) is the order A* breaks
/// ties in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) enum Node {
    /// An obstacle vertex, by flat id (see [`Mesh::corners`]).
    Vertex(usize),
    /// The start point.
    Start,
    /// The goal point.
    Goal,
}

/// A ray from the viewpoint `q`: towards a point, or away from it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Ray {
    /// Towards the point.
    To(Point),
    /// Away from the point.
    Away(Point),
}

/// The turn from ray `a` to ray `b` seen from `q`, as `orient(q, a, b)` would give for
/// points on them (exact: an `Away` ray just flips the sign).
pub(crate) fn turn(q: Point, a: Ray, b: Ray) -> Orientation {
    let (pa, fa) = match a {
        Ray::To(p) => (p, false),
        Ray::Away(p) => (p, true),
    };
    let (pb, fb) = match b {
        Ray::To(p) => (p, false),
        Ray::Away(p) => (p, true),
    };
    let o = orient_filtered(q, pa, pb);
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

/// [`orient`], with its first stage inline: the determinant in floating point, taken
/// when it is farther from zero than its error bound (Shewchuk's `ccwerrboundA`, the
/// bound `orient`'s own first stage uses), else `orient` itself. The same answer as
/// `orient` for every input, without a call in the common case.
#[inline]
pub(crate) fn orient_filtered(a: Point, b: Point, c: Point) -> Orientation {
    const BOUND: f64 = (3.0 + 16.0 * f64::EPSILON / 2.0) * (f64::EPSILON / 2.0);
    let left = (a.x - c.x) * (b.y - c.y);
    let right = (a.y - c.y) * (b.x - c.x);
    let det = left - right;
    let sum = left.abs() + right.abs();
    if det > BOUND * sum {
        Orientation::Left
    } else if -det > BOUND * sum {
        Orientation::Right
    } else {
        orient(a, b, c)
    }
}

/// Whether ray `x` lies in the closed cone from `r` counter-clockwise to `l` (an angle
/// strictly between 0 and 180 degrees). Exact for any `x`.
pub(crate) fn member(q: Point, r: Ray, l: Ray, x: Ray) -> bool {
    turn(q, r, x) != Orientation::Right && turn(q, x, l) != Orientation::Right
}

/// Whether `x` lies in the closed cone `(r, l)` from `q` (right bound, left bound).
/// Exact.
pub(crate) fn in_cone(q: Point, (r, l): (Ray, Ray), x: Point) -> bool {
    turn(q, r, Ray::To(x)) != Orientation::Right && turn(q, l, Ray::To(x)) != Orientation::Left
}

/// The part of the view from `q` through `cone` (`None`: everything; `wedge`: bounds
/// that may be far from the edge, a tangent wedge at a root vertex) that crosses the
/// cell edge `a -> b` (counter-clockwise round its cell, so `q` sees it from inside when
/// `b` is left of `a`): its right and left bounds, or `None` when that part is empty or
/// a single ray. Exact.
pub(crate) fn clip(
    q: Point,
    cone: Option<(Ray, Ray)>,
    wedge: bool,
    a: Point,
    b: Point,
) -> Option<(Ray, Ray)> {
    let (a, b) = (Ray::To(a), Ray::To(b));
    let (r, l) = match cone {
        None => (a, b),
        Some(cone) if wedge => {
            // Bounds and edge may be far apart: intersect two cones exactly.
            if turn(q, a, b) != Orientation::Left {
                return None;
            }
            return meet(q, cone, (a, b));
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
    (turn(q, r, l) == Orientation::Left).then_some((r, l))
}

/// The meet of cones `(r, l)` and `(a, b)` from `q`, both under 180 degrees (`a` to `b`
/// a left turn): its bounds, or `None` when it is empty or a single ray. Exact.
pub(crate) fn meet(q: Point, (r, l): (Ray, Ray), (a, b): (Ray, Ray)) -> Option<(Ray, Ray)> {
    let nr = if member(q, a, b, r) {
        r
    } else if member(q, r, l, a) {
        a
    } else {
        return None;
    };
    let nl = if member(q, a, b, l) {
        l
    } else if member(q, r, l, b) {
        b
    } else {
        return None;
    };
    (turn(q, nr, nl) == Orientation::Left).then_some((nr, nl))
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

/// The nodes of the reduced visibility graph in a mesh: the obstacle vertices, and
/// start and goal with the cells that hold them.
pub(crate) struct Nodes<'m, 'd> {
    /// The mesh.
    pub mesh: &'m Mesh<'d>,
    start: Point,
    start_cells: Vec<usize>,
    goal: Point,
    goal_cells: Vec<usize>,
    goal_cell: Vec<bool>,
}

impl<'m, 'd> Nodes<'m, 'd> {
    /// Locates `start` and `goal` in the cells.
    ///
    /// # Errors
    /// [`PlanError::StartNotFree`] / [`PlanError::GoalNotFree`] for a point in no cell.
    ///
    /// # Complexity
    /// O(total cell vertices).
    pub(crate) fn new(mesh: &'m Mesh<'d>, start: Point, goal: Point) -> Result<Self, PlanError> {
        let start_cells = mesh.cells_containing(start);
        if start_cells.is_empty() {
            return Err(PlanError::StartNotFree(start));
        }
        let goal_cells = mesh.cells_containing(goal);
        if goal_cells.is_empty() {
            return Err(PlanError::GoalNotFree(goal));
        }
        let mut goal_cell = vec![false; mesh.dec.cells.len()];
        for &c in &goal_cells {
            goal_cell[c] = true;
        }
        Ok(Nodes {
            mesh,
            start,
            start_cells,
            goal,
            goal_cells,
            goal_cell,
        })
    }

    /// How many nodes there are: the obstacle vertices, start and goal.
    pub(crate) fn len(&self) -> usize {
        self.mesh.corners.len() + 2
    }

    /// A dense index of `node` below [`Nodes::len`]: the vertex id, then start, then goal.
    pub(crate) fn index(&self, node: Node) -> usize {
        let n = self.mesh.corners.len();
        match node {
            Node::Vertex(id) => id,
            Node::Start => n,
            Node::Goal => n + 1,
        }
    }

    /// Where `node` is.
    pub(crate) fn position(&self, node: Node) -> Point {
        match node {
            Node::Vertex(id) => self.mesh.vertex(id),
            Node::Start => self.start,
            Node::Goal => self.goal,
        }
    }
}

/// View-cone expansion through the cells, with reusable buffers.
pub(crate) struct Expander {
    frames: Vec<Frame>,
    stack: Vec<usize>,
    cap: usize,
    /// The work done so far: units counted before (`work` of [`Expander::new`]) plus,
    /// for every cone looked at by every expansion, its cell's vertices.
    work: u64,
    /// The most work allowed in all.
    budget: u64,
}

impl Expander {
    /// Buffers for expansions in `mesh`, with a budget of cones per expansion that only
    /// a broken mesh exhausts, and a budget of `budget` units in all, `work` of them
    /// done already (a unit per vertex of each cell a cone looks into).
    pub(crate) fn new(mesh: &Mesh<'_>, work: u64, budget: u64) -> Self {
        let edges: usize = mesh.across.iter().map(Vec::len).sum();
        Expander {
            frames: Vec::new(),
            stack: Vec::new(),
            cap: edges.saturating_mul(edges).clamp(1 << 16, 1 << 22),
            work,
            budget,
        }
    }

    /// Pushes view cones out from `from`, calling `seen` for every obstacle vertex and
    /// for the goal in view, with the frame that saw it (a node may be reported more
    /// than once; from a vertex, only what lies in its tangent wedges, the two wedges
    /// between each edge and the other edge's extension; from start or goal, everything
    /// in view). With `target`, only cones whose closure holds the direction to
    /// `target` are followed. `seen` returns `true` to stop.
    ///
    /// # Errors
    /// [`DecompositionError::RunawayExpansion`] when the cones of one expansion do not
    /// stop (the cells are not convex or overlap); [`PlanError::SearchBudget`] when the
    /// work in all goes over the budget.
    ///
    /// # Complexity
    /// Proportional to the cones pushed times their cells' sizes: about the size of the
    /// visibility region of `from` in practice, O(n²) cones in the worst case for n
    /// obstacle vertices, as for triangular expansion.
    pub(crate) fn expand(
        &mut self,
        nodes: &Nodes<'_, '_>,
        from: Node,
        target: Option<Point>,
        mut seen: impl FnMut(Node, usize) -> bool,
    ) -> Result<(), PlanError> {
        let mesh = nodes.mesh;
        self.frames.clear();
        self.stack.clear();
        let q = nodes.position(from);
        match from {
            Node::Start | Node::Goal => {
                // A free point: the whole of every cell holding it.
                let cells = if from == Node::Start {
                    &nodes.start_cells
                } else {
                    &nodes.goal_cells
                };
                for &c in cells.iter().rev() {
                    self.frames.push(Frame {
                        cell: c,
                        entry: NONE,
                        cone: None,
                        wedge: false,
                        parent: NONE,
                    });
                }
            }
            Node::Vertex(id) => {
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
            }
        }
        self.stack.extend((0..self.frames.len()).rev());
        let in_cone = |cone: (Ray, Ray), x: Point| in_cone(q, cone, x);
        while let Some(f) = self.stack.pop() {
            let frame = self.frames[f];
            let cell = frame.cell;
            let vs = mesh.dec.cells[cell].polygon.vertices();
            let m = vs.len();
            self.work += m as u64;
            if self.work > self.budget {
                return Err(PlanError::SearchBudget {
                    work: self.work,
                    budget: self.budget,
                });
            }
            for (j, &x) in vs.iter().enumerate() {
                if let Some(id) = mesh.vertex_id[cell][j] {
                    let visible = match frame.cone {
                        None => x != q,
                        Some(cone) => in_cone(cone, x),
                    };
                    if visible && seen(Node::Vertex(id), f) {
                        return Ok(());
                    }
                }
            }
            if nodes.goal_cell[cell] {
                let visible = match frame.cone {
                    None => true,
                    Some(cone) => in_cone(cone, nodes.goal),
                };
                if visible && seen(Node::Goal, f) {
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
                let Some((r, l)) = clip(q, frame.cone, frame.wedge, vs[j], vs[(j + 1) % m]) else {
                    continue;
                };
                if let Some(t) = target
                    && !in_cone((r, l), t)
                {
                    continue;
                }
                if self.frames.len() >= self.cap {
                    return Err(DecompositionError::RunawayExpansion {
                        from: q,
                        cones: self.frames.len(),
                    }
                    .into());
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
    pub(crate) fn chain(&self, mut f: usize) -> (usize, Vec<usize>, usize) {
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
