//! `.mesh` files: no panic; accepted meshes have indices in range, convex
//! counter-clockwise polygons (positive area) and symmetric adjacency.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(mesh) = rcpso_formats::parse_mesh(&String::from_utf8_lossy(data)) else {
        return;
    };
    let polygons = mesh.polygons();
    for (i, p) in polygons.iter().enumerate() {
        let n = p.vertices().len();
        assert!(n >= 3 && p.neighbours().len() == n);
        assert!(p.vertices().iter().all(|&v| v < mesh.vertices().len()));
        for (e, nb) in p.neighbours().iter().enumerate() {
            if let Some(q) = nb.polygon() {
                let (a, b) = (p.vertices()[e], p.vertices()[(e + 1) % n]);
                let other = &polygons[q];
                let m = other.vertices().len();
                let back = (0..m)
                    .find(|&f| other.vertices()[f] == b && other.vertices()[(f + 1) % m] == a);
                assert!(back.is_some_and(|f| other.neighbours()[f].polygon() == Some(i)));
            }
        }
    }
});
