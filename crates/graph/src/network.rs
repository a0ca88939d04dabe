//! The paper's network graph (section III.A, Fig. 2) and its Dijkstra path (IV.A).

use petgraph::graph::{NodeIndex, UnGraph};
use rcpso_geometry::{Decomposition, Point};
use serde::{Deserialize, Serialize};

use crate::corridor::Corridor;
use crate::error::PlanError;

/// What a node of the network graph stands for.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum NetworkNode {
    /// The midpoint of free link `link` (an index into the decomposition's links).
    Link {
        /// The link's index.
        link: usize,
        /// Its midpoint.
        at: Point,
    },
    /// The start point.
    Start(Point),
    /// The goal point.
    Goal(Point),
}

impl NetworkNode {
    /// The node's position.
    pub fn position(&self) -> Point {
        match *self {
            NetworkNode::Link { at, .. } | NetworkNode::Start(at) | NetworkNode::Goal(at) => at,
        }
    }
}

/// The weighted undirected network graph `G = (w, V, E)` of the paper.
///
/// Node `i < links` is the midpoint of link `i`; then come start and goal. Two links
/// are joined when they bound a common cell, weighted by the midpoints' distance; start
/// and goal are joined to the links of every cell that holds them (a point on a link
/// is in both its cells), and to each other when they share a cell.
#[derive(Clone, Debug)]
pub struct NetworkGraph {
    graph: UnGraph<NetworkNode, f64>,
    start: NodeIndex,
    goal: NodeIndex,
    links: Vec<(Point, Point)>,
}

impl NetworkGraph {
    /// Builds the network graph of `decomposition` with `start` and `goal`.
    ///
    /// # Errors
    /// [`PlanError::NonFinite`], [`PlanError::StartNotFree`], [`PlanError::GoalNotFree`]
    /// when a point is in no cell, [`PlanError::InvalidDecomposition`]
    /// ([`DecompositionError::MissingLink`](crate::DecompositionError::MissingLink))
    /// when a cell names a link that does not exist.
    ///
    /// # Complexity
    /// O(n + sum over cells of m_c^2) for n links and m_c links on cell c, plus
    /// O(total cell vertices) to locate start and goal.
    pub fn new(
        decomposition: &Decomposition,
        start: Point,
        goal: Point,
    ) -> Result<Self, PlanError> {
        check_finite(start, goal)?;
        crate::mesh::check_link_indices(decomposition)?;
        let n = decomposition.links.len();
        let mut graph = UnGraph::with_capacity(n + 2, n * 4);
        for (i, link) in decomposition.links.iter().enumerate() {
            graph.add_node(NetworkNode::Link {
                link: i,
                at: link.midpoint(),
            });
        }
        let s = graph.add_node(NetworkNode::Start(start));
        let g = graph.add_node(NetworkNode::Goal(goal));
        let mid: Vec<Point> = decomposition.links.iter().map(|l| l.midpoint()).collect();
        for cell in &decomposition.cells {
            for (x, &i) in cell.links.iter().enumerate() {
                for &j in &cell.links[x + 1..] {
                    if i != j {
                        let w = nalgebra::distance(&mid[i], &mid[j]);
                        graph.add_edge(NodeIndex::new(i), NodeIndex::new(j), w);
                    }
                }
            }
        }
        let locate = |p: Point| {
            decomposition
                .cells
                .iter()
                .enumerate()
                .filter(|(_, c)| crate::mesh::convex_contains(c.polygon.vertices(), p))
                .map(|(i, _)| i)
                .collect::<Vec<_>>()
        };
        let start_cells = locate(start);
        if start_cells.is_empty() {
            return Err(PlanError::StartNotFree(start));
        }
        let goal_cells = locate(goal);
        if goal_cells.is_empty() {
            return Err(PlanError::GoalNotFree(goal));
        }
        for (node, pos, cells) in [(s, start, &start_cells), (g, goal, &goal_cells)] {
            let mut seen = vec![false; n];
            for &c in cells {
                for &l in &decomposition.cells[c].links {
                    if !std::mem::replace(&mut seen[l], true) {
                        graph.add_edge(node, NodeIndex::new(l), nalgebra::distance(&pos, &mid[l]));
                    }
                }
            }
        }
        if start_cells.iter().any(|c| goal_cells.contains(c)) {
            graph.add_edge(s, g, nalgebra::distance(&start, &goal));
        }
        Ok(NetworkGraph {
            graph,
            start: s,
            goal: g,
            links: decomposition.links.iter().map(|l| (l.from, l.to)).collect(),
        })
    }

    /// The petgraph graph itself.
    pub fn graph(&self) -> &UnGraph<NetworkNode, f64> {
        &self.graph
    }

    /// The start's node.
    pub fn start(&self) -> NodeIndex {
        self.start
    }

    /// The goal's node.
    pub fn goal(&self) -> NodeIndex {
        self.goal
    }
}

/// The Dijkstra path of the network graph and its corridor.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NetworkPath {
    /// The path's length through the link midpoints.
    pub length: f64,
    /// Start, the midpoints of the links crossed, goal.
    pub points: Vec<Point>,
    /// The links crossed, in path order (indices into the decomposition's links).
    pub links: Vec<usize>,
    /// The corridor: start, goal and the links crossed, oriented as the decomposition
    /// gives them. Its [`Corridor::midpoint_length`] is `length`.
    pub corridor: Corridor,
}

/// The shortest path from start to goal in the network graph (the paper's sub-optimal
/// path), found with petgraph's A* under the straight-line heuristic, which is
/// consistent here and so returns exactly Dijkstra's path length.
///
/// # Errors
/// [`PlanError::Unreachable`] when start and goal are not connected in the graph.
///
/// # Complexity
/// O((V + E) log V) for V nodes and E edges.
pub fn network_shortest_path(network: &NetworkGraph) -> Result<NetworkPath, PlanError> {
    let graph = &network.graph;
    let goal = network.goal;
    let goal_pos = graph[goal].position();
    let (length, nodes) = petgraph::algo::astar(
        graph,
        network.start,
        |n| n == goal,
        |e| *e.weight(),
        |n| nalgebra::distance(&graph[n].position(), &goal_pos),
    )
    .ok_or(PlanError::Unreachable)?;
    let points: Vec<Point> = nodes.iter().map(|&n| graph[n].position()).collect();
    let links: Vec<usize> = nodes
        .iter()
        .filter_map(|&n| match graph[n] {
            NetworkNode::Link { link, .. } => Some(link),
            _ => None,
        })
        .collect();
    let start = graph[network.start].position();
    let corridor = Corridor::new(
        start,
        goal_pos,
        links.iter().map(|&l| network.links[l]).collect(),
    );
    Ok(NetworkPath {
        length,
        points,
        links,
        corridor,
    })
}

/// Builds the network graph and returns its Dijkstra path: [`NetworkGraph::new`]
/// followed by [`network_shortest_path`].
///
/// # Errors
/// As those two.
///
/// # Complexity
/// As those two.
pub fn dijkstra_path(
    decomposition: &Decomposition,
    start: Point,
    goal: Point,
) -> Result<NetworkPath, PlanError> {
    network_shortest_path(&NetworkGraph::new(decomposition, start, goal)?)
}

pub(crate) fn check_finite(start: Point, goal: Point) -> Result<(), PlanError> {
    if [start.x, start.y, goal.x, goal.y]
        .iter()
        .all(|v| v.is_finite())
    {
        Ok(())
    } else {
        Err(PlanError::NonFinite)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::tests::{pt, two_cells};

    #[test]
    fn through_the_one_link() {
        let dec = two_cells(true);
        let path = dijkstra_path(&dec, pt(0.5, 0.5), pt(1.5, 0.5)).unwrap();
        assert_eq!(path.length, 1.0);
        assert_eq!(path.links, vec![0]);
        assert_eq!(path.points, vec![pt(0.5, 0.5), pt(1.0, 0.5), pt(1.5, 0.5)]);
        assert_eq!(path.corridor.links, vec![(pt(1.0, 0.0), pt(1.0, 1.0))]);
    }

    #[test]
    fn shared_cell_joins_start_and_goal() {
        let dec = two_cells(true);
        let path = dijkstra_path(&dec, pt(0.2, 0.5), pt(0.8, 0.5)).unwrap();
        assert!((path.length - 0.6).abs() < 1e-12);
        assert!(path.links.is_empty());
        // A start on the link is in both cells.
        let path = dijkstra_path(&dec, pt(1.0, 0.2), pt(1.5, 0.2)).unwrap();
        assert!((path.length - 0.5).abs() < 1e-12);
    }

    #[test]
    fn errors() {
        let dec = two_cells(false);
        assert_eq!(
            dijkstra_path(&dec, pt(0.5, 0.5), pt(1.5, 0.5)),
            Err(PlanError::Unreachable)
        );
        assert_eq!(
            PlanError::Unreachable.to_string(),
            "no collision-free path from start to goal"
        );
        let dec = two_cells(true);
        assert_eq!(
            dijkstra_path(&dec, pt(5.0, 0.5), pt(1.5, 0.5)),
            Err(PlanError::StartNotFree(pt(5.0, 0.5)))
        );
        assert_eq!(
            dijkstra_path(&dec, pt(0.5, 0.5), pt(1.5, -0.5)),
            Err(PlanError::GoalNotFree(pt(1.5, -0.5)))
        );
        assert_eq!(
            dijkstra_path(&dec, pt(f64::NAN, 0.5), pt(1.5, 0.5)),
            Err(PlanError::NonFinite)
        );
        let mut dec = two_cells(true);
        dec.cells[1].links.push(1);
        assert_eq!(
            dijkstra_path(&dec, pt(0.5, 0.5), pt(1.5, 0.5)),
            Err(PlanError::InvalidDecomposition(
                crate::DecompositionError::MissingLink {
                    cell: 1,
                    link: 1,
                    links: 1
                }
            ))
        );
    }
}
