//! Integration tests of the experiments crate: the reproduction on the paper's map,
//! determinism of parallel runs, and `--check`'s comparison with the committed results.

mod reproduce;
