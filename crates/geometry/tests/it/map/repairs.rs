//! Map files: repairs (repeated and collinear vertices, merging, holes), growing,
//! generated and big maps.

use super::*;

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
        boundary: None,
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
