//! `.map` grids: no panic; accepted maps trace into regions covering exactly the
//! blocked cells, with simple rectilinear rings.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rcpso_formats::geometry::Point;
use rcpso_formats::geometry::polygon::Location;

fuzz_target!(|data: &[u8]| {
    let Ok(map) = rcpso_formats::parse_map(&String::from_utf8_lossy(data)) else {
        return;
    };
    let g = map.grid();
    let area: f64 = map.regions().iter().map(|r| r.area()).sum();
    assert_eq!(area, g.blocked_count() as f64);
    if g.width() * g.height() <= 4096 {
        for y in 0..g.height() {
            for x in 0..g.width() {
                let c = Point::new(x as f64 + 0.5, y as f64 + 0.5);
                let n = map
                    .regions()
                    .iter()
                    .filter(|r| r.locate(c) == Location::Inside)
                    .count();
                assert_eq!(n, usize::from(g.is_blocked(x, y)));
            }
        }
    }
    for r in map.regions() {
        for ring in std::iter::once(r.outer()).chain(r.holes()) {
            let mut v: Vec<_> = ring
                .vertices()
                .iter()
                .map(|p| (p.x.to_bits(), p.y.to_bits()))
                .collect();
            let n = v.len();
            v.sort_unstable();
            v.dedup();
            assert_eq!(v.len(), n, "a ring repeats a vertex");
        }
    }
});
