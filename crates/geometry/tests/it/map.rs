//! Map files: parsing and accepted input here; refusals and repairs (merging, growing)
//! in the submodules.

use proptest::prelude::*;
use rcpso_geometry::generate::{GenerateOptions, generate, generate_toml};
use rcpso_geometry::grow::{GrowOptions, grow};
use rcpso_geometry::maklink::PinnedLinkProblem;
use rcpso_geometry::map::{Endpoint, Place};
use rcpso_geometry::polygon::Location;
use rcpso_geometry::{
    LoadedMap, Map, MapError, MapErrorKind, MapOptions, MapSpec, NoteKind, PinnedLink, Point,
    Polygon,
};

const FILE: &str = "t.toml";

/// Lines 1–6; the first `[[obstacle]]` header goes on line 7.
const HEAD: &str = "start = [1, 1]\ngoal = [19, 19]\n\n[bounds]\nmin = [0, 0]\nmax = [20, 20]\n";

fn load(text: &str) -> Result<LoadedMap, MapError> {
    Map::from_toml_str(text, FILE, &MapOptions::default())
}

fn ok(text: &str) -> LoadedMap {
    match load(text) {
        Ok(m) => m,
        Err(e) => panic!("unexpected refusal: {e}"),
    }
}

fn refuse(text: &str) -> MapError {
    match load(text) {
        Ok(m) => panic!("accepted: {:?}", m.map),
        Err(e) => e,
    }
}

/// The map text with obstacles given as vertex lists (one `[[obstacle]]` each, header
/// on its own line, the vertices on the next).
fn with_obstacles(head: &str, obstacles: &[&str]) -> String {
    let mut s = head.to_string();
    for o in obstacles {
        s.push_str(&format!("[[obstacle]]\nvertices = {o}\n"));
    }
    s
}

fn pt(x: f64, y: f64) -> Point {
    Point::new(x, y)
}

/// Checks that the message names the file and line, and each piece of `parts`.
fn names(e: &MapError, line: usize, parts: &[&str]) {
    let msg = e.to_string();
    assert_eq!(e.file, FILE);
    assert_eq!(e.line, Some(line), "{msg}");
    assert!(msg.starts_with(&format!("{FILE}:{line}: ")), "{msg}");
    for p in parts {
        assert!(msg.contains(p), "`{p}` missing in: {msg}");
    }
}

fn repo_map(name: &str) -> String {
    let path = format!("{}/../../maps/{name}", env!("CARGO_MANIFEST_DIR"));
    match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) => panic!("{path}: {e}"),
    }
}

/// Four bars that touch at their ends and enclose the square [8, 12]².
fn frame(head: &str) -> String {
    with_obstacles(
        head,
        &[
            "[[6, 6], [14, 6], [14, 8], [6, 8]]",
            "[[6, 12], [14, 12], [14, 14], [6, 14]]",
            "[[6, 8], [8, 8], [8, 12], [6, 12]]",
            "[[12, 8], [14, 8], [14, 12], [12, 12]]",
        ],
    )
}

mod refusals;
mod repairs;
mod rings;
mod walls;

// ---------------------------------------------------------------------------------
// Accepted input.

#[test]
fn paper_map_loads_unchanged() {
    let loaded = ok(&repo_map("paper.toml"));
    assert!(loaded.notes.is_empty());
    let map = loaded.map;
    assert_eq!(map.name(), Some("paper"));
    assert_eq!(map.obstacles().len(), 6);
    assert_eq!(map.pinned_links().len(), 9);
    assert_eq!(map.vertex_count(), 4 + 4 + 4 + 3 + 5 + 3);
    // Untouched obstacles keep their coordinates (reordered counter-clockwise).
    let o1 = map.obstacles()[0].polygon.vertices();
    assert!(o1.contains(&pt(40.0, 288.0)) && o1.contains(&pt(66.0, 151.0)));
    for (i, o) in map.obstacles().iter().enumerate() {
        assert_eq!(o.sources, vec![i]);
        assert!(o.polygon.area() > 0.0);
    }
}

#[test]
fn integers_either_winding_and_defaults() {
    let text = with_obstacles(
        HEAD,
        &[
            "[[5, 5], [5, 8], [8, 8], [8, 5]]",
            "[[10.5, 10], [12, 10], [12, 12]]",
        ],
    );
    let map = ok(&text).map;
    assert_eq!(map.robot_radius(), 0.0);
    assert_eq!(map.name(), None);
    assert!(map.pinned_links().is_empty());
    for o in map.obstacles() {
        assert!(rcpso_geometry::polygon::signed_area(o.polygon.vertices()) > 0.0);
    }
    assert_eq!(map.obstacles()[0].polygon.len(), 4);
}

#[test]
fn spec_path_and_toml_round_trip() {
    let spec = MapSpec {
        name: Some("prog".into()),
        start: pt(1.0, 1.0),
        goal: pt(9.0, 9.0),
        robot_radius: 0.5,
        bounds: rcpso_geometry::Bounds {
            min: pt(0.0, 0.0),
            max: pt(10.0, 10.0),
        },
        boundary: None,
        obstacles: vec![vec![pt(4.0, 4.0), pt(6.0, 4.0), pt(6.0, 6.0), pt(4.0, 6.0)]],
        pinned_links: vec![],
    };
    let a = Map::from_spec(&spec, "prog", &MapOptions::default()).unwrap();
    let text = spec.to_toml().unwrap();
    let b = Map::from_toml_str(&text, "prog.toml", &MapOptions::default()).unwrap();
    assert_eq!(a.map, b.map);
    // The validated map written back (grown, radius 0) loads as itself.
    let again = Map::from_spec(&a.map.to_spec(), "again", &MapOptions::default()).unwrap();
    assert_eq!(again.map.obstacles(), a.map.obstacles());
    // Errors of a spec name the source, without a line.
    let mut bad = spec.clone();
    bad.robot_radius = -1.0;
    let e = Map::from_spec(&bad, "prog", &MapOptions::default()).unwrap_err();
    assert_eq!(e.line, None);
    assert!(
        e.to_string()
            .starts_with("prog: robot_radius -1 is negative"),
        "{e}"
    );
}
