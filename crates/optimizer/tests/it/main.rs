//! Integration tests of rcpso-optimizer (one test binary for the crate).
