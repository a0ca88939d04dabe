//! MAKLINK on any free space ([`maklink_space`]): the same links as the rectangular
//! construction on rectangular maps, and sound decompositions (the checks of
//! [`super::invariants`], plus no corner left with a free angle above 180°, computed
//! here with atan2) on rooms of any shape with obstacles touching the walls and each
//! other.

use std::collections::HashMap;

use proptest::prelude::*;
use rcpso_geometry::generate::{GenerateOptions, generate};
use rcpso_geometry::maklink::{decompose, maklink, maklink_space};
use rcpso_geometry::{Decomposition, FreeSpace, LinkKind, Map, MapOptions, Point, Polygon};

use super::invariants::check;
use super::space::{boundary, fobstacle, obstacle, rect, warehouse_shelves};

/// The links as a sorted list of unordered segments (exact coordinates).
fn segments(d: &Decomposition) -> Vec<[(u64, u64); 2]> {
    let mut out: Vec<_> = d
        .links
        .iter()
        .map(|l| {
            let mut e = [
                (l.from.x.to_bits(), l.from.y.to_bits()),
                (l.to.x.to_bits(), l.to.y.to_bits()),
            ];
            e.sort();
            e
        })
        .collect();
    out.sort();
    out
}

/// `maklink_space` on a rectangular map's free space gives `maklink`'s links.
fn same_as_rectangular(map: &Map) -> Result<(), String> {
    let obstacles: Vec<Polygon> = map.obstacles().iter().map(|o| o.polygon.clone()).collect();
    let rectangular = decompose(&map.bounds(), &obstacles, &[]).map_err(|e| e.to_string())?;
    let space = map.free_space().ok_or("no free space")?;
    let general = maklink_space(&space).map_err(|e| e.to_string())?;
    check(&general)?;
    if segments(&rectangular) != segments(&general) {
        return Err(format!(
            "{}: {} links rectangular, {} general",
            map.name().unwrap_or("map"),
            rectangular.links.len(),
            general.links.len()
        ));
    }
    Ok(())
}

#[test]
fn paper_obstacles_without_pins_give_the_rectangular_23_links() {
    let text = include_str!("../../../../maps/paper.toml");
    let map = Map::from_toml_str(text, "paper.toml", &MapOptions::default())
        .unwrap()
        .map;
    same_as_rectangular(&map).unwrap();
    let d = maklink_space(&map.free_space().unwrap()).unwrap();
    assert_eq!(d.links.len(), 23);
}

#[test]
fn generated_maps_give_the_rectangular_links() {
    let mut compared = 0;
    for seed in 0..120u64 {
        let options = GenerateOptions {
            obstacles: 1 + (seed as usize * 7) % 40,
            seed,
            concave_share: (seed % 5) as f64 / 4.0,
            ..GenerateOptions::default()
        };
        let spec = generate(&options).unwrap();
        let map = Map::from_spec(&spec, "generated", &MapOptions::default())
            .unwrap()
            .map;
        assert!(map.is_rectangular());
        if let Err(e) = same_as_rectangular(&map) {
            panic!("seed {seed}: {e}");
        }
        compared += 1;
    }
    assert_eq!(compared, 120);
}

/// Free angles of at most 180° at every ring vertex of the decomposition that is not a
/// pinch (pinches: the cells' convexity covers them), by atan2.
fn no_reflex_free_angle(d: &Decomposition) -> Result<(), String> {
    let mut count: HashMap<(u64, u64), usize> = HashMap::new();
    let rings: Vec<(&Polygon, bool)> = d
        .obstacles
        .iter()
        .map(|o| (o, false))
        .chain(d.boundary.iter().map(|b| (b, true)))
        .collect();
    for (ring, _) in &rings {
        for v in ring.vertices() {
            *count.entry((v.x.to_bits(), v.y.to_bits())).or_default() += 1;
        }
    }
    for (ring, outer) in rings {
        let vs = ring.vertices();
        let n = vs.len();
        for i in 0..n {
            let v = vs[i];
            if count[&(v.x.to_bits(), v.y.to_bits())] > 1 {
                continue;
            }
            let (mut first, mut last) = (vs[(i + n - 1) % n], vs[(i + 1) % n]);
            if outer {
                std::mem::swap(&mut first, &mut last);
            }
            let ang = |p: Point| (p.y - v.y).atan2(p.x - v.x);
            let sweep = |p: Point| (ang(p) - ang(first)).rem_euclid(std::f64::consts::TAU);
            let mut cuts: Vec<f64> = d
                .links
                .iter()
                .filter_map(|l| {
                    (l.from == v)
                        .then_some(l.to)
                        .or((l.to == v).then_some(l.from))
                })
                .map(sweep)
                .collect();
            cuts.extend([0.0, sweep(last)]);
            cuts.sort_by(f64::total_cmp);
            for w in cuts.windows(2) {
                if w[1] - w[0] > std::f64::consts::PI + 1e-9 {
                    return Err(format!(
                        "{v:?} keeps a free angle of {}°",
                        (w[1] - w[0]).to_degrees()
                    ));
                }
            }
        }
    }
    Ok(())
}

/// Every check on one free space; the first one broken, in words.
fn sound(space: &FreeSpace) -> Result<Decomposition, String> {
    let d = maklink_space(space).map_err(|e| format!("maklink_space: {e}"))?;
    check(&d)?;
    no_reflex_free_angle(&d)?;
    let area: f64 = d
        .cells
        .iter()
        .map(|c| super::invariants::area(c.polygon.vertices()))
        .sum();
    if (area - space.area()).abs() > 1e-9 * space.area() {
        return Err(format!(
            "cells cover {area}, the free space is {}",
            space.area()
        ));
    }
    for l in &d.links {
        if !matches!(l.kind, LinkKind::Obstacle | LinkKind::Wall) {
            return Err(format!("link of kind {:?}", l.kind));
        }
        if !space.contains(l.midpoint()) {
            return Err(format!("link {l:?}'s midpoint is not free"));
        }
    }
    Ok(d)
}

fn load(text: &str, name: &str) -> Map {
    Map::from_toml_str(text, name, &MapOptions::default())
        .unwrap()
        .map
}

#[test]
fn l_room_and_warehouse_maps_decompose_soundly() {
    for (text, name) in [
        (include_str!("../../../../maps/l-room.toml"), "l-room.toml"),
        (
            include_str!("../../../../maps/warehouse.toml"),
            "warehouse.toml",
        ),
    ] {
        let map = load(text, name);
        assert!(!map.is_rectangular() || name == "l-room.toml");
        let space = map.free_space().unwrap();
        let d = sound(&space).unwrap_or_else(|e| panic!("{name}: {e}"));
        // `maklink` takes the general path for these maps.
        assert_eq!(maklink(&map).unwrap(), d, "{name}");
    }
}

#[test]
fn warehouse_shelves_on_the_walls_with_and_without_radius() {
    let room = rect(0.0, 0.0, 40.0, 20.0);
    let mut shelves = warehouse_shelves();
    // Touching the free-standing row at a corner: a pinch.
    shelves.push(rect(36.0, 11.0, 38.0, 13.0));
    for r in [0.0, 0.5] {
        let space = FreeSpace::new(&room, &shelves, r).unwrap();
        sound(&space).unwrap_or_else(|e| panic!("radius {r}: {e}"));
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(256),
        ..ProptestConfig::default()
    })]

    /// Star-shaped rooms with rectangles, triangles and pentagons that touch and cross
    /// the walls and each other.
    #[test]
    fn random_rooms_with_touching_obstacles_decompose_soundly(
        b in boundary(),
        obstacles in prop::collection::vec(prop_oneof![obstacle(), fobstacle()], 0..16),
        radius in prop_oneof![Just(0.0), 0.05f64..3.0],
    ) {
        let space = match FreeSpace::new(&b, &obstacles, radius) {
            Ok(s) => s,
            Err(rcpso_geometry::FreeSpaceError::NoFreeSpace) => return Ok(()),
            Err(e) => panic!("free space: {e}"),
        };
        if let Err(e) = sound(&space) {
            panic!("{e}\nboundary {b:?}\nobstacles {obstacles:?}\nradius {radius}");
        }
    }
}
