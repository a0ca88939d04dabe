//! Maps: start, goal, bounds, robot radius, obstacles and pinned links.
//!
//! A [`Map`] is always valid: obstacles are simple counter-clockwise polygons, grown by
//! the robot radius, pairwise disjoint (overlapping ones merged) and strictly inside the
//! bounds; start and goal lie in free space; pinned links are valid free links.

use serde::{Deserialize, Serialize};

use crate::{Bounds, Point, Polygon};

/// A validated map, as the planner sees it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Map {
    /// The map's name, if the file gives one.
    pub name: Option<String>,
    /// Where the robot starts.
    pub start: Point,
    /// Where the robot must go.
    pub goal: Point,
    /// The workspace: walls all round.
    pub bounds: Bounds,
    /// The robot's radius, by which the obstacles have been grown.
    pub robot_radius: f64,
    /// The obstacles, grown and merged.
    pub obstacles: Vec<Obstacle>,
    /// Free links the decomposition must contain, in file order.
    pub pinned_links: Vec<PinnedLink>,
}

/// An obstacle of a [`Map`]: grown, merged with whatever it touched.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Obstacle {
    /// Its boundary, counter-clockwise.
    pub polygon: Polygon,
    /// Indices (in file order) of the obstacles of the file that make up this one;
    /// sorted, at least one. Obstacles of a map are ordered by their first source.
    pub sources: Vec<usize>,
}

/// A free link given in the map file, oriented `from -> to` (p = 0 at `from`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PinnedLink {
    /// Where p = 0.
    pub from: Point,
    /// Where p = 1.
    pub to: Point,
}
