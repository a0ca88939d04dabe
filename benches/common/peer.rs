//! The `polyanya` crate's side of the query comparisons (bench `queries`, example
//! `versus`): its mesh from a file's bytes and our queries in its f32 points. Included
//! by `#[path]`, since `polyanya` and `glam` are dev-dependencies, out of the library's
//! reach.

use glam::Vec2;
use rcpso_geometry::Point;

/// The crate's mesh of a `.mesh` file's bytes.
pub fn peer_mesh(bytes: &[u8]) -> polyanya::Mesh {
    polyanya::PolyanyaFile::from_bytes(bytes)
        .try_into()
        // tidy: allow(unwrap) a bench fixture from a known-valid input; a failure is a broken checkout
        .expect("polyanya reads the mesh")
}

/// The queries in the crate's f32 points.
pub fn peer_queries(queries: &[(Point, Point)]) -> Vec<(Vec2, Vec2)> {
    queries
        .iter()
        .map(|(s, g)| {
            (
                Vec2::new(s.x as f32, s.y as f32),
                Vec2::new(g.x as f32, g.y as f32),
            )
        })
        .collect()
}
