//! The paper's map (`maps/paper.toml`): the published and reference numbers.
//!
//! The reference values come from `rcpso-reference`. The three tests named after a
//! number are regression tests of that number: each states it itself (the guard) and
//! checks that it agrees with the reference constant.

use rcpso_geometry::Point;
use rcpso_graph::{dijkstra_path, exact_corridor, global_shortest_path};
use rcpso_reference::reconstructed::{
    DIJKSTRA_LENGTH, EXACT_OPTIMUM, EXACT_P, GLOBAL_OPTIMUM, GLOBAL_PATH, NINE_LINKS, TOLERANCE,
};
use rcpso_reference::{Xy, published};

use crate::common::{paper, pt};

fn point([x, y]: Xy) -> Point {
    pt(x, y)
}

/// The reference's nine links, in path order and orientation.
fn nine_links() -> Vec<(Point, Point)> {
    NINE_LINKS
        .iter()
        .map(|&(from, to)| (point(from), point(to)))
        .collect()
}

#[test]
fn dijkstra_507_692_through_nine_links() {
    // Stated here on purpose: this test guards these two numbers.
    let (printed, reconstructed) = (507.692, 507.6919);
    assert_eq!(printed, published::DIJKSTRA);
    assert_eq!(reconstructed, DIJKSTRA_LENGTH);
    let (map, dec) = paper();
    let path = dijkstra_path(&dec, map.start(), map.goal()).unwrap();
    assert!(
        (path.length - printed).abs() < 1e-3,
        "length {}",
        path.length
    );
    assert!(
        (path.length - reconstructed).abs() < 1e-4,
        "length {}",
        path.length
    );
    assert_eq!(path.corridor.links, nine_links());
    assert_eq!(path.points.len(), NINE_LINKS.len() + 2);
    assert!((path.corridor.midpoint_length() - path.length).abs() < 1e-9);
}

#[test]
fn exact_439_0011() {
    // Stated here on purpose: this test guards this number.
    let expected = 439.0011;
    assert_eq!(expected, EXACT_OPTIMUM);
    let (map, dec) = paper();
    let path = dijkstra_path(&dec, map.start(), map.goal()).unwrap();
    let opt = exact_corridor(&path.corridor).unwrap();
    assert!(
        (opt.length - expected).abs() < 1e-4,
        "length {}",
        opt.length
    );
    for (i, (&got, &want)) in opt.p.iter().zip(&EXACT_P).enumerate() {
        assert!(
            (got - want).abs() < 1e-4,
            "p[{i}] = {got}, reference {want}"
        );
    }
    let at_reference = path.corridor.length_at(&EXACT_P).unwrap();
    assert!(opt.length <= at_reference + 1e-9);
    assert!((at_reference - EXACT_OPTIMUM).abs() < TOLERANCE);
}

#[test]
fn global_437_7698() {
    // Stated here on purpose: this test guards this number.
    let expected = 437.7698;
    assert_eq!(expected, GLOBAL_OPTIMUM);
    let (map, dec) = paper();
    let path = global_shortest_path(&dec, map.start(), map.goal()).unwrap();
    assert!(
        (path.length - expected).abs() < 1e-4,
        "length {}",
        path.length
    );
    assert_eq!(
        path.points,
        GLOBAL_PATH.iter().copied().map(point).collect::<Vec<_>>()
    );
    // Its corridor's exact optimum is the path itself.
    let opt = exact_corridor(&path.corridor).unwrap();
    assert!(
        (opt.length - path.length).abs() < 1e-9,
        "{} vs {}: {:?}",
        opt.length,
        path.length,
        path.corridor
    );
}
