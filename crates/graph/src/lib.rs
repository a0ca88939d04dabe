//! Network graph over MAKLINK free links, Dijkstra corridors, and exact shortest paths.
//!
//! Filled by the planning issue: the network graph of link midpoints with start and
//! goal, Dijkstra's sub-optimal path and its corridor, the exact corridor optimum and
//! the global optimum.
