//! The paper's map: the published and reference numbers.

use rcpso_geometry::maklink::{Decomposition, decompose};
use rcpso_geometry::{Bounds, PinnedLink, Point, Polygon};
use rcpso_graph::{dijkstra_path, exact_corridor};

pub fn pt(x: f64, y: f64) -> Point {
    Point::new(x, y)
}

fn poly(vs: &[(f64, f64)]) -> Polygon {
    Polygon::new(vs.iter().map(|&(x, y)| pt(x, y)).collect())
}

pub const START: (f64, f64) = (15.0, 335.0);
pub const GOAL: (f64, f64) = (315.0, 35.0);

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

/// The paper map's decomposition with the nine links pinned.
pub fn paper_decomposition() -> Decomposition {
    let obstacles = vec![
        poly(&[(40., 288.), (40., 151.), (66., 151.), (66., 288.)]),
        poly(&[(115., 275.), (95., 214.), (123., 163.), (170., 245.)]),
        poly(&[(90., 106.), (90., 45.), (183., 45.), (183., 106.)]),
        poly(&[(238., 311.), (212., 248.), (274., 268.)]),
        poly(&[
            (258., 205.),
            (234., 190.),
            (234., 111.),
            (296., 111.),
            (296., 137.),
        ]),
        poly(&[(170., 170.), (190., 150.), (210., 170.)]),
    ];
    let bounds = Bounds {
        min: pt(0., 0.),
        max: pt(360., 360.),
    };
    let pinned: Vec<PinnedLink> = NINE
        .iter()
        .map(|&((a, b), (c, d))| PinnedLink {
            from: pt(a, b),
            to: pt(c, d),
        })
        .collect();
    decompose(&bounds, &obstacles, &pinned).expect("the paper map decomposes")
}

fn nine_links() -> Vec<(Point, Point)> {
    NINE.iter()
        .map(|&((a, b), (c, d))| (pt(a, b), pt(c, d)))
        .collect()
}

#[test]
fn dijkstra_507_692_through_nine_links() {
    let dec = paper_decomposition();
    let path = dijkstra_path(&dec, pt(START.0, START.1), pt(GOAL.0, GOAL.1)).unwrap();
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
    let dec = paper_decomposition();
    let path = dijkstra_path(&dec, pt(START.0, START.1), pt(GOAL.0, GOAL.1)).unwrap();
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
    let dec = paper_decomposition();
    let path =
        rcpso_graph::global_shortest_path(&dec, pt(START.0, START.1), pt(GOAL.0, GOAL.1)).unwrap();
    assert!(
        (path.length - 437.7698).abs() < 1e-4,
        "length {}",
        path.length
    );
    assert_eq!(
        path.points,
        vec![
            pt(START.0, START.1),
            pt(66., 288.),
            pt(95., 214.),
            pt(123., 163.),
            pt(GOAL.0, GOAL.1)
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
