//! Maps: start, goal, bounds, robot radius, obstacles and pinned links.
//!
//! A [`Map`] is always valid: obstacles are simple counter-clockwise polygons, grown by
//! the robot radius, pairwise disjoint (overlapping ones merged) and strictly inside the
//! bounds; start and goal lie in free space; pinned links are valid free links.
//!
//! # The file format
//! ```toml
//! name = "paper"                  # optional
//! start = [15.0, 335.0]
//! goal = [315.0, 35.0]
//! robot_radius = 0.0              # optional, default 0: obstacles are grown by it
//!
//! [bounds]
//! min = [0.0, 0.0]
//! max = [360.0, 360.0]
//!
//! [[obstacle]]                    # any number; either winding; integers accepted
//! vertices = [[40, 288], [40, 151], [66, 151], [66, 288]]
//!
//! [[pinned_link]]                 # optional: free links the decomposition must contain
//! from = [40, 288]
//! to = [238, 311]
//! ```
//! Unknown keys are refused (a misspelt `[[obstacles]]` would otherwise silently mean
//! no obstacles). Obstacle and vertex indices in messages count from 0 in file order;
//! lines count from 1.
//!
//! # What the loader does, in order
//! 1. Parse; refuse syntax errors and missing, ill-typed or unknown fields
//!    ([`MapErrorKind::Syntax`], [`MapErrorKind::Schema`]).
//! 2. Refuse NaN, infinite and huge (|x| > [`MAX_COORDINATE`]) numbers, empty or
//!    inverted bounds and a negative radius.
//! 3. Per obstacle: drop repeated and collinear consecutive vertices (a [`Note`]);
//!    refuse fewer than 3 distinct non-collinear vertices and a self-intersecting
//!    boundary (an R-tree of edge boxes and exact predicates: near-linear time); refuse
//!    a vertex on or outside the walls.
//! 4. Grow every obstacle by `robot_radius` ([`crate::grow`]); refuse a grown obstacle
//!    that reaches a wall: **touching a wall is refused too**, because the free space
//!    must stay connected around every obstacle for the MAKLINK construction.
//! 5. Merge obstacles that overlap or touch (candidates from an R-tree of bounding
//!    boxes, decided by exact segment tests); only the groups that meet go through the
//!    polygon boolean library (`i_overlay`), so other obstacles keep their input
//!    coordinates exactly. Where the union of a group would come out pinched (two
//!    obstacles meeting at a point) or, through the library's fixed-point grid, in
//!    separate pieces, a tiny square (256 grid steps, about 10⁻⁶ of the group's size)
//!    is laid over each such point first, so that the result is one simple polygon.
//!    Holes of a union (free space enclosed by merged obstacles) are filled, with a
//!    note.
//! 6. Refuse a start or goal outside the bounds, inside or on an obstacle, or inside a
//!    filled hole.
//! 7. Check the pinned links ([`crate::maklink::validate_pinned_links`]) against the
//!    final obstacles: with `robot_radius > 0` their ends must be vertices of the
//!    *grown* obstacles (or on a wall).

mod merge;
pub(crate) mod overlay;
mod parse;
pub(crate) mod ring;
mod validate;

use std::fmt;

use serde::{Deserialize, Serialize};

use crate::grow::GrowOptions;
use crate::maklink::PinnedLinkProblem;
use crate::{Bounds, Point, Polygon};

/// The largest coordinate magnitude (and radius) a map may use: larger numbers are
/// refused, which keeps every computation well inside `f64` and the polygon boolean
/// library's range.
pub const MAX_COORDINATE: f64 = 1e12;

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

/// A map as written, before validation: what a map file says, or what a program builds
/// (see [`Map::from_spec`]). Obstacles are vertex lists in either winding.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MapSpec {
    /// The map's name.
    pub name: Option<String>,
    /// Where the robot starts.
    pub start: Point,
    /// Where the robot must go.
    pub goal: Point,
    /// The robot's radius (0 when the obstacles are already grown).
    pub robot_radius: f64,
    /// The workspace.
    pub bounds: Bounds,
    /// The obstacles' vertices, in file order.
    pub obstacles: Vec<Vec<Point>>,
    /// The pinned links, in file order.
    pub pinned_links: Vec<PinnedLink>,
}

impl MapSpec {
    /// Parses a map file without validating its geometry (only its TOML shape and
    /// types). `source` names the file in errors.
    ///
    /// # Errors
    /// [`MapErrorKind::Syntax`] and [`MapErrorKind::Schema`].
    pub fn from_toml_str(text: &str, source: &str) -> Result<MapSpec, MapError> {
        parse::parse(text, source).map(|(spec, _)| spec)
    }

    /// The map file text of this spec, in the format above (keys in the documented
    /// order, one obstacle per `[[obstacle]]` table). Numbers are written so that
    /// parsing them gives the same `f64` back.
    ///
    /// # Errors
    /// If the TOML serializer refuses the value (it does not for finite numbers).
    pub fn to_toml(&self) -> Result<String, toml::ser::Error> {
        parse::to_toml(self)
    }
}

/// Options of the map loader.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MapOptions {
    /// How obstacles are grown by the robot radius.
    pub grow: GrowOptions,
}

/// A validated map with the repairs made on the way.
#[derive(Clone, Debug, PartialEq)]
pub struct LoadedMap {
    /// The map.
    pub map: Map,
    /// The repairs, in the order they were made (for the user to read on stderr).
    pub notes: Vec<Note>,
}

impl Map {
    /// Parses and validates a map file. `source` is the file's name as messages show
    /// it. See the [module docs](self) for what is refused and what is repaired.
    ///
    /// # Errors
    /// A [`MapError`] naming the file, the line (where there is one) and the obstacle
    /// and vertex.
    pub fn from_toml_str(
        text: &str,
        source: &str,
        options: &MapOptions,
    ) -> Result<LoadedMap, MapError> {
        let (spec, lines) = parse::parse(text, source)?;
        validate::validate(&spec, &lines, source, options)
    }

    /// Validates a map built by a program. `source` names it in messages (which have
    /// no line numbers).
    ///
    /// # Errors
    /// As [`Map::from_toml_str`], but never [`MapErrorKind::Syntax`] or
    /// [`MapErrorKind::Schema`].
    pub fn from_spec(
        spec: &MapSpec,
        source: &str,
        options: &MapOptions,
    ) -> Result<LoadedMap, MapError> {
        validate::validate(spec, &parse::Lines::default(), source, options)
    }

    /// The map as a spec of its own: obstacles as grown and merged, `robot_radius` 0
    /// (so that loading [`MapSpec::to_toml`] of it gives this map back).
    pub fn to_spec(&self) -> MapSpec {
        MapSpec {
            name: self.name.clone(),
            start: self.start,
            goal: self.goal,
            robot_radius: 0.0,
            bounds: self.bounds,
            obstacles: self
                .obstacles
                .iter()
                .map(|o| o.polygon.vertices().to_vec())
                .collect(),
            pinned_links: self.pinned_links.clone(),
        }
    }

    /// The number of obstacle vertices.
    pub fn vertex_count(&self) -> usize {
        self.obstacles.iter().map(|o| o.polygon.len()).sum()
    }
}

/// Which of the map's two points.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Endpoint {
    /// The start.
    Start,
    /// The goal.
    Goal,
}

impl fmt::Display for Endpoint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Endpoint::Start => "start",
            Endpoint::Goal => "goal",
        })
    }
}

/// Where a number sits in a map.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Place {
    /// `start`.
    Start,
    /// `goal`.
    Goal,
    /// `robot_radius`.
    RobotRadius,
    /// `bounds.min`.
    BoundsMin,
    /// `bounds.max`.
    BoundsMax,
    /// A vertex of an obstacle (file indices).
    Vertex {
        /// The obstacle's index in the file.
        obstacle: usize,
        /// The vertex's index in the obstacle's list.
        vertex: usize,
    },
    /// An end of a pinned link (0 = `from`, 1 = `to`).
    PinnedLinkEnd {
        /// The link's index in the file.
        link: usize,
        /// 0 for `from`, 1 for `to`.
        end: usize,
    },
}

impl fmt::Display for Place {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Place::Start => f.write_str("start"),
            Place::Goal => f.write_str("goal"),
            Place::RobotRadius => f.write_str("robot_radius"),
            Place::BoundsMin => f.write_str("bounds.min"),
            Place::BoundsMax => f.write_str("bounds.max"),
            Place::Vertex { obstacle, vertex } => write!(f, "obstacle {obstacle}, vertex {vertex}"),
            Place::PinnedLinkEnd { link, end } => {
                write!(
                    f,
                    "pinned link {link}, `{}`",
                    if *end == 0 { "from" } else { "to" }
                )
            }
        }
    }
}

/// Writes `[x, y]`.
struct Xy(Point);

impl fmt::Display for Xy {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{}, {}]", self.0.x, self.0.y)
    }
}

/// Writes a list of indices, eliding the middle of a long one.
struct List<'a>(&'a [usize]);

impl fmt::Display for List<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        const SHOWN: usize = 8;
        let v = self.0;
        for (k, i) in v.iter().take(SHOWN).enumerate() {
            if k > 0 {
                f.write_str(", ")?;
            }
            write!(f, "{i}")?;
        }
        if v.len() > SHOWN {
            write!(f, " and {} more", v.len() - SHOWN)?;
        }
        Ok(())
    }
}

/// Writes `obstacle 3` or `obstacle 3 (merged from obstacles 3, 5)`.
struct Sources<'a>(&'a [usize]);

impl fmt::Display for Sources<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            [] => f.write_str("an obstacle"),
            [one] => write!(f, "obstacle {one}"),
            many => write!(
                f,
                "obstacle {} (merged from obstacles {})",
                many[0],
                List(many)
            ),
        }
    }
}

/// What is wrong with a map.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum MapErrorKind {
    /// The text is not TOML.
    #[error("TOML syntax error: {message}")]
    Syntax {
        /// The parser's message.
        message: String,
    },
    /// A field is missing, has the wrong type or length, or is not part of the format.
    #[error("{message}")]
    Schema {
        /// The deserializer's message.
        message: String,
    },
    /// A number is NaN or infinite.
    #[error("{place}: {value} is not a finite number")]
    NotFinite {
        /// Where it is.
        place: Place,
        /// The number.
        value: f64,
    },
    /// A number's magnitude exceeds [`MAX_COORDINATE`].
    #[error("{place}: {value} is too large (magnitude above {MAX_COORDINATE:e})")]
    TooLarge {
        /// Where it is.
        place: Place,
        /// The number.
        value: f64,
    },
    /// The bounds have zero width or height.
    #[error("bounds are empty: min {} and max {} give zero width or height", xy(.min), xy(.max))]
    EmptyBounds {
        /// `bounds.min`.
        min: Point,
        /// `bounds.max`.
        max: Point,
    },
    /// `bounds.max` is below or left of `bounds.min`.
    #[error("bounds are inverted: max {} is below or left of min {}", xy(.max), xy(.min))]
    InvertedBounds {
        /// `bounds.min`.
        min: Point,
        /// `bounds.max`.
        max: Point,
    },
    /// `robot_radius` is negative.
    #[error("robot_radius {radius} is negative")]
    NegativeRadius {
        /// The radius.
        radius: f64,
    },
    /// Fewer than 3 distinct, non-collinear vertices.
    #[error(
        "obstacle {obstacle}: fewer than 3 distinct non-collinear vertices \
         ({given} given, {remaining} left after dropping repeated and collinear ones)"
    )]
    TooFewVertices {
        /// The obstacle's index in the file.
        obstacle: usize,
        /// How many vertices the file gives.
        given: usize,
        /// How many are left after clean-up.
        remaining: usize,
    },
    /// Two edges of an obstacle's boundary meet although they are not neighbours.
    #[error(
        "obstacle {obstacle}: the boundary intersects itself: the edge from vertex {} to vertex {} \
         meets the edge from vertex {} to vertex {}",
        .first.0, .first.1, .second.0, .second.1
    )]
    SelfIntersecting {
        /// The obstacle's index in the file.
        obstacle: usize,
        /// The first edge, as the file indices of its two vertices.
        first: (usize, usize),
        /// The second edge.
        second: (usize, usize),
    },
    /// An obstacle (as given, or after growing) reaches outside the bounds.
    #[error(
        "{}{}: {} {} lies outside the bounds",
        Sources(.sources),
        vertex_part(.vertex),
        grown_part(.grown),
        xy(.at)
    )]
    ObstacleOutside {
        /// The obstacle's index in the file (its first source if merged).
        obstacle: usize,
        /// All its sources (file indices).
        sources: Vec<usize>,
        /// The vertex, when it is one of the file's.
        vertex: Option<usize>,
        /// The offending point.
        at: Point,
        /// Whether it was found after growing or merging.
        grown: bool,
    },
    /// An obstacle (as given, or after growing) touches a wall. Refused, since the
    /// decomposition needs free space all round each obstacle.
    #[error(
        "{}{}: {} {} lies on a wall (obstacles must keep clear of the walls)",
        Sources(.sources),
        vertex_part(.vertex),
        grown_part(.grown),
        xy(.at)
    )]
    ObstacleTouchesWall {
        /// The obstacle's index in the file (its first source if merged).
        obstacle: usize,
        /// All its sources (file indices).
        sources: Vec<usize>,
        /// The vertex, when it is one of the file's.
        vertex: Option<usize>,
        /// The offending point.
        at: Point,
        /// Whether it was found after growing or merging.
        grown: bool,
    },
    /// Start or goal is outside the bounds.
    #[error("{point} {} lies outside the bounds", xy(.at))]
    PointOutside {
        /// Which one.
        point: Endpoint,
        /// Where it is.
        at: Point,
    },
    /// Start or goal is inside or on an obstacle (as grown and merged).
    #[error("{point} {} lies {} {}", xy(.at), if *.on_boundary { "on the boundary of" } else { "inside" }, Sources(.sources))]
    PointInObstacle {
        /// Which one.
        point: Endpoint,
        /// Where it is.
        at: Point,
        /// The obstacle's index in the file (its first source if merged).
        obstacle: usize,
        /// All its sources.
        sources: Vec<usize>,
        /// On the boundary rather than inside.
        on_boundary: bool,
    },
    /// Start or goal lies in free space that merged or grown obstacles enclose (a hole
    /// that the loader fills).
    #[error("{point} {} lies in free space enclosed by {}: no collision-free path from start to goal", xy(.at), Sources(.sources))]
    PointInHole {
        /// Which one.
        point: Endpoint,
        /// Where it is.
        at: Point,
        /// The obstacle's index in the file (its first source).
        obstacle: usize,
        /// All the obstacles whose union encloses it.
        sources: Vec<usize>,
    },
    /// A pinned link is not a valid free link.
    #[error("pinned link {link}: {problem}{}", obstacle_note(.problem, .cut_sources))]
    PinnedLink {
        /// The link's index in the file.
        link: usize,
        /// What is wrong. In [`PinnedLinkProblem::CutsObstacle`] the obstacle is an
        /// index into the map's (merged) obstacles; `cut_sources` gives its file indices.
        problem: PinnedLinkProblem,
        /// For [`PinnedLinkProblem::CutsObstacle`]: the file indices of that obstacle.
        cut_sources: Vec<usize>,
    },
    /// Growing an obstacle failed (the polygon boolean library returned something
    /// unusable; should not happen).
    #[error("obstacle {obstacle}: growing failed: {reason}")]
    GrowFailed {
        /// The obstacle's index in the file.
        obstacle: usize,
        /// What went wrong.
        reason: String,
    },
    /// Merging obstacles failed (should not happen).
    #[error("merging obstacles {} failed: {reason}", List(.sources))]
    MergeFailed {
        /// The obstacles' indices in the file.
        sources: Vec<usize>,
        /// What went wrong.
        reason: String,
    },
}

fn xy(p: &Point) -> Xy {
    Xy(*p)
}

fn vertex_part(v: &Option<usize>) -> String {
    v.map(|v| format!(", vertex {v}")).unwrap_or_default()
}

fn grown_part(grown: &bool) -> &'static str {
    if *grown {
        "after growing, the point"
    } else {
        "the point"
    }
}

fn obstacle_note(problem: &PinnedLinkProblem, sources: &[usize]) -> String {
    match problem {
        PinnedLinkProblem::CutsObstacle { obstacle }
            if !sources.is_empty() && sources != [*obstacle] =>
        {
            format!(
                " (of the map's merged obstacles; in the file: {})",
                Sources(sources)
            )
        }
        _ => String::new(),
    }
}

/// A refused map: what is wrong and where.
///
/// Shown as `FILE:LINE: message` (or `FILE: message` without a line), where the message
/// names the obstacle and vertex indices (from 0, in file order).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{}: {kind}", place(.file, *.line))]
pub struct MapError {
    /// The file's name, as the caller gave it.
    pub file: String,
    /// The line (from 1), where one is known.
    pub line: Option<usize>,
    /// What is wrong.
    pub kind: MapErrorKind,
}

fn place(file: &str, line: Option<usize>) -> String {
    match line {
        Some(l) => format!("{file}:{l}"),
        None => file.to_string(),
    }
}

/// What a repair did.
#[derive(Clone, Debug, PartialEq)]
pub enum NoteKind {
    /// Vertices equal to the one before them were dropped.
    RepeatedVertices {
        /// The obstacle's index in the file.
        obstacle: usize,
        /// The dropped vertices' indices in the file.
        vertices: Vec<usize>,
    },
    /// Vertices collinear with their neighbours (including spikes that turn back)
    /// were dropped.
    CollinearVertices {
        /// The obstacle's index in the file.
        obstacle: usize,
        /// The dropped vertices' indices in the file.
        vertices: Vec<usize>,
    },
    /// Obstacles that overlap or touch were merged into one.
    Merged {
        /// The merged obstacles' indices in the file, sorted.
        sources: Vec<usize>,
        /// Whether they meet only after growing by the robot radius.
        after_growing: bool,
    },
    /// Free space enclosed by an obstacle (merged or grown) was filled.
    HolesFilled {
        /// The obstacle's sources (file indices).
        sources: Vec<usize>,
        /// How many holes.
        holes: usize,
        /// Their total area.
        area: f64,
    },
}

impl fmt::Display for NoteKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NoteKind::RepeatedVertices { obstacle, vertices } => write!(
                f,
                "obstacle {obstacle}: dropped repeated {} {}",
                if vertices.len() == 1 {
                    "vertex"
                } else {
                    "vertices"
                },
                List(vertices)
            ),
            NoteKind::CollinearVertices { obstacle, vertices } => write!(
                f,
                "obstacle {obstacle}: dropped collinear {} {}",
                if vertices.len() == 1 {
                    "vertex"
                } else {
                    "vertices"
                },
                List(vertices)
            ),
            NoteKind::Merged {
                sources,
                after_growing,
            } => write!(
                f,
                "merged obstacles {} into one: they {}",
                List(sources),
                if *after_growing {
                    "overlap or touch once grown by the robot radius"
                } else {
                    "overlap or touch"
                }
            ),
            NoteKind::HolesFilled {
                sources,
                holes,
                area,
            } => write!(
                f,
                "{}: filled {holes} enclosed free space{} (area {area:.6})",
                Sources(sources),
                if *holes == 1 { "" } else { "s" }
            ),
        }
    }
}

/// A repair the loader made, for the user to read.
///
/// Shown as `FILE:LINE: note: message`.
#[derive(Clone, Debug, PartialEq)]
pub struct Note {
    /// The file's name, as the caller gave it.
    pub file: String,
    /// The line (from 1), where one is known.
    pub line: Option<usize>,
    /// What was done.
    pub kind: NoteKind,
}

impl fmt::Display for Note {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: note: {}", place(&self.file, self.line), self.kind)
    }
}
