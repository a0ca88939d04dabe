//! The paper's map (`maps/paper.toml`): the published and reference numbers.

use rcpso_geometry::Point;
use rcpso_graph::{dijkstra_path, exact_corridor, global_shortest_path};

use crate::common::{paper, pt};

/// The reference doc's nine links, in path order and orientation.
pub const NINE: [((f64, f64), (f64, f64)); 9] = [
    ((40., 288.), (238., 311.)),
    ((66., 288.), (238., 311.)),
    ((115., 275.), (238., 311.)),
    ((170., 245.), (212., 248.)),
    ((212., 248.), (170., 170.)),
    ((234., 190.), (170., 170.)),
    ((234., 190.), (210., 170.)),
    ((183., 106.), (234., 111.)),
    ((183., 45.), (296., 111.)),
];

fn nine_links() -> Vec<(Point, Point)> {
    NINE.iter()
        .map(|&((a, b), (c, d))| (pt(a, b), pt(c, d)))
        .collect()
}

#[test]
fn dijkstra_507_692_through_nine_links() {
    let (map, dec) = paper();
    let path = dijkstra_path(&dec, map.start(), map.goal()).unwrap();
    assert!(
        (path.length - 507.692).abs() < 1e-3,
        "length {}",
        path.length
    );
    assert!(
        (path.length - 507.6919).abs() < 1e-4,
        "length {}",
        path.length
    );
    assert_eq!(path.corridor.links, nine_links());
    assert_eq!(path.points.len(), 11);
    assert!((path.corridor.midpoint_length() - path.length).abs() < 1e-9);
}

#[test]
fn exact_439_0011() {
    let (map, dec) = paper();
    let path = dijkstra_path(&dec, map.start(), map.goal()).unwrap();
    let opt = exact_corridor(&path.corridor).unwrap();
    assert!(
        (opt.length - 439.0011).abs() < 5e-4,
        "length {}",
        opt.length
    );
    let reference = [
        0.23545, 0.14151, 0.01802, 0.0, 0.52153, 0.46429, 1.0, 1.0, 0.66183,
    ];
    for (i, (&got, &want)) in opt.p.iter().zip(&reference).enumerate() {
        assert!(
            (got - want).abs() < 1e-4,
            "p[{i}] = {got}, reference {want}"
        );
    }
    let at_reference = path.corridor.length_at(&reference).unwrap();
    assert!(opt.length <= at_reference + 1e-9);
    assert!((at_reference - 439.0011).abs() < 5e-4);
}

#[test]
fn global_437_7698() {
    let (map, dec) = paper();
    let path = global_shortest_path(&dec, map.start(), map.goal()).unwrap();
    assert!(
        (path.length - 437.7698).abs() < 1e-4,
        "length {}",
        path.length
    );
    assert_eq!(
        path.points,
        vec![
            pt(15., 335.),
            pt(66., 288.),
            pt(95., 214.),
            pt(123., 163.),
            pt(315., 35.)
        ]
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
