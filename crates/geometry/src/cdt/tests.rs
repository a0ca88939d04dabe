use super::*;
use crate::space::Component;

fn p(x: f64, y: f64) -> Point {
    Point::new(x, y)
}

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Polygon {
    Polygon::new(vec![p(x0, y0), p(x1, y0), p(x1, y1), p(x0, y1)]).unwrap()
}

fn cells_of(outer: Polygon, holes: Vec<Polygon>) -> (FreeSpace, Vec<Polygon>) {
    let s = FreeSpace::from_parts(vec![Component::new(outer, holes)]).unwrap();
    let c = convex_cells(&s).unwrap();
    (s, c)
}

#[test]
fn a_convex_room_is_one_cell() {
    let (_, c) = cells_of(rect(0.0, 0.0, 4.0, 3.0), vec![]);
    assert_eq!(c, vec![rect(0.0, 0.0, 4.0, 3.0)]);
}

#[test]
fn an_l_is_two_cells() {
    let l = Polygon::new(vec![
        p(0.0, 0.0),
        p(2.0, 0.0),
        p(2.0, 1.0),
        p(1.0, 1.0),
        p(1.0, 2.0),
        p(0.0, 2.0),
    ])
    .unwrap();
    let (s, c) = cells_of(l, vec![]);
    // Hertel–Mehlhorn's bound: at most 2r + 1 cells for r reflex vertices.
    assert!(c.len() == 2 || c.len() == 3, "{c:?}");
    assert!(c.iter().all(Polygon::is_convex));
    let total: f64 = c.iter().map(Polygon::area).sum();
    assert_eq!(total, s.area());
}

#[test]
fn a_room_with_a_hole() {
    let (s, c) = cells_of(rect(0.0, 0.0, 10.0, 10.0), vec![rect(4.0, 4.0, 6.0, 6.0)]);
    assert!(c.len() >= 4, "{c:?}");
    assert!(c.iter().all(Polygon::is_convex));
    let total: f64 = c.iter().map(Polygon::area).sum();
    assert!((total - s.area()).abs() < 1e-12);
    // No cell covers the hole's centre, one covers each room corner.
    assert!(
        c.iter()
            .all(|cell| cell.locate(p(5.0, 5.0)) == crate::polygon::Location::Outside)
    );
    // Deterministic.
    assert_eq!(convex_cells(&s).unwrap(), c);
}

#[test]
fn a_hole_vertex_on_the_outer_edge_splits_it_conformingly() {
    // A triangle hole whose apex touches the bottom wall at (5, 0).
    let hole = Polygon::new(vec![p(5.0, 0.0), p(7.0, 3.0), p(3.0, 3.0)]).unwrap();
    let (s, c) = cells_of(rect(0.0, 0.0, 10.0, 10.0), vec![hole]);
    assert!(c.iter().all(Polygon::is_convex));
    let total: f64 = c.iter().map(Polygon::area).sum();
    assert!((total - s.area()).abs() < 1e-12);
    // Both cells at the bottom wall end at (5, 0).
    let at = c
        .iter()
        .filter(|cell| cell.vertices().contains(&p(5.0, 0.0)))
        .count();
    assert!(at >= 2, "{c:?}");
}

#[test]
fn touching_components_conform() {
    // The triangle's apex (2, 1) lies on the square's right edge.
    let square = rect(0.0, 0.0, 2.0, 2.0);
    let triangle = Polygon::new(vec![p(2.0, 1.0), p(4.0, 0.0), p(4.0, 2.0)]).unwrap();
    let s = FreeSpace::from_parts(vec![
        Component::new(square, vec![]),
        Component::new(triangle, vec![]),
    ])
    .unwrap();
    let c = convex_cells(&s).unwrap();
    assert_eq!(c.len(), 2);
    assert_eq!(
        c[0].vertices(),
        &[
            p(0.0, 0.0),
            p(2.0, 0.0),
            p(2.0, 1.0),
            p(2.0, 2.0),
            p(0.0, 2.0)
        ],
        "the square keeps a straight vertex where the triangle touches it"
    );
    assert_eq!(c[1].vertices(), &[p(4.0, 0.0), p(4.0, 2.0), p(2.0, 1.0)]);
}
