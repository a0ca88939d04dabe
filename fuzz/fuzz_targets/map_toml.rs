//! The map parser: any bytes; no panic, a refusal has a message, an accepted map keeps
//! the loader's promises (`check_text` of crates/plan/tests/it/invariants.rs).
#![no_main]

use libfuzzer_sys::fuzz_target;

#[allow(dead_code)]
#[path = "../../crates/plan/tests/it/invariants.rs"]
mod invariants;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data)
        && let Err(e) = invariants::check_text(text)
    {
        panic!("{e}\n--- map ---\n{text}");
    }
});
