//! Map files: parsing, refusals, repairs, growing.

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

// ---------------------------------------------------------------------------------
// Refusals: parsing.

#[test]
fn refuses_syntax_error() {
    let e = refuse("start = [1, 1]\ngoal = [19, 19\n[bounds]\n");
    assert!(matches!(e.kind, MapErrorKind::Syntax { .. }), "{e}");
    assert!(e.line.is_some_and(|l| (2..=3).contains(&l)), "{e}");
    assert!(e.to_string().starts_with("t.toml:"), "{e}");
    assert!(e.to_string().contains("TOML syntax error"), "{e}");
}

#[test]
fn refuses_missing_field() {
    let e = refuse("start = [1, 1]\n\n[bounds]\nmin = [0, 0]\nmax = [20, 20]\n");
    assert!(matches!(e.kind, MapErrorKind::Schema { .. }), "{e}");
    assert!(e.to_string().contains("goal"), "{e}");
    assert!(e.to_string().starts_with("t.toml"), "{e}");
    let e = refuse(&with_obstacles(HEAD, &[]).replace("max = [20, 20]\n", ""));
    assert!(matches!(e.kind, MapErrorKind::Schema { .. }), "{e}");
    assert!(e.to_string().contains("max"), "{e}");
}

#[test]
fn refuses_ill_typed_fields() {
    let e = refuse(&HEAD.replace("goal = [19, 19]", "goal = \"north\""));
    assert!(matches!(e.kind, MapErrorKind::Schema { .. }), "{e}");
    names(&e, 2, &[]);
    // A vertex with three coordinates, on line 8.
    let e = refuse(&with_obstacles(HEAD, &["[[5, 5], [5, 8, 1], [8, 8]]"]));
    assert!(matches!(e.kind, MapErrorKind::Schema { .. }), "{e}");
    names(&e, 8, &[]);
    let e = refuse(&format!("{HEAD}robot_radius = true\n"));
    assert!(matches!(e.kind, MapErrorKind::Schema { .. }), "{e}");
}

#[test]
fn refuses_unknown_field() {
    let e = refuse(&format!(
        "{HEAD}[[obstacles]]\nvertices = [[5, 5], [5, 8], [8, 8]]\n"
    ));
    assert!(matches!(e.kind, MapErrorKind::Schema { .. }), "{e}");
    assert!(e.to_string().contains("obstacles"), "{e}");
    assert!(e.line.is_some(), "{e}");
}

#[test]
fn refuses_nan_and_infinite_numbers() {
    let e = refuse(&with_obstacles(HEAD, &["[[5, 5], [nan, 8], [8, 8]]"]));
    assert!(
        matches!(
            e.kind,
            MapErrorKind::NotFinite {
                place: Place::Vertex {
                    obstacle: 0,
                    vertex: 1
                },
                ..
            }
        ),
        "{e}"
    );
    names(&e, 8, &["obstacle 0, vertex 1", "not a finite number"]);
    let e = refuse(&HEAD.replace("start = [1, 1]", "start = [inf, 1]"));
    assert!(
        matches!(
            e.kind,
            MapErrorKind::NotFinite {
                place: Place::Start,
                ..
            }
        ),
        "{e}"
    );
    names(&e, 1, &["start"]);
    let e = refuse(&format!("robot_radius = -nan\n{HEAD}"));
    assert!(
        matches!(
            e.kind,
            MapErrorKind::NotFinite {
                place: Place::RobotRadius,
                ..
            }
        ),
        "{e}"
    );
    names(&e, 1, &["robot_radius"]);
    let e = refuse(&format!(
        "{HEAD}[[pinned_link]]\nfrom = [1, 1]\nto = [1, -inf]\n"
    ));
    assert!(
        matches!(
            e.kind,
            MapErrorKind::NotFinite {
                place: Place::PinnedLinkEnd { link: 0, end: 1 },
                ..
            }
        ),
        "{e}"
    );
    names(&e, 9, &["pinned link 0, `to`"]);
}

#[test]
fn refuses_huge_numbers() {
    let e = refuse(&HEAD.replace("max = [20, 20]", "max = [1e300, 20]"));
    assert!(
        matches!(
            e.kind,
            MapErrorKind::TooLarge {
                place: Place::BoundsMax,
                ..
            }
        ),
        "{e}"
    );
    names(&e, 6, &["bounds.max", "too large"]);
}

// ---------------------------------------------------------------------------------
// Refusals: bounds, radius, obstacle shape.

#[test]
fn refuses_empty_bounds() {
    let e = refuse(&HEAD.replace("max = [20, 20]", "max = [20, 0]"));
    assert!(matches!(e.kind, MapErrorKind::EmptyBounds { .. }), "{e}");
    names(&e, 6, &["bounds are empty"]);
}

#[test]
fn refuses_inverted_bounds() {
    let e = refuse(&HEAD.replace("max = [20, 20]", "max = [-20, 20]"));
    assert!(matches!(e.kind, MapErrorKind::InvertedBounds { .. }), "{e}");
    names(&e, 6, &["bounds are inverted"]);
}

#[test]
fn refuses_negative_radius() {
    let e = refuse(&format!("robot_radius = -0.5\n{HEAD}"));
    assert!(matches!(e.kind, MapErrorKind::NegativeRadius { .. }), "{e}");
    names(&e, 1, &["robot_radius -0.5 is negative"]);
}

#[test]
fn refuses_too_few_vertices() {
    for (verts, given, remaining) in [
        ("[[5, 5], [8, 8]]", 2, 2),
        ("[[5, 5], [6, 6], [7, 7], [8, 8]]", 4, 2),
        ("[[5, 5], [5, 5], [8, 8], [5, 5]]", 4, 2),
        ("[]", 0, 0),
    ] {
        let text = with_obstacles(HEAD, &["[[2, 2], [3, 2], [3, 3]]", verts]);
        let e = refuse(&text);
        assert_eq!(
            e.kind,
            MapErrorKind::TooFewVertices {
                obstacle: 1,
                given,
                remaining
            },
            "{e}"
        );
        // The second obstacle's table starts on line 9.
        assert!(e.line.is_some_and(|l| (9..=10).contains(&l)), "{e}");
        assert!(
            e.to_string()
                .contains("obstacle 1: fewer than 3 distinct non-collinear vertices"),
            "{e}"
        );
    }
}

#[test]
fn refuses_self_intersecting_obstacle() {
    let text = with_obstacles(
        HEAD,
        &[
            "[[2, 2], [3, 2], [3, 3]]",
            "[[5, 5], [8, 8], [8, 5], [5, 8]]",
        ],
    );
    let e = refuse(&text);
    assert_eq!(
        e.kind,
        MapErrorKind::SelfIntersecting {
            obstacle: 1,
            first: (0, 1),
            second: (2, 3)
        },
        "{e}"
    );
    names(
        &e,
        10,
        &[
            "obstacle 1",
            "intersects itself",
            "vertex 0 to vertex 1",
            "vertex 2 to vertex 3",
        ],
    );
    // Touching itself at a vertex counts too.
    let text = with_obstacles(HEAD, &["[[5, 5], [6, 6], [7, 5], [7, 7], [6, 6], [5, 7]]"]);
    let e = refuse(&text);
    assert!(
        matches!(e.kind, MapErrorKind::SelfIntersecting { obstacle: 0, .. }),
        "{e}"
    );
    names(&e, 8, &["obstacle 0"]);
}

#[test]
fn refuses_obstacle_outside_or_touching_wall() {
    let text = with_obstacles(HEAD, &["[[5, 5], [25, 5], [8, 8]]"]);
    let e = refuse(&text);
    assert!(
        matches!(
            e.kind,
            MapErrorKind::ObstacleOutside {
                obstacle: 0,
                vertex: Some(1),
                grown: false,
                ..
            }
        ),
        "{e}"
    );
    names(
        &e,
        8,
        &["obstacle 0, vertex 1", "[25, 5]", "outside the bounds"],
    );
    let text = with_obstacles(
        HEAD,
        &["[[2, 2], [3, 2], [3, 3]]", "[[5, 5], [8, 5], [8, 20]]"],
    );
    let e = refuse(&text);
    assert!(
        matches!(
            e.kind,
            MapErrorKind::ObstacleTouchesWall {
                obstacle: 1,
                vertex: Some(2),
                grown: false,
                ..
            }
        ),
        "{e}"
    );
    names(&e, 10, &["obstacle 1, vertex 2", "on a wall"]);
}

#[test]
fn refuses_grown_obstacle_reaching_wall() {
    let text = with_obstacles(
        &format!("robot_radius = 2.5\n{HEAD}"),
        &["[[2, 2], [3, 2], [3, 3]]"],
    );
    let e = refuse(&text);
    assert!(
        matches!(
            e.kind,
            MapErrorKind::ObstacleOutside {
                obstacle: 0,
                vertex: None,
                grown: true,
                ..
            }
        ),
        "{e}"
    );
    names(
        &e,
        8,
        &["obstacle 0", "after growing", "outside the bounds"],
    );
}

// ---------------------------------------------------------------------------------
// Refusals: start and goal.

#[test]
fn refuses_start_or_goal_outside_bounds() {
    let e = refuse(&HEAD.replace("goal = [19, 19]", "goal = [19, 21]"));
    assert_eq!(
        e.kind,
        MapErrorKind::PointOutside {
            point: Endpoint::Goal,
            at: pt(19.0, 21.0)
        }
    );
    names(&e, 2, &["goal [19, 21] lies outside the bounds"]);
}

#[test]
fn refuses_start_or_goal_in_or_on_obstacle() {
    let obstacles = [
        "[[10, 10], [12, 10], [12, 12]]",
        "[[0.5, 0.5], [3, 0.5], [3, 3], [0.5, 3]]",
    ];
    let e = refuse(&with_obstacles(HEAD, &obstacles));
    assert!(
        matches!(
            e.kind,
            MapErrorKind::PointInObstacle {
                point: Endpoint::Start,
                obstacle: 1,
                on_boundary: false,
                ..
            }
        ),
        "{e}"
    );
    names(&e, 1, &["start [1, 1] lies inside obstacle 1"]);
    let text = with_obstacles(
        &HEAD.replace("goal = [19, 19]", "goal = [11, 10]"),
        &obstacles[..1],
    );
    let e = refuse(&text);
    assert!(
        matches!(
            e.kind,
            MapErrorKind::PointInObstacle {
                point: Endpoint::Goal,
                obstacle: 0,
                on_boundary: true,
                ..
            }
        ),
        "{e}"
    );
    names(&e, 2, &["goal [11, 10] lies on the boundary of obstacle 0"]);
}

/// A robot of radius 1.5 and the square [12, 15] × [8, 12] as obstacle 0; `start` on
/// line 2.
fn grown_square_with_start(start: &str) -> String {
    with_obstacles(
        &format!("robot_radius = 1.5\n{}", HEAD.replace("[1, 1]", start)),
        &["[[12, 8], [15, 8], [15, 12], [12, 12]]"],
    )
}

#[test]
fn start_inside_obstacle_as_given_says_nothing_of_growing() {
    let e = refuse(&grown_square_with_start("[13, 10]"));
    assert_eq!(
        e.kind,
        MapErrorKind::PointInObstacle {
            point: Endpoint::Start,
            at: pt(13.0, 10.0),
            obstacle: 0,
            sources: vec![0],
            on_boundary: false,
            radius: 1.5,
            clearance: None,
        }
    );
    names(&e, 2, &["start [13, 10] lies inside obstacle 0"]);
    assert!(!e.to_string().contains("grown"), "{e}");
}

#[test]
fn start_inside_obstacle_only_once_grown_says_by_how_much() {
    let e = refuse(&grown_square_with_start("[11, 10]"));
    assert_eq!(
        e.kind,
        MapErrorKind::PointInObstacle {
            point: Endpoint::Start,
            at: pt(11.0, 10.0),
            obstacle: 0,
            sources: vec![0],
            on_boundary: false,
            radius: 1.5,
            clearance: Some(1.0),
        }
    );
    names(
        &e,
        2,
        &[
            "start [11, 10] lies inside obstacle 0 once grown by the robot radius 1.5: \
           it is 1 from the obstacle as given, closer than the radius by 0.5",
        ],
    );
    // Off the corner: the distance is to the corner (12, 8), sqrt(0.5) ≈ 0.71.
    let e = refuse(&grown_square_with_start("[11.5, 7.5]"));
    let MapErrorKind::PointInObstacle { clearance, .. } = e.kind else {
        panic!("{e}");
    };
    assert_eq!(clearance, Some(0.5f64.sqrt()));
    // Clear of the grown obstacle: accepted.
    ok(&grown_square_with_start("[10.4, 10]"));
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

#[test]
fn refuses_start_or_goal_in_filled_hole() {
    let e = refuse(&frame(&HEAD.replace("start = [1, 1]", "start = [10, 10]")));
    assert!(
        matches!(&e.kind, MapErrorKind::PointInHole { point: Endpoint::Start, obstacle: 0, sources, .. } if sources == &vec![0, 1, 2, 3]),
        "{e}"
    );
    names(
        &e,
        1,
        &[
            "start [10, 10] lies in free space enclosed by obstacle 0 (merged from obstacles 0, 1, 2, 3)",
        ],
    );
}

#[test]
fn refuses_start_in_pocket_closed_by_growing() {
    // A C-shaped frame whose mouth (2 wide) closes when grown by 1.2; the room inside
    // stays free space, enclosed.
    let c = "[[4, 4], [12, 4], [12, 12], [4, 12], [4, 9], [5, 9], [5, 11], [11, 11], [11, 5], [5, 5], [5, 7], [4, 7]]";
    let head = format!(
        "robot_radius = 1.2\n{}",
        HEAD.replace("start = [1, 1]", "start = [8, 8]")
    );
    let e = refuse(&with_obstacles(&head, &[c]));
    assert!(
        matches!(&e.kind, MapErrorKind::PointInHole { point: Endpoint::Start, obstacle: 0, sources, .. } if sources == &vec![0]),
        "{e}"
    );
    names(
        &e,
        2,
        &["start [8, 8] lies in free space enclosed by obstacle 0"],
    );
    // Elsewhere the same map loads, with a note.
    let head = format!("robot_radius = 1.2\n{HEAD}");
    let loaded = ok(&with_obstacles(&head, &[c]));
    assert!(
        matches!(&loaded.notes[..], [n] if matches!(n.kind, NoteKind::HolesFilled { holes: 1, .. }))
    );
}

// ---------------------------------------------------------------------------------
// Refusals: pinned links.

#[test]
fn refuses_pinned_link_with_loose_end() {
    let text = format!(
        "{}[[pinned_link]]\nfrom = [5, 5]\nto = [10, 10]\n",
        with_obstacles(HEAD, &["[[5, 5], [7, 5], [7, 7], [5, 7]]"])
    );
    let e = refuse(&text);
    assert!(
        matches!(
            e.kind,
            MapErrorKind::PinnedLink {
                link: 0,
                problem: PinnedLinkProblem::LooseEnd { end: 1 },
                ..
            }
        ),
        "{e}"
    );
    names(&e, 11, &["pinned link 0", "`to` end"]);
}

#[test]
fn refuses_pinned_link_cutting_obstacle() {
    let text = format!(
        "{}[[pinned_link]]\nfrom = [12, 12]\nto = [5, 5]\n",
        with_obstacles(
            HEAD,
            &[
                "[[5, 5], [7, 5], [7, 7], [5, 7]]",
                "[[12, 12], [14, 12], [14, 14]]"
            ]
        )
    );
    let e = refuse(&text);
    assert!(
        matches!(
            &e.kind,
            MapErrorKind::PinnedLink { link: 0, problem: PinnedLinkProblem::CutsObstacle { obstacle: 0 }, cut_sources }
                if cut_sources == &vec![0]
        ),
        "{e}"
    );
    names(&e, 11, &["pinned link 0", "cuts obstacle 0"]);
}

#[test]
fn refuses_crossing_pinned_links() {
    let obstacles = with_obstacles(
        HEAD,
        &[
            "[[5, 5], [7, 5], [7, 7], [5, 7]]",
            "[[12, 12], [14, 12], [14, 14], [12, 14]]",
        ],
    );
    // 7,5 -> 12,14 and 7,7 -> 14,12 cross between the two squares.
    let text = format!(
        "{obstacles}[[pinned_link]]\nfrom = [7, 5]\nto = [12, 14]\n\n[[pinned_link]]\nfrom = [7, 7]\nto = [14, 12]\n"
    );
    let e = refuse(&text);
    assert!(
        matches!(
            e.kind,
            MapErrorKind::PinnedLink {
                link: 1,
                problem: PinnedLinkProblem::Crosses { other: 0 },
                ..
            }
        ),
        "{e}"
    );
    names(&e, 15, &["pinned link 1", "crosses pinned link 0"]);
}

// ---------------------------------------------------------------------------------
// Repairs.

#[test]
fn drops_repeated_vertices_with_note() {
    let text = with_obstacles(HEAD, &["[[5, 5], [8, 5], [8, 5], [8, 8], [5, 5]]"]);
    let loaded = ok(&text);
    assert_eq!(loaded.map.obstacles()[0].polygon.len(), 3);
    assert_eq!(loaded.notes.len(), 1);
    let note = &loaded.notes[0];
    assert_eq!(
        note.kind,
        NoteKind::RepeatedVertices {
            obstacle: 0,
            vertices: vec![2, 4]
        }
    );
    assert_eq!(note.line, Some(8));
    let msg = note.to_string();
    assert!(
        msg.starts_with("t.toml:8: note: obstacle 0: dropped repeated vertices 2, 4"),
        "{msg}"
    );
}

#[test]
fn drops_collinear_vertices_with_note() {
    let text = with_obstacles(HEAD, &["[[5, 5], [6, 5], [8, 5], [8, 8], [5, 8], [5, 6]]"]);
    let loaded = ok(&text);
    assert_eq!(loaded.map.obstacles()[0].polygon.len(), 4);
    assert_eq!(loaded.notes.len(), 1);
    assert_eq!(
        loaded.notes[0].kind,
        NoteKind::CollinearVertices {
            obstacle: 0,
            vertices: vec![1, 5]
        }
    );
    let msg = loaded.notes[0].to_string();
    assert!(
        msg.starts_with("t.toml:8: note: obstacle 0: dropped collinear vertices 1, 5"),
        "{msg}"
    );
}

#[test]
fn merges_overlapping_obstacles_with_note() {
    let text = with_obstacles(
        HEAD,
        &[
            "[[15, 15], [17, 15], [17, 17]]",       // 0: alone
            "[[5, 5], [8, 5], [8, 8], [5, 8]]",     // 1
            "[[10, 2], [12, 2], [12, 4]]",          // 2: alone
            "[[7, 7], [10, 7], [10, 10], [7, 10]]", // 3: overlaps 1
        ],
    );
    let loaded = ok(&text);
    let map = &loaded.map;
    assert_eq!(map.obstacles().len(), 3);
    assert_eq!(map.obstacles()[0].sources, vec![0]);
    assert_eq!(map.obstacles()[1].sources, vec![1, 3]);
    assert_eq!(map.obstacles()[2].sources, vec![2]);
    // Untouched obstacles keep their exact coordinates.
    assert_eq!(
        map.obstacles()[0].polygon,
        Polygon::new(vec![pt(15.0, 15.0), pt(17.0, 15.0), pt(17.0, 17.0)]).unwrap()
    );
    let merged = &map.obstacles()[1].polygon;
    assert_eq!(merged.len(), 8);
    assert!((merged.area() - 17.0).abs() < 1e-6);
    assert!(!merged.is_convex());
    let notes: Vec<_> = loaded
        .notes
        .iter()
        .filter(|n| matches!(n.kind, NoteKind::Merged { .. }))
        .collect();
    assert_eq!(notes.len(), 1);
    assert_eq!(
        notes[0].kind,
        NoteKind::Merged {
            sources: vec![1, 3],
            after_growing: false
        }
    );
    assert_eq!(notes[0].line, Some(9));
    assert!(
        notes[0]
            .to_string()
            .starts_with("t.toml:9: note: merged obstacles 1, 3 into one"),
        "{}",
        notes[0]
    );
}

#[test]
fn merges_touching_obstacles() {
    // Corner to corner, and edge to edge.
    let text = with_obstacles(
        HEAD,
        &[
            "[[5, 5], [7, 5], [7, 7], [5, 7]]",
            "[[7, 7], [9, 7], [9, 9], [7, 9]]",
        ],
    );
    let loaded = ok(&text);
    assert_eq!(loaded.map.obstacles().len(), 1);
    assert_eq!(loaded.map.obstacles()[0].sources, vec![0, 1]);
    let area = loaded.map.obstacles()[0].polygon.area();
    assert!((8.0..8.0 + 1e-6).contains(&area), "{area}");
    let text = with_obstacles(
        HEAD,
        &[
            "[[5, 5], [7, 5], [7, 7], [5, 7]]",
            "[[7, 6], [9, 6], [9, 9], [7, 9]]",
        ],
    );
    let loaded = ok(&text);
    assert_eq!(loaded.map.obstacles().len(), 1);
    assert!((loaded.map.obstacles()[0].polygon.area() - 10.0).abs() < 1e-6);
}

#[test]
fn merges_after_growing_with_note() {
    let text = with_obstacles(
        &format!("robot_radius = 0.6\n{HEAD}"),
        &[
            "[[5, 5], [8, 5], [8, 8], [5, 8]]",
            "[[9, 5], [12, 5], [12, 8], [9, 8]]",
        ],
    );
    let loaded = ok(&text);
    assert_eq!(loaded.map.obstacles().len(), 1);
    assert_eq!(
        loaded
            .notes
            .iter()
            .map(|n| n.kind.clone())
            .collect::<Vec<_>>(),
        vec![NoteKind::Merged {
            sources: vec![0, 1],
            after_growing: true
        }]
    );
    assert!(
        loaded.notes[0]
            .to_string()
            .contains("once grown by the robot radius")
    );
}

#[test]
fn fills_holes_with_note() {
    let loaded = ok(&frame(HEAD));
    assert_eq!(loaded.map.obstacles().len(), 1);
    let o = &loaded.map.obstacles()[0];
    assert_eq!(o.sources, vec![0, 1, 2, 3]);
    assert!((o.polygon.area() - 64.0).abs() < 1e-6);
    assert_eq!(o.polygon.locate(pt(10.0, 10.0)), Location::Inside);
    let hole = loaded
        .notes
        .iter()
        .find(|n| matches!(n.kind, NoteKind::HolesFilled { .. }))
        .unwrap();
    assert!(
        matches!(&hole.kind, NoteKind::HolesFilled { holes: 1, area, .. } if (area - 16.0).abs() < 1e-6)
    );
    assert_eq!(hole.line, Some(7));
    assert!(
        hole.to_string().contains(
            "obstacle 0 (merged from obstacles 0, 1, 2, 3): filled 1 enclosed free space"
        )
    );
}

// ---------------------------------------------------------------------------------
// The repository's maps.

#[test]
fn concave_map_loads() {
    let loaded = ok(&repo_map("concave.toml"));
    assert!(loaded.notes.is_empty(), "{:?}", loaded.notes);
    assert!(
        loaded
            .map
            .obstacles()
            .iter()
            .filter(|o| !o.polygon.is_convex())
            .count()
            >= 3
    );
}

#[test]
fn merge_map_merges_two_obstacles() {
    let loaded = ok(&repo_map("merge.toml"));
    assert!(loaded.map.robot_radius() > 0.0);
    let merged: Vec<_> = loaded
        .notes
        .iter()
        .filter(|n| matches!(n.kind, NoteKind::Merged { .. }))
        .collect();
    assert_eq!(merged.len(), 1);
    assert!(
        matches!(&merged[0].kind, NoteKind::Merged { after_growing: true, sources } if sources.len() == 2)
    );
}

#[test]
fn random_200_map_is_the_generators() {
    let text = repo_map("random-200.toml");
    let loaded = ok(&text);
    assert!(loaded.notes.is_empty());
    assert_eq!(loaded.map.obstacles().len(), 200);
    let spec = MapSpec::from_toml_str(&text, "random-200.toml").unwrap();
    let seed: u64 = text
        .lines()
        .find_map(|l| l.split("--seed ").nth(1))
        .and_then(|rest| rest.split_whitespace().next())
        .and_then(|s| s.parse().ok())
        .unwrap();
    let regenerated = generate(&GenerateOptions {
        obstacles: 200,
        seed,
        ..Default::default()
    })
    .unwrap();
    assert_eq!(spec, regenerated);
}

// ---------------------------------------------------------------------------------
// Big maps.

/// A simple comb-like ring of about `n` vertices: a disk with a wavy boundary.
fn wavy_ring(n: usize, cx: f64, cy: f64, r: f64) -> Vec<Point> {
    (0..n)
        .map(|i| {
            let t = i as f64 / n as f64 * std::f64::consts::TAU;
            let rr = r * (1.0 + 0.05 * ((i % 2) as f64));
            pt(cx + rr * t.cos(), cy + rr * t.sin())
        })
        .collect()
}

fn big_spec(ring: Vec<Point>) -> MapSpec {
    MapSpec {
        name: None,
        start: pt(1.0, 1.0),
        goal: pt(199.0, 199.0),
        robot_radius: 0.0,
        bounds: rcpso_geometry::Bounds {
            min: pt(0.0, 0.0),
            max: pt(200.0, 200.0),
        },
        obstacles: vec![ring],
        pinned_links: vec![],
    }
}

/// Guards that a 20,000-vertex obstacle keeps every vertex through validation, that a
/// concave one grown by a radius goes through one union, and that a self-intersection
/// among 20,000 vertices is found. How fast: the `load` criterion bench (timing goes in
/// benches, never in tests).
#[test]
fn big_obstacles_validate() {
    let spec = big_spec(wavy_ring(20_000, 100.0, 100.0, 80.0));
    let loaded = Map::from_spec(&spec, "big", &MapOptions::default()).unwrap();
    assert_eq!(loaded.map.obstacles()[0].polygon.len(), 20_000);
    // Grown by a radius: a concave obstacle, so one union through the boolean
    // library (slow in debug builds: a smaller one there).
    let n = if cfg!(debug_assertions) {
        2_000
    } else {
        20_000
    };
    let smooth: Vec<Point> = (0..n)
        .map(|i| {
            let t = i as f64 / n as f64 * std::f64::consts::TAU;
            let rr = 80.0 * (1.0 + 0.1 * (50.0 * t).sin());
            pt(100.0 + rr * t.cos(), 100.0 + rr * t.sin())
        })
        .collect();
    let mut grown_spec = big_spec(smooth);
    grown_spec.robot_radius = 1.0;
    let grown = Map::from_spec(&grown_spec, "big", &MapOptions::default()).unwrap();
    assert!(!grown.map.obstacles()[0].polygon.is_convex());
    // And a self-intersecting one is found.
    let mut ring = wavy_ring(20_000, 100.0, 100.0, 80.0);
    ring.swap(5_000, 15_000);
    let e = Map::from_spec(&big_spec(ring), "big", &MapOptions::default()).unwrap_err();
    assert!(
        matches!(e.kind, MapErrorKind::SelfIntersecting { obstacle: 0, .. }),
        "{e}"
    );
}

#[test]
fn generated_thousand_obstacles_load() {
    let spec = generate(&GenerateOptions {
        obstacles: 1000,
        seed: 1,
        ..Default::default()
    })
    .unwrap();
    let loaded = Map::from_spec(&spec, "gen", &MapOptions::default()).unwrap();
    assert_eq!(loaded.map.obstacles().len(), 1000);
    assert!(loaded.notes.is_empty());
}

// ---------------------------------------------------------------------------------
// Property tests (256 cases by default; set PROPTEST_CASES for more).

/// Distance from `p` to the closed polygon (0 inside).
fn distance_to_polygon(poly: &Polygon, p: Point) -> f64 {
    if poly.locate(p) != Location::Outside {
        return 0.0;
    }
    poly.edges()
        .map(|(a, b)| segment_distance(a, b, p))
        .fold(f64::INFINITY, f64::min)
}

fn segment_distance(a: Point, b: Point, p: Point) -> f64 {
    let d = b - a;
    let t = ((p - a).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
    (a + d * t - p).norm()
}

/// A random star-shaped (so simple) polygon around the origin, often concave.
fn star_polygon() -> impl Strategy<Value = Polygon> {
    (
        3usize..12,
        prop::collection::vec((0.0f64..1.0, 0.3f64..1.0), 12),
        0.0f64..1.0,
    )
        .prop_map(|(n, params, concave)| {
            let mut angles: Vec<f64> = params[..n].iter().map(|&(a, _)| a).collect();
            angles.sort_by(f64::total_cmp);
            let vs: Vec<Point> = (0..n)
                .map(|i| {
                    // Spread the angles so that none coincide.
                    let t = (i as f64 + 0.8 * angles[i]) / n as f64 * std::f64::consts::TAU;
                    let r = if concave < 0.5 {
                        10.0
                    } else {
                        10.0 * params[i].1
                    };
                    pt(r * t.cos(), r * t.sin())
                })
                .collect();
            Polygon::new(vs).unwrap()
        })
}

proptest! {
    #[test]
    fn growing_contains_the_exact_grown_shape(
        poly in star_polygon(),
        r in 0.01f64..4.0,
        segments in 2usize..9,
        samples in prop::collection::vec((0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0), 40),
    ) {
        let options = GrowOptions { arc_segments: segments };
        let grown = match grow(&poly, r, &options) {
            Ok(g) => g.polygon,
            Err(e) => return Err(TestCaseError::fail(format!("{e}"))),
        };
        prop_assert!(rcpso_geometry::polygon::signed_area(grown.vertices()) > 0.0);
        let n = poly.len();
        for &(e, t, angle, dist) in &samples {
            // A point on the boundary, pushed out by at most r in any direction.
            let i = ((e * n as f64) as usize).min(n - 1);
            let a = poly.vertex(i);
            let b = poly.vertex(i + 1);
            let on = a + (b - a) * t;
            let phi = angle * std::f64::consts::TAU;
            let q = on + rcpso_geometry::Vector::new(phi.cos(), phi.sin()) * (dist * r);
            prop_assert!(grown.locate(q) != Location::Outside, "{q:?} within {r} of the obstacle is outside the grown one");
            // Exactly at distance r from a vertex, along the bisector of its normals too.
            let at_vertex = a + rcpso_geometry::Vector::new(phi.cos(), phi.sin()) * r;
            prop_assert!(grown.locate(at_vertex) != Location::Outside);
        }
        // No grown vertex is further than the overshoot bound.
        let scale = poly.vertices().iter().fold(0.0f64, |m, p| m.max(p.x.abs()).max(p.y.abs()));
        let bound = options.max_distance(r, scale);
        for &v in grown.vertices() {
            let d = distance_to_polygon(&poly, v);
            prop_assert!(d <= bound, "vertex {v:?} at distance {d} > bound {bound}");
        }
    }

    #[test]
    fn generated_maps_are_valid(obstacles in 0usize..80, seed in any::<u64>(), share in 0.0f64..=1.0, size in 10.0f64..1000.0) {
        let options = GenerateOptions { obstacles, seed, size, concave_share: share };
        let spec = generate(&options).unwrap();
        prop_assert_eq!(spec.obstacles.len(), obstacles);
        let loaded = Map::from_spec(&spec, "gen", &MapOptions::default());
        let loaded = match loaded { Ok(l) => l, Err(e) => return Err(TestCaseError::fail(e.to_string())) };
        // No repairs: no dropped vertex, no merge (so the obstacles are disjoint).
        prop_assert!(loaded.notes.is_empty(), "{:?}", loaded.notes);
        let map = loaded.map;
        prop_assert_eq!(map.obstacles().len(), obstacles);
        for o in map.obstacles() {
            for &v in o.polygon.vertices() {
                prop_assert!(map.bounds().contains_strictly(v));
            }
            prop_assert_eq!(o.polygon.locate(map.start()), Location::Outside);
            prop_assert_eq!(o.polygon.locate(map.goal()), Location::Outside);
        }
        // Disjoint, checked independently on bounding boxes plus exact edge tests.
        for (i, a) in map.obstacles().iter().enumerate() {
            for b in &map.obstacles()[i + 1..] {
                let (ba, bb) = (a.polygon.bounds(), b.polygon.bounds());
                if ba.max.x < bb.min.x || bb.max.x < ba.min.x || ba.max.y < bb.min.y || bb.max.y < ba.min.y {
                    continue;
                }
                for (p0, p1) in a.polygon.edges() {
                    for (q0, q1) in b.polygon.edges() {
                        prop_assert_eq!(
                            rcpso_geometry::predicates::segment_contact(p0, p1, q0, q1),
                            rcpso_geometry::predicates::SegmentContact::Disjoint
                        );
                    }
                }
            }
        }
        // The TOML text reads back as the same spec.
        let text = generate_toml(&options).unwrap();
        prop_assert_eq!(MapSpec::from_toml_str(&text, "gen.toml").unwrap(), spec);
    }

    #[test]
    fn no_input_makes_parsing_panic(
        edits in prop::collection::vec((any::<prop::sample::Index>(), 0u8..4, prop::sample::select(vec![
            "", "[", "]", ",", "=", "\n", "\"", "nan", "inf", "-inf", "1e309", "-", "0", "1.5", "[[obstacle]]\n",
            "vertices = ", "[[0, 0], [0, 0], [0, 0]]", "[[pinned_link]]\nfrom = [0, 0]\nto = [0, 0]\n",
            "robot_radius = ", "1e12", "-1", "#", "[bounds]", "max", "min", "{", "}", "'", "\u{0}", "é",
        ])), 0..8),
        radius in prop::sample::select(vec!["0", "0.5", "3", "1e-300", "-0.0", "40"]),
    ) {
        let base = format!(
            "start = [1, 1]\ngoal = [19, 19]\nrobot_radius = {radius}\n\n[bounds]\nmin = [0, 0]\nmax = [20, 20]\n\n\
             [[obstacle]]\nvertices = [[5, 5], [8, 5], [8, 8], [5, 8]]\n\n\
             [[obstacle]]\nvertices = [[8, 8], [10, 9], [9, 12], [7, 10], [7, 7]]\n\n\
             [[obstacle]]\nvertices = [[12, 2], [18, 2], [18, 8], [16, 8], [16, 4], [14, 4], [14, 8], [12, 8]]\n\n\
             [[pinned_link]]\nfrom = [5, 5]\nto = [0, 5]\n"
        );
        let mut text: Vec<char> = base.chars().collect();
        for (at, op, token) in edits {
            let i = at.index(text.len() + 1);
            match op {
                0 => { text.splice(i..i, token.chars()); }
                1 => { if i < text.len() { text.remove(i); } }
                2 => { let end = (i + token.len()).min(text.len()); text.splice(i..end, token.chars()); }
                _ => { let end = (i + 5).min(text.len()); text.drain(i..end); }
            }
        }
        let text: String = text.into_iter().collect();
        // Whatever happens, no panic; an error names the file.
        if let Err(e) = Map::from_toml_str(&text, "fuzz.toml", &MapOptions::default()) {
            prop_assert!(e.to_string().starts_with("fuzz.toml"));
        }
    }
}

#[test]
fn pinned_links_survive_loading() {
    let text = format!(
        "{}[[pinned_link]]\nfrom = [5, 5]\nto = [0, 5]\n",
        with_obstacles(HEAD, &["[[5, 5], [7, 5], [7, 7], [5, 7]]"])
    );
    let map = ok(&text).map;
    assert_eq!(
        map.pinned_links(),
        vec![PinnedLink {
            from: pt(5.0, 5.0),
            to: pt(0.0, 5.0)
        }]
    );
}

#[test]
fn a_boundary_that_turns_back_is_refused_not_trimmed() {
    // A zero-width antenna (50,50) -> (50,99) -> (50,50): dropping it would delete a wall.
    let text = "start = [5, 95]\ngoal = [95, 95]\n[bounds]\nmin = [0, 0]\nmax = [100, 100]\n\
                [[obstacle]]\nvertices = [[10, 10], [90, 10], [90, 50], [50, 50], [50, 99], [50, 50], [10, 50]]\n";
    let err = Map::from_toml_str(text, "antenna.toml", &Default::default()).unwrap_err();
    assert!(
        matches!(err.kind, MapErrorKind::SelfIntersecting { obstacle: 0, .. }),
        "{err}"
    );
    let message = err.to_string();
    assert!(message.contains("antenna.toml:7"), "{message}");
    assert!(message.contains("obstacle 0"), "{message}");
    // Back-tracking along an edge is the same.
    let text = "start = [5, 95]\ngoal = [95, 95]\n[bounds]\nmin = [0, 0]\nmax = [100, 100]\n\
                [[obstacle]]\nvertices = [[10, 10], [50, 10], [30, 10], [30, 30]]\n";
    let err = Map::from_toml_str(text, "back.toml", &Default::default()).unwrap_err();
    assert!(
        matches!(err.kind, MapErrorKind::SelfIntersecting { .. }),
        "{err}"
    );
}

#[test]
fn with_endpoints_checks_as_the_loader_does() {
    let map = ok(&grown_square_with_start("[1, 1]")).map;
    let moved = map.with_endpoints(pt(2.0, 3.0), pt(18.0, 17.0)).unwrap();
    assert_eq!(
        (moved.start(), moved.goal()),
        (pt(2.0, 3.0), pt(18.0, 17.0))
    );
    assert_eq!(moved.obstacles(), map.obstacles());
    assert_eq!(moved.bounds(), map.bounds());
    assert_ne!(moved, map);
    // The same refusal as loading a file with that start, without the line.
    let e = map.with_endpoints(pt(11.0, 10.0), map.goal()).unwrap_err();
    let loaded = refuse(&grown_square_with_start("[11, 10]"));
    assert_eq!(e.kind, loaded.kind);
    assert_eq!((e.file.as_str(), e.line), (FILE, None));
    let e = map.with_endpoints(map.start(), pt(21.0, 1.0)).unwrap_err();
    assert_eq!(
        e.kind,
        MapErrorKind::PointOutside {
            point: Endpoint::Goal,
            at: pt(21.0, 1.0)
        }
    );
    let e = map
        .with_endpoints(pt(f64::NAN, 1.0), map.goal())
        .unwrap_err();
    let nan_start = |k: &MapErrorKind| matches!(k, MapErrorKind::NotFinite { place: Place::Start, value } if value.is_nan());
    assert!(nan_start(&e.kind), "{e}");
}
