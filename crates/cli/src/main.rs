//! The `rcpso` command line.
fn main() {}
