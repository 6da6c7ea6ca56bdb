//! The host preview's parts, as a library so that the fuzz targets (host-tests/fuzz) reach the
//! scene parser and the renderer the `lightcore` binary uses.

pub mod gallery;
pub mod image;
pub mod render;
pub mod scene;
