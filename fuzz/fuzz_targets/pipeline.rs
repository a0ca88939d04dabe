//! The whole pipeline: map text → loader → MAKLINK → plan with every optimizer in both
//! corridors, with the invariants of crates/plan/tests/it/invariants.rs (`check_pipeline`).
#![no_main]

use libfuzzer_sys::fuzz_target;

#[allow(dead_code)]
#[path = "../../crates/plan/tests/it/invariants.rs"]
mod invariants;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data)
        && let Err(e) = invariants::check_pipeline(text)
    {
        panic!("{e}\n--- map ---\n{text}");
    }
});
