//! Convex cells of a [`FreeSpace`]: a constrained Delaunay triangulation of every
//! component (the `spade` crate, exact predicates) with all ring edges as constraints,
//! its triangles inside free space merged into convex cells (Hertel–Mehlhorn).
//!
//! The cells are *conforming*: two cells share nothing, one vertex, or one whole edge
//! with the same two endpoints. Every cell edge is an edge of the triangulation, and
//! the triangulation is conforming, so a merge (removing a diagonal) never leaves a
//! vertex in the middle of a neighbour's edge. A merge is allowed when both ends of
//! the diagonal stay convex or become straight; a straight vertex stays in its cell,
//! since the neighbour across has a vertex there (dropping it would make a
//! T-junction). Cell vertices are ring vertices only: the triangulation adds none.
//! Where two components touch, a vertex of one lying on an edge of the other is a
//! vertex of the other's cells too (straight there).

use std::collections::{BTreeMap, HashMap};

use spade::handles::FixedVertexHandle;
use spade::{ConstrainedDelaunayTriangulation, InsertionError, Point2, Triangulation};

use rstar::RTree;

use crate::map::ring::{Boxed, polygon_box};
use crate::polygon::PolygonError;
use crate::predicates::{Orientation, on_segment, orient};
use crate::space::{FreeSpace, RingId};
use crate::{Point, Polygon};

/// Why the cells could not be made (not expected for a valid [`FreeSpace`]).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum CdtError {
    /// The triangulation refused a vertex's coordinates.
    #[error("the triangulation refused vertex ({}, {}) of component {component}: {problem}", at.x, at.y)]
    Vertex {
        /// The component.
        component: usize,
        /// The vertex.
        at: Point,
        /// What the triangulation said.
        problem: String,
    },
    /// A ring edge could not be made a constraint: it crosses another one.
    #[error("edge {edge} of {ring} of component {component} crosses another ring edge")]
    Constraint {
        /// The component.
        component: usize,
        /// The ring.
        ring: RingId,
        /// The edge (from vertex `edge` to the next).
        edge: usize,
    },
    /// A merged cell is not a valid polygon.
    #[error("a cell of component {component} with {vertices} vertices is invalid: {problem}")]
    Cell {
        /// The component.
        component: usize,
        /// Its number of vertices.
        vertices: usize,
        /// What is wrong with it.
        problem: PolygonError,
    },
}

fn vertex_error(component: usize, at: Point, e: InsertionError) -> CdtError {
    CdtError::Vertex {
        component,
        at,
        problem: format!("{e:?}"),
    }
}

/// The convex cells of `space`, component by component, each component's cells
/// sorted by their vertex lists (lowest, then leftmost vertex first in every cell).
/// Every cell is a convex counter-clockwise polygon (straight vertices possible where
/// a neighbour has a vertex); the cells tile the free space without overlap and
/// conform.
///
/// # Errors
/// A [`CdtError`] when the triangulation refuses the rings (not for a valid
/// [`FreeSpace`], whose rings meet only at points).
///
/// # Complexity
/// O(n log n) expected for n ring vertices: the triangulation (incremental insertion
/// and constraint edges, each of which flips the edges it crosses; O(n²) in the worst
/// case), then O(n) for classifying the triangles by a flood fill and O(n log n) for
/// sorting the diagonals and the cells; each merge is O(1).
pub fn convex_cells(space: &FreeSpace) -> Result<Vec<Polygon>, CdtError> {
    let components = space.components();
    // Components may touch: a vertex of one on an edge of another. That point goes
    // into the other's triangulation too (splitting its edge), or its cells would
    // meet the first one's in a T-junction.
    let boxes: Vec<Boxed> = components
        .iter()
        .enumerate()
        .map(|(id, c)| Boxed {
            env: polygon_box(c.outer()),
            id,
        })
        .collect();
    let tree = RTree::bulk_load(boxes.clone());
    let mut out = Vec::new();
    for (ci, c) in components.iter().enumerate() {
        let mut extra: Vec<Point> = Vec::new();
        for other in tree.locate_in_envelope_intersecting(&boxes[ci].env) {
            if other.id == ci {
                continue;
            }
            for (_, ring) in components[other.id].rings() {
                for &v in ring.vertices() {
                    let on_edge = c.rings().any(|(_, r)| {
                        r.edges()
                            .any(|(a, b)| v != a && v != b && on_segment(a, b, v))
                    });
                    if on_edge {
                        extra.push(v);
                    }
                }
            }
        }
        out.extend(component_cells(ci, c.rings(), &extra)?);
    }
    Ok(out)
}

type Cdt = ConstrainedDelaunayTriangulation<Point2<f64>>;

/// The cells of one component, from its rings.
fn component_cells<'a>(
    ci: usize,
    rings: impl Iterator<Item = (RingId, &'a Polygon)>,
    extra: &[Point],
) -> Result<Vec<Polygon>, CdtError> {
    let rings: Vec<(RingId, &Polygon)> = rings.collect();
    let mut cdt = Cdt::new();
    let mut handles: Vec<Vec<FixedVertexHandle>> = Vec::with_capacity(rings.len());
    for (_, ring) in &rings {
        let mut hs = Vec::with_capacity(ring.len());
        for &p in ring.vertices() {
            let h = cdt
                .insert(Point2::new(p.x, p.y))
                .map_err(|e| vertex_error(ci, p, e))?;
            hs.push(h);
        }
        handles.push(hs);
    }
    for &p in extra {
        cdt.insert(Point2::new(p.x, p.y))
            .map_err(|e| vertex_error(ci, p, e))?;
    }
    for ((id, _), hs) in rings.iter().zip(&handles) {
        let n = hs.len();
        for i in 0..n {
            if cdt.try_add_constraint(hs[i], hs[(i + 1) % n]).is_empty() {
                return Err(CdtError::Constraint {
                    component: ci,
                    ring: *id,
                    edge: i,
                });
            }
        }
    }
    let positions: Vec<Point> = cdt
        .vertices()
        .map(|v| Point::new(v.position().x, v.position().y))
        .collect();
    // Triangles (counter-clockwise vertex indices) and the constraint edges.
    let triangles: Vec<[usize; 3]> = cdt
        .inner_faces()
        .map(|f| f.vertices().map(|v| v.fix().index()))
        .collect();
    let mut constraint: std::collections::HashSet<(usize, usize)> = Default::default();
    for e in cdt.undirected_edges() {
        if e.is_constraint_edge() {
            let [a, b] = e.vertices().map(|v| v.fix().index());
            constraint.insert((a, b));
            constraint.insert((b, a));
        }
    }
    let inside = classify(&triangles, &constraint);
    merge_cells(ci, &positions, &triangles, &inside, &constraint)
}

/// Which triangles lie inside free space: the parity of the constraint edges crossed
/// on the way from outside the triangulation (a flood fill over triangle neighbours).
fn classify(
    triangles: &[[usize; 3]],
    constraint: &std::collections::HashSet<(usize, usize)>,
) -> Vec<bool> {
    let mut of_edge: HashMap<(usize, usize), usize> = HashMap::with_capacity(3 * triangles.len());
    for (t, tri) in triangles.iter().enumerate() {
        for k in 0..3 {
            of_edge.insert((tri[k], tri[(k + 1) % 3]), t);
        }
    }
    let mut label: Vec<Option<bool>> = vec![None; triangles.len()];
    let mut stack: Vec<usize> = Vec::new();
    // Seeds: triangles on the hull, outside unless the hull edge is a constraint.
    for (t, tri) in triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            if !of_edge.contains_key(&(b, a)) && label[t].is_none() {
                label[t] = Some(constraint.contains(&(a, b)));
                stack.push(t);
            }
        }
    }
    while let Some(t) = stack.pop() {
        let here = label[t].unwrap_or(false);
        let tri = triangles[t];
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            if let Some(&u) = of_edge.get(&(b, a))
                && label[u].is_none()
            {
                label[u] = Some(here ^ constraint.contains(&(a, b)));
                stack.push(u);
            }
        }
    }
    label.into_iter().map(|l| l.unwrap_or(false)).collect()
}

/// Hertel–Mehlhorn: the inside triangles as cells (directed boundary edges with their
/// successors and predecessors), diagonals removed longest first when both ends stay
/// convex.
fn merge_cells(
    ci: usize,
    pos: &[Point],
    triangles: &[[usize; 3]],
    inside: &[bool],
    constraint: &std::collections::HashSet<(usize, usize)>,
) -> Result<Vec<Polygon>, CdtError> {
    // succ[(u, v)] = w: in its cell the edge (u, v) is followed by (v, w); pred likewise.
    let mut succ: BTreeMap<(usize, usize), usize> = BTreeMap::new();
    let mut pred: HashMap<(usize, usize), usize> = HashMap::new();
    for (tri, _) in triangles.iter().zip(inside).filter(|(_, i)| **i) {
        for k in 0..3 {
            let (a, b, c) = (tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]);
            succ.insert((a, b), c);
            pred.insert((b, c), a);
        }
    }
    let mut diagonals: Vec<(usize, usize)> = succ
        .keys()
        .copied()
        .filter(|&(a, b)| a < b && !constraint.contains(&(a, b)) && succ.contains_key(&(b, a)))
        .collect();
    let len2 = |(a, b): (usize, usize)| (pos[b] - pos[a]).norm_squared();
    diagonals.sort_by(|&x, &y| len2(y).total_cmp(&len2(x)).then(x.cmp(&y)));
    for (a, b) in diagonals {
        let (Some(&n1), Some(&p1), Some(&n2), Some(&p2)) = (
            succ.get(&(a, b)),
            pred.get(&(a, b)),
            succ.get(&(b, a)),
            pred.get(&(b, a)),
        ) else {
            continue;
        };
        // Merged: … p1, a, n2 … and … p2, b, n1 ….
        if orient(pos[p1], pos[a], pos[n2]) == Orientation::Right
            || orient(pos[p2], pos[b], pos[n1]) == Orientation::Right
        {
            continue;
        }
        succ.remove(&(a, b));
        succ.remove(&(b, a));
        pred.remove(&(a, b));
        pred.remove(&(b, a));
        succ.insert((p1, a), n2);
        pred.insert((a, n2), p1);
        succ.insert((p2, b), n1);
        pred.insert((b, n1), p2);
    }
    // Walk the cells.
    let mut seen: std::collections::HashSet<(usize, usize)> = Default::default();
    let mut cells = Vec::new();
    for (&start, _) in succ.iter() {
        if seen.contains(&start) {
            continue;
        }
        let mut ring = Vec::new();
        let mut e = start;
        loop {
            seen.insert(e);
            ring.push(pos[e.0]);
            let Some(&w) = succ.get(&e) else { break };
            e = (e.1, w);
            if e == start || ring.len() > succ.len() {
                break;
            }
        }
        let start = (0..ring.len())
            .min_by(|&i, &j| {
                ring[i]
                    .y
                    .total_cmp(&ring[j].y)
                    .then(ring[i].x.total_cmp(&ring[j].x))
            })
            .unwrap_or(0);
        ring.rotate_left(start);
        let n = ring.len();
        cells.push(Polygon::new(ring).map_err(|problem| CdtError::Cell {
            component: ci,
            vertices: n,
            problem,
        })?);
    }
    cells.sort_by(|a, b| {
        let key = |p: &Polygon| {
            p.vertices()
                .iter()
                .flat_map(|v| [v.y, v.x])
                .collect::<Vec<f64>>()
        };
        let (ka, kb) = (key(a), key(b));
        ka.iter()
            .zip(&kb)
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(ka.len().cmp(&kb.len()))
    });
    Ok(cells)
}

#[cfg(test)]
mod tests;
