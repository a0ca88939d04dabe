//! `.scen` files: no panic; accepted queries have finite points and lengths ≥ 0.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(queries) = rcpso_formats::parse_scen(&String::from_utf8_lossy(data)) {
        for q in queries {
            assert!(q.optimal >= 0.0 && q.optimal.is_finite());
            assert!(q.start.iter().chain(&q.goal).all(|v| v.is_finite()));
        }
    }
});
