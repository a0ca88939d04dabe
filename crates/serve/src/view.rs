//! What the page draws of a map: its decomposition (the fields of `rcpso maklink
//! --json`, and more), the network graph, and the exact corridor optimum's path.

use rcpso_plan::PlanRecord;
use rcpso_plan::geometry::{Decomposition, LinkKind, Map, Point};
use rcpso_plan::graph::{Corridor, NetworkGraph, exact_corridor};
use serde::Serialize;

use crate::error::ApiError;

/// A link of the decomposition.
#[derive(Clone, Debug, Serialize)]
pub struct LinkView {
    /// Where p = 0.
    pub from: Point,
    /// Where p = 1.
    pub to: Point,
    /// What it was made from.
    pub kind: LinkKind,
}

/// A map's decomposition as `POST /api/maklink` answers it.
#[derive(Clone, Debug, Serialize)]
pub struct DecompositionView {
    /// The free links (as `rcpso maklink --json`).
    pub links: Vec<LinkView>,
    /// The convex cells' rings (as `rcpso maklink --json`).
    pub cells: Vec<Vec<Point>>,
    /// The obstacles as grown and merged (as `rcpso maklink --json`).
    pub obstacles: Vec<Vec<Point>>,
    /// The links on each cell's boundary (indices into `links`).
    pub cell_links: Vec<Vec<usize>>,
    /// The obstacles as the map gives them.
    pub given: Vec<Vec<Point>>,
    /// The free space's outer rings, where they are not the walls of the bounds.
    pub boundary: Vec<Vec<Point>>,
    /// The network graph's edges (link midpoints, start and goal), as point pairs.
    pub network: Vec<[Point; 2]>,
}

impl DecompositionView {
    /// The view of `d` on `map`.
    ///
    /// # Errors
    /// 400 when start or goal lies in no cell (the network graph cannot join them).
    pub fn new(map: &Map, d: &Decomposition) -> Result<Self, ApiError> {
        let ring = |vs: &[Point]| vs.to_vec();
        let network = NetworkGraph::new(d, map.start(), map.goal())
            .map_err(|e| ApiError::bad_request(format!("request: {e}")))?;
        let g = network.graph();
        let network = g
            .raw_edges()
            .iter()
            .map(|e| [g[e.source()].position(), g[e.target()].position()])
            .collect();
        Ok(DecompositionView {
            links: d
                .links
                .iter()
                .map(|l| LinkView {
                    from: l.from,
                    to: l.to,
                    kind: l.kind,
                })
                .collect(),
            cells: d.cells.iter().map(|c| ring(c.polygon.vertices())).collect(),
            obstacles: d.obstacles.iter().map(|o| ring(o.vertices())).collect(),
            cell_links: d.cells.iter().map(|c| c.links.clone()).collect(),
            given: map
                .obstacles_as_given()
                .iter()
                .map(|o| ring(o.vertices()))
                .collect(),
            boundary: d.boundary.iter().map(|b| ring(b.vertices())).collect(),
            network,
        })
    }
}

/// A path and its length.
#[derive(Clone, Debug, Serialize)]
pub struct PathView {
    /// Its length.
    pub length: f64,
    /// From start to goal.
    pub points: Vec<Point>,
}

/// `POST /api/plan` with `"view": true`: the record and what the page draws beside it.
#[derive(Clone, Debug, Serialize)]
pub struct PlanView {
    /// The map's decomposition and network graph.
    pub decomposition: DecompositionView,
    /// The exact optimum of the optimizer's corridor.
    pub exact: PathView,
    /// How long the server took (parse, decompose, plan), in milliseconds.
    pub server_ms: f64,
}

/// `POST /api/plan`'s answer: the command line's record, and the view when asked.
#[derive(Clone, Debug, Serialize)]
pub struct PlanResponse {
    /// `rcpso plan --json`.
    #[serde(flatten)]
    pub record: PlanRecord,
    /// What the page draws.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub view: Option<PlanView>,
}

/// The corridor the record's optimizer ran in.
pub fn optimized_corridor(map: &Map, record: &PlanRecord) -> Corridor {
    let path = match (&record.global, record.corridor) {
        (Some(g), rcpso_plan::CorridorChoice::Global) => g,
        _ => &record.dijkstra,
    };
    Corridor::new(
        map.start(),
        map.goal(),
        path.links.iter().map(|l| (l.from, l.to)).collect(),
    )
}

/// The exact optimum of `corridor` as a path.
///
/// # Errors
/// 500 when the funnel refuses a corridor the planner made.
pub fn exact_path(corridor: &Corridor) -> Result<PathView, ApiError> {
    let exact = exact_corridor(corridor)
        .map_err(|e| ApiError::internal(format!("request: exact optimum: {e}")))?;
    let points = corridor
        .points_at(&exact.p)
        .map_err(|e| ApiError::internal(format!("request: exact optimum: {e}")))?;
    Ok(PathView {
        length: exact.length,
        points,
    })
}
