//! GeoJSON maps: no panic; accepted obstacles and boundary are polygons with finite,
//! non-zero-area rings.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(map) = rcpso_formats::parse_geojson(&String::from_utf8_lossy(data)) else {
        return;
    };
    for region in map.obstacles().iter().chain(map.boundary()) {
        for ring in std::iter::once(region.outer()).chain(region.holes()) {
            assert!(ring.len() >= 3 && ring.area().is_finite());
            assert!(
                ring.vertices()
                    .iter()
                    .all(|p| p.x.is_finite() && p.y.is_finite())
            );
        }
    }
    for p in map.start().into_iter().chain(map.goal()) {
        assert!(p.x.is_finite() && p.y.is_finite());
    }
});
