//! Grid and vector maps from the command line (`.map`, `.yaml` + PGM, `.geojson`): they
//! load, plan and run scenarios, and every path is checked here against the file itself
//! (pixels read by this test's own PGM reader, polygons by its own point-in-polygon),
//! not against the library's free space.

use crate::{rcpso, stderr};

fn json(args: &[&str]) -> serde_json::Value {
    let o = rcpso(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    serde_json::from_slice(&o.stdout).unwrap()
}

fn point(p: &serde_json::Value) -> (f64, f64) {
    (p[0].as_f64().unwrap(), p[1].as_f64().unwrap())
}

fn points(v: &serde_json::Value) -> Vec<(f64, f64)> {
    v.as_array().unwrap().iter().map(point).collect()
}

/// `n` samples on each segment of a path, ends included.
fn samples(path: &[(f64, f64)], n: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    for w in path.windows(2) {
        for k in 0..=n {
            let t = k as f64 / n as f64;
            out.push((
                w[0].0 + (w[1].0 - w[0].0) * t,
                w[0].1 + (w[1].1 - w[0].1) * t,
            ));
        }
    }
    out
}

/// Even-odd point in polygon, strictly (points within 1e-9 of an edge count as on it).
fn inside(ring: &[(f64, f64)], p: (f64, f64)) -> Option<bool> {
    let n = ring.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let t = (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
        if ((a.0 + dx * t - p.0).powi(2) + (a.1 + dy * t - p.1).powi(2)).sqrt() < 1e-9 {
            return None;
        }
        if (a.1 > p.1) != (b.1 > p.1) && p.0 < a.0 + (p.1 - a.1) * dx / dy {
            inside = !inside;
        }
    }
    Some(inside)
}

#[test]
fn moving_ai_scenarios_are_never_longer_than_the_octile_optima() {
    let v = json(&[
        "scen",
        "maps/warehouse.map",
        "maps/warehouse.map.scen",
        "--json",
    ]);
    let queries = v["queries"].as_array().unwrap();
    assert_eq!(queries.len(), 3);
    for q in queries {
        let (s, g) = (point(&q["start"]), point(&q["goal"]));
        let length = q["length"].as_f64().unwrap();
        let octile = q["expected"].as_f64().unwrap();
        let straight = ((g.0 - s.0).powi(2) + (g.1 - s.1).powi(2)).sqrt();
        assert!(length <= octile + 1e-6 && length >= straight - 1e-9, "{q}");
        // Cell centres: the file's cells plus a half.
        assert_eq!(s.0.fract(), 0.5, "{q}");
    }
}

/// The room's PGM, read here: the value of the pixel holding map point (x, y) (0.1 m
/// pixels, origin (-2, -1.5); image row 0 is the top).
fn room_pixel(image: &[u8], (x, y): (f64, f64)) -> Option<u8> {
    let text = String::from_utf8_lossy(&image[..64]);
    let mut tokens = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .flat_map(str::split_whitespace);
    assert_eq!(tokens.next(), Some("P5"));
    let w: usize = tokens.next().unwrap().parse().unwrap();
    let h: usize = tokens.next().unwrap().parse().unwrap();
    let data = &image[image.len() - w * h..];
    let (i, j) = (((x + 2.0) / 0.1).floor(), ((y + 1.5) / 0.1).floor());
    if i < 0.0 || j < 0.0 || i as usize >= w || j as usize >= h {
        return None;
    }
    Some(data[(h - 1 - j as usize) * w + i as usize])
}

#[test]
fn ros_maps_plan_through_free_pixels_only() {
    let image = std::fs::read(crate::workspace().join("maps/room.pgm")).unwrap();
    for (radius, simplify) in [("0", "0"), ("0.15", "0"), ("0", "0.08"), ("0.1", "0.08")] {
        let v = json(&[
            "plan",
            "maps/room.yaml",
            "--start",
            "-1.7,-1.2",
            "--goal",
            "1.6,0.2",
            "--robot-radius",
            radius,
            "--simplify",
            simplify,
            "--json",
        ]);
        let path = points(&v["result"]["points"]);
        assert_eq!(path.first(), Some(&(-1.7, -1.2)));
        assert_eq!(path.last(), Some(&(1.6, 0.2)));
        for p in samples(&path, 50) {
            // A point on a pixel edge may belong to the blocked neighbour: nudge inwards
            // along both axes and accept it if any of the four pixels round it is free
            // (free: darker than free_thresh 0.196 means occupied, so value > 205).
            let free = [(-1e-9, -1e-9), (1e-9, -1e-9), (-1e-9, 1e-9), (1e-9, 1e-9)]
                .iter()
                .any(|d| room_pixel(&image, (p.0 + d.0, p.1 + d.1)).is_some_and(|v| v > 205));
            assert!(free, "radius {radius}: {p:?} is on a blocked pixel");
        }
    }
    let far = rcpso(&[
        "plan",
        "maps/room.yaml",
        "--start",
        "5,5",
        "--goal",
        "1.5,1",
    ]);
    assert_eq!(far.status.code(), Some(2));
    assert!(
        stderr(&far).contains("is not in the free space"),
        "{}",
        stderr(&far)
    );
}

#[test]
fn geojson_maps_plan_inside_the_boundary_and_round_the_obstacles() {
    let text = std::fs::read_to_string(crate::workspace().join("maps/l-room.geojson")).unwrap();
    let file: serde_json::Value = serde_json::from_str(&text).unwrap();
    let mut boundary = Vec::new();
    let mut obstacles = Vec::new();
    for f in file["features"].as_array().unwrap() {
        let g = &f["geometry"];
        let rings: Vec<&serde_json::Value> = match g["type"].as_str().unwrap() {
            "Polygon" => vec![&g["coordinates"][0]],
            "MultiPolygon" => g["coordinates"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| &p[0])
                .collect(),
            _ => continue,
        };
        for r in rings {
            let ring = points(r);
            if f["properties"]["rcpso"] == "boundary" {
                boundary = ring;
            } else {
                obstacles.push(ring);
            }
        }
    }
    let v = json(&[
        "plan",
        "maps/l-room.geojson",
        "--json",
        "--optimizer",
        "exact",
    ]);
    let path = points(&v["result"]["points"]);
    assert_eq!(path.first(), Some(&(1.0, 9.0)), "the file's start");
    assert_eq!(path.last(), Some(&(11.0, 2.0)), "the file's goal");
    for p in samples(&path, 50) {
        assert_ne!(inside(&boundary, p), Some(false), "{p:?} outside the room");
        for o in &obstacles {
            assert_ne!(inside(o, p), Some(true), "{p:?} in an obstacle");
        }
    }
    // A robot radius keeps the path away: never shorter.
    let grown = json(&[
        "plan",
        "maps/l-room.geojson",
        "--json",
        "--optimizer",
        "exact",
        "--robot-radius",
        "0.3",
    ]);
    let (a, b) = (
        v["result"]["length"].as_f64().unwrap(),
        grown["result"]["length"].as_f64().unwrap(),
    );
    assert!(b >= a, "{b} < {a}");
}
