//! The MAKLINK decomposition of the free space into convex cells (Habib & Asama; the
//! construction of Tan et al. that the RCPSO paper uses).

use serde::{Deserialize, Serialize};

use crate::{Bounds, Point, Polygon};

/// What a free link was made from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LinkKind {
    /// Joins two obstacle vertices.
    Obstacle,
    /// Joins an obstacle vertex to a wall, perpendicular to it.
    Wall,
    /// Given in the map file.
    Pinned,
}

/// One of the four walls of the bounds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Wall {
    /// `x = min.x`.
    Left,
    /// `x = max.x`.
    Right,
    /// `y = min.y`.
    Bottom,
    /// `y = max.y`.
    Top,
}

/// What a free link ends at.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum LinkEnd {
    /// Vertex `vertex` of obstacle `obstacle` (indices into the map's obstacles and
    /// that obstacle's counter-clockwise vertices).
    Vertex {
        /// Index of the obstacle in the map.
        obstacle: usize,
        /// Index of the vertex in the obstacle's polygon.
        vertex: usize,
    },
    /// A point on a wall.
    Wall(Wall),
}

/// A free link: a segment through free space between two obstacle vertices or an
/// obstacle vertex and a wall. Its orientation is `from -> to`: the path point at
/// parameter p is `from + (to - from) * p`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Link {
    /// Where p = 0.
    pub from: Point,
    /// Where p = 1.
    pub to: Point,
    /// How the link came to be.
    pub kind: LinkKind,
    /// What `from` and `to` are, in that order.
    pub ends: [LinkEnd; 2],
}

impl Link {
    /// The midpoint, the link's node in the network graph.
    pub fn midpoint(&self) -> Point {
        nalgebra::center(&self.from, &self.to)
    }

    /// The length.
    pub fn length(&self) -> f64 {
        nalgebra::distance(&self.from, &self.to)
    }

    /// The point at parameter `p` (0 at `from`, 1 at `to`).
    pub fn at(&self, p: f64) -> Point {
        self.from + (self.to - self.from) * p
    }
}

/// A convex free cell: a face of the subdivision of the bounds by obstacle edges,
/// walls and free links.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cell {
    /// The cell's boundary, counter-clockwise.
    pub polygon: Polygon,
    /// The free links on the cell's boundary (indices into [`Decomposition::links`]),
    /// in counter-clockwise order.
    pub links: Vec<usize>,
}

/// The MAKLINK decomposition of a map's free space.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Decomposition {
    /// The workspace.
    pub bounds: Bounds,
    /// The obstacles, as grown and merged (the map's).
    pub obstacles: Vec<Polygon>,
    /// The free links: pinned ones first, in file order, then the generated ones,
    /// shortest first.
    pub links: Vec<Link>,
    /// The free cells.
    pub cells: Vec<Cell>,
}
