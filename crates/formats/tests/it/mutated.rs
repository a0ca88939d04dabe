//! Every parser on mutated bytes of the example files: no panic, and what is accepted
//! satisfies the output types' invariants. (The cargo-fuzz targets in
//! `crates/formats/fuzz` do the same with coverage guidance.)

use proptest::prelude::*;
use rcpso_formats::{parse_geojson, parse_map, parse_mesh, parse_ros_map, parse_scen};

use crate::example;

const MESH_V3: &str = "mesh\n3\n5 4\n0 0\n10 0\n10 10\n0 10\n5 5\n0 3 1 2 5 -4 0 2\n1 3 2 3 5 -1 0 3\n1 3 3 4 5 2 0 4\n1 3 4 1 5 3 0 -1\n";
const MESH_V2: &str = "mesh\n2\n4 2\n0.0 0.0 2 0 -1\n1.5 0.0 3 0 1 -1\n1.5 1.5 2 1 -1\n0.0 1.5 3 -1 1 0\n3 0 1 3 -1 -1 1\n3 1 2 3 0 -1 -1\n";

/// Mutations: overwrite, insert or delete a few bytes, or splice in a token.
fn mutate(seed: Vec<u8>) -> impl Strategy<Value = Vec<u8>> {
    let len = seed.len().max(1);
    let edit = (
        0..len,
        any::<u8>(),
        0u8..4,
        prop::sample::select(vec![
            &b"-1"[..],
            b"0",
            b"99999999999999999999",
            b"1e308",
            b"NaN",
            b"\n",
            b" ",
            b"\t",
            b"@",
            b".",
            b"-",
        ]),
    );
    proptest::collection::vec(edit, 1..6).prop_map(move |edits| {
        let mut bytes = seed.clone();
        for (at, byte, kind, token) in edits {
            let at = at.min(bytes.len());
            match kind {
                0 if at < bytes.len() => bytes[at] = byte,
                1 => bytes.insert(at, byte),
                2 if at < bytes.len() => {
                    bytes.remove(at);
                }
                _ => bytes.splice(at..at, token.iter().copied()).for_each(drop),
            }
        }
        bytes
    })
}

fn file(name: &str) -> Vec<u8> {
    std::fs::read(example(name)).unwrap()
}

fn check_regions(regions: &[rcpso_formats::Region]) {
    for r in regions {
        assert!(r.area().is_finite());
        assert!(r.outer().len() >= 3);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn grid_maps(bytes in mutate(file("warehouse.map"))) {
        if let Ok(m) = parse_map(&String::from_utf8_lossy(&bytes)) {
            let area: f64 = m.regions().iter().map(|r| r.area()).sum();
            prop_assert_eq!(area, m.grid().blocked_count() as f64);
        }
    }

    #[test]
    fn scenarios(bytes in mutate(file("warehouse.map.scen"))) {
        if let Ok(qs) = parse_scen(&String::from_utf8_lossy(&bytes)) {
            prop_assert!(qs.iter().all(|q| q.optimal >= 0.0 && q.start.iter().chain(&q.goal).all(|v| v.is_finite())));
        }
    }

    #[test]
    fn meshes(bytes in prop_oneof![mutate(MESH_V2.into()), mutate(MESH_V3.into())]) {
        if let Ok(m) = parse_mesh(&String::from_utf8_lossy(&bytes)) {
            for p in m.polygons() {
                prop_assert!(p.vertices().len() >= 3);
                prop_assert!(p.vertices().iter().all(|&v| v < m.vertices().len()));
                prop_assert!(p.neighbours().iter().all(|n| n.polygon().is_none_or(|q| q < m.polygons().len())));
            }
        }
    }

    #[test]
    fn geojson(bytes in mutate(file("l-room.geojson"))) {
        if let Ok(m) = parse_geojson(&String::from_utf8_lossy(&bytes)) {
            check_regions(m.obstacles());
        }
    }

    #[test]
    fn ros_yaml(bytes in mutate(file("room.yaml"))) {
        let image = file("room.pgm");
        if let Ok(m) = parse_ros_map(&String::from_utf8_lossy(&bytes), &image) {
            check_regions(m.regions());
        }
    }

    #[test]
    fn ros_image(bytes in mutate(file("room.pgm"))) {
        let yaml = String::from_utf8(file("room.yaml")).unwrap();
        if let Ok(m) = parse_ros_map(&yaml, &bytes) {
            check_regions(m.regions());
            prop_assert!(m.grid().width() * m.grid().height() <= bytes.len());
        }
    }
}
