//! Map files: parsing, refusals, repairs, growing.
