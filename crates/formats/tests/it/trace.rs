//! Property tests of the grid tracer: the regions are exactly the blocked cells.

use proptest::prelude::*;
use rcpso_formats::Grid;
use rcpso_formats::geometry::Point;
use rcpso_formats::geometry::polygon::Location;

fn grids() -> impl Strategy<Value = Grid> {
    (1usize..14, 1usize..14, 0.0f64..1.0).prop_flat_map(|(w, h, density)| {
        proptest::collection::vec(proptest::bool::weighted(density.clamp(0.01, 0.99)), w * h)
            .prop_map(move |cells| Grid::new(w, h, cells).unwrap())
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(600))]

    #[test]
    fn regions_are_the_blocked_cells(grid in grids()) {
        let regions = grid.trace().unwrap();
        let area: f64 = regions.iter().map(|r| r.area()).sum();
        prop_assert_eq!(area, grid.blocked_count() as f64);
        for y in 0..grid.height() {
            for x in 0..grid.width() {
                let centre = Point::new(x as f64 + 0.5, y as f64 + 0.5);
                let inside = regions.iter().filter(|r| r.locate(centre) == Location::Inside).count();
                prop_assert_eq!(inside, usize::from(grid.is_blocked(x, y)), "cell ({}, {})", x, y);
            }
        }
        for r in &regions {
            for ring in std::iter::once(r.outer()).chain(r.holes()) {
                let v = ring.vertices();
                let n = v.len();
                // Rectilinear, no collinear vertices, no vertex twice (simple rings).
                for i in 0..n {
                    let (a, b, c) = (v[(i + n - 1) % n], v[i], v[(i + 1) % n]);
                    prop_assert!((a.x == b.x) != (a.y == b.y));
                    prop_assert!(!((a.x == b.x && b.x == c.x) || (a.y == b.y && b.y == c.y)));
                }
                let mut sorted: Vec<(u64, u64)> = v.iter().map(|p| (p.x.to_bits(), p.y.to_bits())).collect();
                sorted.sort_unstable();
                sorted.dedup();
                prop_assert_eq!(sorted.len(), n);
            }
        }
    }
}
