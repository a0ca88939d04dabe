//! The MAKLINK decomposition.
