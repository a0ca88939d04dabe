//! Map files: what the loader refuses, and how it says so.

use super::*;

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

#[test]
fn refuses_tiny_nonzero_numbers_but_not_zero() {
    // A vertex 1e-300 right of the wall x = 0: differences of such numbers multiply
    // into f64's subnormal range, where the exact predicates stop being exact.
    for tiny in ["1e-300", "5e-324", "-1e-101"] {
        let text = with_obstacles(HEAD, &[&format!("[[{tiny}, 5], [8, 5], [8, 8]]")]);
        let e = refuse(&text);
        assert!(
            matches!(
                e.kind,
                MapErrorKind::TooSmall {
                    place: Place::Vertex {
                        obstacle: 0,
                        vertex: 0
                    },
                    ..
                }
            ),
            "{e}"
        );
        names(&e, 8, &["obstacle 0", "vertex 0", "too small", "1e-100"]);
    }
    let e = refuse(&HEAD.replace("start = [1, 1]", "start = [1, 1e-200]"));
    assert!(
        matches!(
            e.kind,
            MapErrorKind::TooSmall {
                place: Place::Start,
                ..
            }
        ),
        "{e}"
    );
    // 0, -0 and 1e-100 itself are fine.
    ok(&with_obstacles(
        &HEAD.replace("start = [1, 1]", "start = [-0.0, 1e-100]"),
        &["[[5, 5], [8, 5], [8, 8]]"],
    ));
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
/// With the robot radius 1.5 the walls move in by it: the goal is [18, 18].
fn grown_square_with_start(start: &str) -> String {
    with_obstacles(
        &format!(
            "robot_radius = 1.5\n{}",
            HEAD.replace("[1, 1]", start)
                .replace("[19, 19]", "[18, 18]")
        ),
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
    let head = format!(
        "robot_radius = 1.2\n{}",
        HEAD.replace("[1, 1]", "[2, 2]")
            .replace("[19, 19]", "[18, 18]")
    );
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
    let map = ok(&grown_square_with_start("[2, 2]")).map;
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
    // Inside the walls but closer to one than the radius: said so.
    let e = map.with_endpoints(pt(1.0, 10.0), map.goal()).unwrap_err();
    assert_eq!(
        e.kind,
        MapErrorKind::PointNearWall {
            point: Endpoint::Start,
            at: pt(1.0, 10.0),
            radius: 1.5
        }
    );
    assert_eq!(
        map.bounds().min,
        pt(1.5, 1.5),
        "the walls moved in by the radius"
    );
    let e = map
        .with_endpoints(pt(f64::NAN, 1.0), map.goal())
        .unwrap_err();
    let nan_start = |k: &MapErrorKind| matches!(k, MapErrorKind::NotFinite { place: Place::Start, value } if value.is_nan());
    assert!(nan_start(&e.kind), "{e}");
}
