//! Map files (feature `std`).
//!
//! Entry points: [`load_map_file`] and [`save_map_file`] choose the format by
//! extension; [`image_map`] reads and writes pictures (PNG, JPEG, BMP, PGM),
//! dark = obstacle. Every error is an [`IoError`] naming the file (and the
//! line, for text formats).

pub mod image_map;

use alloc::string::String;
use std::path::Path;

pub use image_map::{
    MAX_IMAGE_SIDE, OBSTACLE_THRESHOLD, load_image_map, load_image_map_bytes, map_to_image, map_to_png_bytes,
    save_image_map,
};

use crate::map::{MapError, OccupancyGrid};

/// Errors reading or writing a map file.
#[derive(Debug, thiserror::Error)]
pub enum IoError {
    /// The file could not be read or written.
    #[error("{path}: {message}")]
    File {
        /// The path.
        path: String,
        /// What went wrong.
        message: String,
    },
    /// The image format is unknown or the data is corrupt.
    #[error("{path}: not a readable image ({message})")]
    BadImage {
        /// The path (or `<bytes>`).
        path: String,
        /// The decoder's message.
        message: String,
    },
    /// The image is larger than the limit.
    #[error("{path}: image is {width} x {height}, larger than the limit {limit} x {limit}")]
    TooLarge {
        /// The path.
        path: String,
        /// Its width.
        width: u32,
        /// Its height.
        height: u32,
        /// The limit.
        limit: u32,
    },
    /// The decoded grid is invalid.
    #[error("{path}: {source}")]
    Map {
        /// The path.
        path: String,
        /// The map error.
        source: MapError,
    },
}

/// Loads a map file, choosing the reader by extension: PNG, JPEG, BMP,
/// PGM/PPM images (any other extension is tried as an image too).
pub fn load_map_file(path: &Path) -> Result<OccupancyGrid, IoError> {
    load_image_map(path)
}

/// Saves a map file, choosing the writer by extension (images: PNG, BMP,
/// JPEG, PGM).
pub fn save_map_file(map: &OccupancyGrid, path: &Path) -> Result<(), IoError> {
    save_image_map(map, path)
}
