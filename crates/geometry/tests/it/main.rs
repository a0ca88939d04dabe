//! Integration tests of rcpso-geometry (one test binary for the crate).
mod maklink;
mod map;
