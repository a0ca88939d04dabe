//! Criterion benchmarks for rcpso live in `benches/`; this library is empty.
