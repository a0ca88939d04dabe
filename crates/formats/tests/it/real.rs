//! The real files in `shared/data/real/`.

use rcpso_formats::geometry::Point;
use rcpso_formats::geometry::polygon::Location;
use rcpso_formats::{Neighbour, image_path, parse_map, parse_mesh, parse_ros_map, parse_scen};

use crate::real_dir;

#[test]
fn arena_map_and_its_scenarios() {
    let Some(dir) = real_dir() else { return };
    let text = std::fs::read_to_string(dir.join("arena.map")).unwrap();
    let map = parse_map(&text).unwrap();
    let g = map.grid();
    assert_eq!((g.width(), g.height()), (49, 49));
    let area: f64 = map.regions().iter().map(|r| r.area()).sum();
    assert_eq!(area, g.blocked_count() as f64);
    // Row 0 of the file is y = 0: the arena's first row is all trees.
    assert!((0..49).all(|x| g.is_blocked(x, 0) && map.terrain(x, 0) == Some('T')));
    // The second row "TTT............TTTT.TTT..." : (3, 1) is free.
    assert!(!g.is_blocked(3, 1) && g.is_blocked(2, 1));

    let scen = std::fs::read_to_string(dir.join("arena.map.scen")).unwrap();
    let queries = parse_scen(&scen).unwrap();
    assert_eq!(queries.len(), 160);
    for q in &queries {
        assert_eq!((q.width, q.height), (49, 49));
        for [x, y] in [q.start, q.goal] {
            assert!(
                !g.is_blocked(x as usize, y as usize),
                "line {}: ({x}, {y}) is blocked",
                q.line
            );
            let centre = Point::new(x + 0.5, y + 0.5);
            assert!(
                map.regions()
                    .iter()
                    .all(|r| r.locate(centre) == Location::Outside)
            );
        }
    }
    assert_eq!(queries[2].optimal, 3.41421);
}

#[test]
fn arena_mesh() {
    let Some(dir) = real_dir() else { return };
    let text = std::fs::read_to_string(dir.join("arena.mesh")).unwrap();
    let mesh = parse_mesh(&text).unwrap();
    assert_eq!(
        (mesh.version(), mesh.vertices().len(), mesh.polygons().len()),
        (2, 112, 120)
    );
    // Its free area: the map's free cells (the mesh was built from the grid's corners,
    // so its polygons tile the free cells; some cells may differ at the border).
    let area: f64 = (0..mesh.polygons().len())
        .map(|p| rcpso_formats::geometry::polygon::signed_area(&mesh.polygon_points(p)))
        .sum();
    let grid = parse_map(&std::fs::read_to_string(dir.join("arena.map")).unwrap()).unwrap();
    let free = (49 * 49 - grid.grid().blocked_count()) as f64;
    assert!(
        area > 0.0 && area <= free,
        "mesh area {area}, free cells {free}"
    );
    let open = mesh
        .polygons()
        .iter()
        .flat_map(|p| p.neighbours())
        .filter(|n| matches!(n, Neighbour::Open(_)))
        .count();
    assert!(open % 2 == 0 && open > 0);
    // Every scenario point (corner coordinates on the mesh) lies in some polygon.
    let scen = parse_scen(&std::fs::read_to_string(dir.join("arena.map.scen")).unwrap()).unwrap();
    let polygons: Vec<_> = (0..mesh.polygons().len())
        .map(|p| rcpso_formats::geometry::Polygon::new(mesh.polygon_points(p)).unwrap())
        .collect();
    for q in &scen {
        for [x, y] in [q.start, q.goal] {
            let p = Point::new(x, y);
            assert!(
                polygons
                    .iter()
                    .any(|poly| poly.locate(p) != Location::Outside),
                "({x}, {y})"
            );
        }
    }
}

#[test]
fn basic_map_yaml_and_png() {
    let Some(dir) = real_dir() else { return };
    let yaml = std::fs::read_to_string(dir.join("basic_map.yaml")).unwrap();
    let image = image_path(&yaml).unwrap();
    assert_eq!(image, "basic_map.png");
    let bytes = std::fs::read(dir.join(&image)).unwrap();
    let map = parse_ros_map(&yaml, &bytes).unwrap();
    let g = map.grid();
    assert_eq!((g.width(), g.height()), (640, 400));
    let cell = 0.05 * 0.05;
    let area: f64 = map.regions().iter().map(|r| r.area()).sum();
    assert!((area - g.blocked_count() as f64 * cell).abs() < 1e-6 * area);
    assert!(g.blocked_count() > 0 && g.blocked_count() < 640 * 400);
    // Every region lies in the map's extent, 32 m × 20 m from the origin.
    for r in map.regions() {
        let b = r.outer().bounds();
        assert!(
            b.min.x >= 0.0 && b.min.y >= 0.0 && b.max.x <= 32.0 + 1e-9 && b.max.y <= 20.0 + 1e-9
        );
    }
}
