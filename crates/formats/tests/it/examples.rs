//! The hand-written example maps in `maps/`.

use rcpso_formats::geometry::Point;
use rcpso_formats::geometry::polygon::Location;
use rcpso_formats::{image_path, parse_geojson, parse_map, parse_ros_map, parse_scen};

use crate::example;

fn read(name: &str) -> String {
    std::fs::read_to_string(example(name)).unwrap()
}

#[test]
fn warehouse_shelves_against_the_walls() {
    let map = parse_map(&read("warehouse.map")).unwrap();
    let g = map.grid();
    assert_eq!((g.width(), g.height()), (24, 16));
    // The walls and the shelves standing against them are one region with one hole
    // (the floor); the free-standing rack and the block touching it diagonally are two
    // more regions inside that hole.
    let regions = map.regions();
    assert_eq!(regions.len(), 3);
    assert_eq!(regions[0].holes().len(), 1);
    assert_eq!(regions[0].outer().vertices().len(), 4);
    let rack = Point::new(11.0, 8.5);
    let block = Point::new(14.5, 7.5);
    let contact = Point::new(14.0, 8.0);
    // Regions come in scan order from y = 0: the block (row 7) before the rack (row 8).
    assert_eq!(regions[1].locate(block), Location::Inside);
    assert_eq!(regions[2].locate(rack), Location::Inside);
    assert_eq!(regions[1].locate(contact), Location::Boundary);
    assert_eq!(regions[2].locate(contact), Location::Boundary);
    assert_eq!(regions[0].locate(contact), Location::Outside);
    let area: f64 = regions.iter().map(|r| r.area()).sum();
    assert_eq!(area, g.blocked_count() as f64);
    // S and G are passable, and the scenario's points are free.
    assert_eq!(map.terrain(20, 1), Some('S'));
    for q in parse_scen(&read("warehouse.map.scen")).unwrap() {
        for [x, y] in [q.start, q.goal] {
            assert!(!g.is_blocked(x as usize, y as usize));
        }
    }
}

#[test]
fn l_shaped_room() {
    let map = parse_geojson(&read("l-room.geojson")).unwrap();
    assert_eq!(map.boundary().unwrap().area(), 12.0 * 4.0 + 5.0 * 6.0);
    assert_eq!(map.obstacles().len(), 4);
    assert_eq!(
        (map.start(), map.goal()),
        (Some(Point::new(1.0, 9.0)), Some(Point::new(11.0, 2.0)))
    );
    let boundary = map.boundary().unwrap();
    for p in [map.start().unwrap(), map.goal().unwrap()] {
        assert_eq!(boundary.locate(p), Location::Inside);
        assert!(
            map.obstacles()
                .iter()
                .all(|o| o.locate(p) == Location::Outside)
        );
    }
}

#[test]
fn hand_drawn_pgm_room() {
    let yaml = read("room.yaml");
    let bytes = std::fs::read(example(&image_path(&yaml).unwrap())).unwrap();
    let map = parse_ros_map(&yaml, &bytes).unwrap();
    let g = map.grid();
    assert_eq!((g.width(), g.height()), (40, 30));
    // Walls, the inner wall from the top and the table are occupied, the grey patch is
    // unknown: all blocked. Walls and inner wall are one region (with the floor as a
    // hole); the table and the unknown patch are two more.
    assert_eq!(map.regions().len(), 3);
    assert_eq!(map.regions()[0].holes().len(), 1);
    let area: f64 = map.regions().iter().map(|r| r.area()).sum();
    assert!((area - g.blocked_count() as f64 * 0.01).abs() < 1e-9);
    // Image row 0 is the top: the inner wall (image column 20, rows 0..18) reaches the
    // top wall, i.e. y from 1.5 − 1.8 = −0.3 up to 1.5 m; the door is below it.
    let wall = Point::new(-2.0 + 2.05, 1.0);
    let door = Point::new(-2.0 + 2.05, -1.0);
    assert!(
        map.regions()
            .iter()
            .any(|r| r.locate(wall) == Location::Inside)
    );
    assert!(
        map.regions()
            .iter()
            .all(|r| r.locate(door) == Location::Outside)
    );
    // The table: image columns 5..12, rows 20..24 (grid rows 6..10) → x ∈ [−1.5, −0.8],
    // y ∈ [−0.9, −0.5].
    let table = Point::new(-1.2, -0.7);
    assert!(
        map.regions()
            .iter()
            .all(|r| r.locate(Point::new(-1.2, -1.0)) == Location::Outside)
    );
    assert!(
        map.regions()
            .iter()
            .any(|r| r.locate(table) == Location::Inside)
    );
}
