//! The MAKLINK decomposition of the free space into convex cells (Habib & Asama; the
//! construction of Tan et al. that the RCPSO paper uses).
//!
//! # The rule
//! Free links join an obstacle vertex to another obstacle vertex (of any obstacle, the same
//! one across a concave pocket included) or to a wall (the perpendicular foot), pass only
//! through free space (they may not touch an obstacle anywhere but at their own ends) and
//! never cross or overlap each other. Pinned links come first, as the map gives them.
//! Then, shortest first, a candidate is accepted only if it crosses no accepted link and
//! splits a free-space angle larger than 180° at one of its obstacle-vertex ends; the
//! construction ends when no obstacle vertex has such an angle. Every free cell is then
//! convex: its corners are obstacle vertices (free angles of at most 180°), points on
//! the walls (at most 180°) and corners of the bounds (90°), and it has no hole, since a
//! hole's boundary would have a corner of more than 180° as seen from the cell.
//!
//! Where that leaves a vertex with such an angle (a pinned link from a corner or from a
//! wall at an angle passing close by the vertex hides every vertex and perpendicular
//! foot in the directions that would split it), the candidates widen: a vertex may also
//! link to a *wall point*, a corner of the bounds or the wall end of an accepted link,
//! again shortest first (a [`LinkKind::Wall`] link, not perpendicular). With every corner
//! of every cell a candidate, some candidate always splits such an angle, so the
//! construction always completes; maps that complete without wall points (every map
//! without wall-ended pinned links that we know of) never use them.
//!
//! Ties in length are broken by vertex indices, so the result is deterministic.
//!
//! # Orientation
//! A pinned link keeps the orientation of the file. A generated link between two
//! vertices runs from the vertex of the obstacle listed first in the map (on one
//! obstacle, from the lower vertex index); a wall link runs from its vertex to the wall.
//!
//! # Speed
//! Candidates come lazily: each vertex that still needs a link streams its nearest
//! vertices from an R-tree (rstar), and a global queue merges the streams, so the global
//! order is shortest first while most vertices look at only a few neighbours. Segment
//! tests against obstacle edges and accepted links go through parry's BVH, with the
//! final decision by exact predicates.

mod build;
mod cells;
mod cone;
mod fan;
pub mod general;
mod index;
mod queue;

pub use self::general::maklink_space;
use crate::decomposition::CellsError;
pub use crate::decomposition::{Cell, Decomposition, Link, LinkEnd, LinkKind, Wall};
use crate::polygon::PolygonError;
use crate::space::RingId;
use crate::{Bounds, Map, PinnedLink, Polygon};

/// What is wrong with a pinned link.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum PinnedLinkProblem {
    /// An end (0 = `from`, 1 = `to`) is neither an obstacle vertex nor on a wall.
    #[error("its {} end is neither an obstacle vertex nor on a wall", if *end == 0 { "`from`" } else { "`to`" })]
    LooseEnd {
        /// 0 for `from`, 1 for `to`.
        end: usize,
    },
    /// It has zero length or runs along a wall.
    #[error("it has zero length or runs along a wall")]
    Degenerate,
    /// It cuts or touches this obstacle (index in the map's obstacles).
    #[error("it cuts obstacle {obstacle}")]
    CutsObstacle {
        /// The obstacle's index.
        obstacle: usize,
    },
    /// It crosses or overlaps an earlier pinned link.
    #[error("it crosses pinned link {other}")]
    Crosses {
        /// The other pinned link's index.
        other: usize,
    },
}

/// A pinned link that cannot be a free link.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("pinned link {index}: {problem}")]
pub struct PinnedLinkError {
    /// Index of the pinned link, in file order.
    pub index: usize,
    /// What is wrong with it.
    pub problem: PinnedLinkProblem,
}

/// Why a decomposition could not be built.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum MaklinkError {
    /// The map is not rectangular and has no free space given by rings (cells only),
    /// or has pinned links on a general free space: neither the rectangular
    /// construction nor [`maklink_space`] applies.
    #[error(
        "MAKLINK needs rectangular bounds with obstacles clear of the walls, or a free space given by its rings (without pinned links); this map has neither: use its own cells or a triangulation"
    )]
    NotRectangular,
    /// A pinned link is invalid.
    #[error(transparent)]
    Pinned(#[from] PinnedLinkError),
    /// Candidates ran out while an obstacle vertex still had a free angle above 180°
    /// (a bug: with wall points as candidates this cannot happen on valid input).
    #[error(
        "obstacle {obstacle}, vertex {vertex}: no free link can split its free angle above 180°"
    )]
    Unresolved {
        /// The obstacle's index.
        obstacle: usize,
        /// The vertex's index in it.
        vertex: usize,
    },
    /// A traced cell is not a valid polygon (a bug, or obstacles that break the
    /// preconditions of [`decompose`]).
    #[error("a free cell came out degenerate: {problem}")]
    DegenerateCell {
        /// What is wrong with its ring.
        problem: PolygonError,
    },
    /// [`maklink_space`]: candidates ran out while a corner of the free space still had
    /// a free angle above 180° (a bug, as [`MaklinkError::Unresolved`]).
    #[error(
        "component {component}, {ring}, vertex {}: no free link can split its free angle above 180°",
        vertex.map_or_else(|| "inserted at a contact".to_string(), |v| v.to_string())
    )]
    UnresolvedCorner {
        /// The component.
        component: usize,
        /// The ring.
        ring: RingId,
        /// The vertex's index in the ring (`None` for a point where another ring
        /// touches the ring's edge).
        vertex: Option<usize>,
    },
    /// [`maklink_space`]: the traced cells do not make a decomposition (a bug).
    #[error("the free cells do not make a decomposition: {0}")]
    Cells(#[from] CellsError),
    /// [`maklink_space`]: a link is not an edge two cells share, or two cells share
    /// an edge that is no link (a bug).
    #[error("link {link} is not an edge between two cells")]
    LinkNotShared {
        /// The link (or, for a shared edge that is no link, the edge's index among the
        /// shared edges).
        link: usize,
    },
}

/// Checks pinned links against the obstacles: each end is an obstacle vertex (exactly) or
/// on a wall, the link passes only through free space, and no two cross or overlap.
///
/// # Errors
/// The first invalid link, in file order, and what is wrong with it.
///
/// # Complexity
/// O(k log n) expected for k links among n obstacle vertices (BVH queries).
pub fn validate_pinned_links(
    bounds: &Bounds,
    obstacles: &[Polygon],
    pinned: &[PinnedLink],
) -> Result<(), PinnedLinkError> {
    build::FreeSpace::new(*bounds, obstacles).pin(pinned)
}

/// The MAKLINK decomposition of `map`'s free space: its free links and convex cells.
///
/// # Errors
/// [`MaklinkError::Pinned`] if a pinned link is invalid (a [`Map`] from the map loader
/// has had its pinned links checked already); [`MaklinkError::NotRectangular`] for a
/// map that is not rectangular and has no free space of its own, or has pinned links.
///
/// A map that is not rectangular ([`Map::is_rectangular`]) is decomposed by
/// [`maklink_space`] on its free space; a rectangular one by the rectangular
/// construction of this module, as before (the paper's 25 links).
///
/// # Complexity
/// About O(n log n) for n obstacle vertices on maps where each vertex finds a valid
/// link among its nearest neighbours; O(n²) segment tests in the worst case.
pub fn maklink(map: &Map) -> Result<Decomposition, MaklinkError> {
    if !map.is_rectangular() {
        return match map.free_space() {
            Some(space) if map.pinned_links().is_empty() => maklink_space(&space),
            _ => Err(MaklinkError::NotRectangular),
        };
    }
    let obstacles: Vec<Polygon> = map.obstacles().iter().map(|o| o.polygon.clone()).collect();
    decompose(&map.bounds(), &obstacles, map.pinned_links())
}

/// [`maklink`] on bare parts: bounds, obstacles (simple, counter-clockwise, disjoint,
/// strictly inside the bounds) and pinned links.
///
/// # Errors
/// As [`maklink`].
pub fn decompose(
    bounds: &Bounds,
    obstacles: &[Polygon],
    pinned: &[PinnedLink],
) -> Result<Decomposition, MaklinkError> {
    let mut space = build::FreeSpace::new(*bounds, obstacles);
    space.pin(pinned)?;
    let unresolved = space.complete();
    if let Some(&g) = unresolved.first() {
        let (obstacle, vertex) = locate_vertex(obstacles, g);
        return Err(MaklinkError::Unresolved { obstacle, vertex });
    }
    let links = space.links;
    let cells = cells::trace_cells(bounds, obstacles, &links)
        .map_err(|problem| MaklinkError::DegenerateCell { problem })?;
    Ok(Decomposition {
        bounds: *bounds,
        obstacles: obstacles.to_vec(),
        boundary: Vec::new(),
        links,
        cells,
    })
}

fn locate_vertex(obstacles: &[Polygon], mut g: usize) -> (usize, usize) {
    for (o, poly) in obstacles.iter().enumerate() {
        if g < poly.len() {
            return (o, g);
        }
        g -= poly.len();
    }
    (obstacles.len(), g)
}
