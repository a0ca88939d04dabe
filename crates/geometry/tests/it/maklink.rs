//! The MAKLINK decomposition.

use rcpso_geometry::maklink::{Decomposition, decompose};
use rcpso_geometry::polygon::Location;
use rcpso_geometry::{Bounds, LinkKind, PinnedLink, Point, Polygon};

fn pt(x: f64, y: f64) -> Point {
    Point::new(x, y)
}

fn poly(vs: &[(f64, f64)]) -> Polygon {
    Polygon::new(vs.iter().map(|&(x, y)| pt(x, y)).collect())
}

/// The paper's obstacles, in the paper's order.
fn paper_obstacles() -> Vec<Polygon> {
    vec![
        poly(&[(40., 288.), (40., 151.), (66., 151.), (66., 288.)]),
        poly(&[(115., 275.), (95., 214.), (123., 163.), (170., 245.)]),
        poly(&[(90., 106.), (90., 45.), (183., 45.), (183., 106.)]),
        poly(&[(238., 311.), (212., 248.), (274., 268.)]),
        poly(&[(258., 205.), (234., 190.), (234., 111.), (296., 111.), (296., 137.)]),
        poly(&[(170., 170.), (190., 150.), (210., 170.)]),
    ]
}

fn paper_bounds() -> Bounds {
    Bounds {
        min: pt(0., 0.),
        max: pt(360., 360.),
    }
}

/// The nine links of the paper's Dijkstra path (reference doc), oriented as its p.
fn paper_pinned() -> Vec<PinnedLink> {
    [
        ((40., 288.), (238., 311.)),
        ((66., 288.), (238., 311.)),
        ((115., 275.), (238., 311.)),
        ((170., 245.), (212., 248.)),
        ((212., 248.), (170., 170.)),
        ((234., 190.), (170., 170.)),
        ((234., 190.), (210., 170.)),
        ((183., 106.), (234., 111.)),
        ((183., 45.), (296., 111.)),
    ]
    .iter()
    .map(|&((a, b), (c, d))| PinnedLink {
        from: pt(a, b),
        to: pt(c, d),
    })
    .collect()
}

/// The other sixteen links of the reference doc's 25-link graph.
const REFERENCE_OTHER_16: [((f64, f64), (f64, f64)); 16] = [
    ((0., 151.), (40., 151.)),
    ((0., 288.), (40., 288.)),
    ((183., 106.), (190., 150.)),
    ((183., 0.), (183., 45.)),
    ((90., 0.), (90., 45.)),
    ((123., 163.), (170., 170.)),
    ((238., 311.), (238., 360.)),
    ((66., 288.), (115., 275.)),
    ((66., 151.), (90., 106.)),
    ((66., 151.), (123., 163.)),
    ((212., 248.), (258., 205.)),
    ((296., 137.), (360., 137.)),
    ((296., 111.), (360., 111.)),
    ((258., 205.), (274., 268.)),
    ((66., 151.), (95., 214.)),
    ((274., 268.), (360., 268.)),
];

fn unordered(a: Point, b: Point) -> [(i64, i64); 2] {
    let mut e = [(a.x as i64, a.y as i64), (b.x as i64, b.y as i64)];
    e.sort();
    e
}

#[test]
fn paper_map_gives_the_reference_25_links() {
    let d = decompose(&paper_bounds(), &paper_obstacles(), &paper_pinned()).unwrap();
    assert_eq!(d.links.len(), 25);
    for (link, pin) in d.links.iter().zip(paper_pinned()) {
        assert_eq!((link.from, link.to, link.kind), (pin.from, pin.to, LinkKind::Pinned));
    }
    let mut ours: Vec<_> = d.links[9..].iter().map(|l| unordered(l.from, l.to)).collect();
    let mut reference: Vec<_> = REFERENCE_OTHER_16
        .iter()
        .map(|&((a, b), (c, d))| unordered(pt(a, b), pt(c, d)))
        .collect();
    ours.sort();
    reference.sort();
    assert_eq!(ours, reference);
    check_invariants(&d);
}

#[test]
fn paper_map_without_pins_gives_23_links() {
    let d = decompose(&paper_bounds(), &paper_obstacles(), &[]).unwrap();
    assert_eq!(d.links.len(), 23);
    check_invariants(&d);
}

#[test]
fn wall_links_run_from_vertex_to_wall() {
    let d = decompose(&paper_bounds(), &paper_obstacles(), &[]).unwrap();
    for l in d.links.iter().filter(|l| l.kind == LinkKind::Wall) {
        assert!(!d.bounds.on_wall(l.from));
        assert!(d.bounds.on_wall(l.to));
        assert!(l.from.x == l.to.x || l.from.y == l.to.y, "perpendicular");
    }
}

/// Cells are convex, tile the free space, and each link bounds two cells.
fn check_invariants(d: &Decomposition) {
    let free_area: f64 = d.cells.iter().map(|c| c.polygon.area()).sum();
    let obstacle_area: f64 = d.obstacles.iter().map(Polygon::area).sum();
    let total = d.bounds.area();
    assert!(
        ((free_area + obstacle_area) - total).abs() <= 1e-9 * total,
        "cells {free_area} + obstacles {obstacle_area} != bounds {total}"
    );
    for (i, cell) in d.cells.iter().enumerate() {
        assert!(cell.polygon.is_convex(), "cell {i} is not convex: {cell:?}");
    }
    let mut sides = vec![0; d.links.len()];
    for cell in &d.cells {
        for &l in &cell.links {
            sides[l] += 1;
        }
    }
    assert!(sides.iter().all(|&s| s == 2), "each link bounds two cells: {sides:?}");
    for l in &d.links {
        let m = l.midpoint();
        for o in &d.obstacles {
            assert_eq!(o.locate(m), Location::Outside);
        }
    }
}
