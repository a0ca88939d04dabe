//! Scenarios and records for reproducing the RCPSO paper's experiments.
//!
//! Filled by the experiments issue.
