use super::*;

/// The format description's example: a square split into two triangles.
const SQUARE_V2: &str = "mesh\n2\n4 2\n0.0 0.0 2 0 -1\n1.5 0.0 3 0 1 -1\n1.5 1.5 2 1 -1\n0.0 1.5 3 -1 1 0\n3 0 1 3 -1 -1 1\n3 1 2 3 0 -1 -1\n";

/// The same square in version 3 (ids from 1), counter-clockwise, with a
/// non-traversable triangle fanned from a centre point.
const SQUARE_V3: &str = "mesh\n3\n5 4\n0 0\n10 0\n10 10\n0 10\n5 5\n0 3 1 2 5 -4 0 2\n1 3 2 3 5 -1 0 3\n1 3 3 4 5 2 0 4\n1 3 4 1 5 3 0 -1\n";

#[test]
fn version_2_example() {
    let m = parse_mesh(SQUARE_V2).unwrap();
    assert_eq!(
        (m.version(), m.vertices().len(), m.polygons().len()),
        (2, 4, 2)
    );
    let p0 = &m.polygons()[0];
    assert_eq!(p0.vertices(), &[0, 1, 3]);
    // Across 1 → 3 (the diagonal) lies polygon 1.
    assert_eq!(
        p0.neighbours(),
        &[Neighbour::None, Neighbour::Open(1), Neighbour::None]
    );
    assert!(p0.traversable());
    assert_eq!(m.vertex_polygons()[3], vec![None, Some(1), Some(0)]);
    assert_eq!(m.polygon_points(1)[1], Point::new(1.5, 1.5));
}

#[test]
fn version_3_flags_and_signed_neighbours() {
    let m = parse_mesh(SQUARE_V3).unwrap();
    assert_eq!(m.version(), 3);
    assert!(m.vertex_polygons().is_empty());
    let p = m.polygons();
    assert!(!p[0].traversable() && p[1].traversable());
    assert_eq!(p[0].vertices(), &[0, 1, 4]);
    // File: -4 0 2 across (5→1), (1→2), (2→5); ours across (1→2), (2→5), (5→1).
    assert_eq!(
        p[0].neighbours(),
        &[Neighbour::None, Neighbour::Open(1), Neighbour::Closed(3)]
    );
}

#[test]
fn whitespace_insensitive() {
    let flat = SQUARE_V2.replace('\n', " ");
    assert_eq!(parse_mesh(&flat).unwrap(), parse_mesh(SQUARE_V2).unwrap());
}

fn err(text: &str) -> String {
    parse_mesh(text).unwrap_err().to_string()
}

#[test]
fn refusals_name_line_polygon_and_edge() {
    assert!(err("").contains("line 1: expected the header"));
    assert!(err("mesh\n4\n").contains("line 2: expected the version"));
    assert!(err("mesh\n2\n4 2\n0 0 2 0 -1\n").contains("vertex 1's x coordinate, found the end"));
    assert!(
        err(&SQUARE_V2.replace("3 0 1 3 -1", "3 0 1 7 -1"))
            .contains("line 8: expected a vertex index (0 to 3) of polygon 0, found 7")
    );
    assert!(
        err(&SQUARE_V2.replace("3 1 2 3 0", "2 1 2 3 0")).contains("vertex count (at least 3)")
    );
    assert!(err(&format!("{SQUARE_V2}1")).contains("line 10: text after"));
    assert!(
        err(&SQUARE_V2.replace("0.0 1.5 3", "0.0 inf 3"))
            .contains("finite y coordinate for vertex 3")
    );
    // Clockwise: reverse polygon 0.
    let cw = SQUARE_V2.replace("3 0 1 3 -1 -1 1", "3 3 1 0 1 -1 -1");
    assert!(
        err(&cw).contains("polygon 0 (line 8): its vertices are clockwise"),
        "{}",
        err(&cw)
    );
    // Asymmetric: polygon 1 no longer lists polygon 0 across the diagonal.
    let asym = SQUARE_V2.replace("3 1 2 3 0 -1 -1", "3 1 2 3 -1 -1 -1");
    assert!(
        err(&asym).contains("polygon 0 (line 8), edge 1 → 3: polygon 1 is across, but lists None"),
        "{}",
        err(&asym)
    );
    assert!(err(&SQUARE_V3.replace("0 3 1 2 5", "2 3 1 2 5")).contains("traversable flag"));
    assert!(err(&SQUARE_V3.replace("-4 0 2", "-5 0 2")).contains("found -5"));
}

#[test]
fn convexity_is_exact() {
    let pts: Vec<Point> = [
        (0.0, 0.0),
        (2.0, 0.0),
        (2.0, 2.0),
        (1.0, 0.5),
        (0.0, 2.0),
        (1.0, 0.0),
    ]
    .iter()
    .map(|&(x, y)| Point::new(x, y))
    .collect();
    assert_eq!(convex(&pts, &[0, 1, 2, 4]), Ok(()));
    // A collinear vertex going forward is fine; going back (a spike) is not.
    assert_eq!(convex(&pts, &[0, 5, 1, 2, 4]), Ok(()));
    assert_eq!(
        convex(&pts, &[0, 1, 5, 2, 4]),
        Err(ShapeProblem::NotConvex(1))
    );
    assert_eq!(
        convex(&pts, &[0, 1, 2, 3, 4]),
        Err(ShapeProblem::NotConvex(3))
    );
    assert_eq!(convex(&pts, &[0, 5, 1]), Err(ShapeProblem::Degenerate));
    assert_eq!(
        convex(&pts, &[0, 0, 1]),
        Err(ShapeProblem::RepeatedPoint(0, 0))
    );
    // A pentagram turns left everywhere but winds twice.
    let star: Vec<Point> = (0..5)
        .map(|i| {
            let a = std::f64::consts::TAU * f64::from(i) * 2.0 / 5.0;
            Point::new(a.cos(), a.sin())
        })
        .collect();
    assert_eq!(
        convex(&star, &[0, 1, 2, 3, 4]),
        Err(ShapeProblem::NotConvex(0))
    );
}
