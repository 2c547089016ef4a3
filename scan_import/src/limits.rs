//! The sizes a scan may have, chosen to keep a browser tab responsive.

/// The largest file accepted, in bytes (64 MiB).
pub const MAX_FILE_BYTES: u64 = 64 * 1024 * 1024;
/// The most triangles accepted, over all meshes and node instances.
pub const MAX_TRIANGLES: u64 = 2_000_000;
/// The most vertices accepted, over all meshes and node instances.
pub const MAX_VERTICES: u64 = 4_000_000;
/// The fewest triangles a garment scan can have.
pub const MIN_TRIANGLES: usize = 100;
/// The fewest vertices a garment scan can have.
pub const MIN_VERTICES: usize = 50;
/// The deepest node hierarchy accepted.
pub const MAX_NODE_DEPTH: usize = 128;
