//! Map files (feature `std`).
//!
//! Entry points: [`load_map_file`] and [`save_map_file`] choose the format by
//! extension; [`image_map`] reads and writes pictures (PNG, JPEG, BMP, PGM),
//! dark = obstacle; [`movingai`] the Moving AI `.map` grids and `.scen`
//! problem lists; [`ros`] ROS map_server `.yaml` + image maps; [`scan`]
//! laser scan logs (CARMEN, JSON Lines, CSV) for mapping and replay;
//! [`DEFAULT_MAP_PNG`] and [`default_map`] the map the project ships. Every
//! error is an [`IoError`] naming the file (and the line, for text formats).

mod cells;
pub mod image_map;
pub mod movingai;
pub mod ros;
pub mod scan;

use alloc::string::{String, ToString};
use std::path::Path;

/// A map's cells without its distance field (the type lives in [`crate::map`]).
pub use crate::map::MapCells;
pub use cells::load_map_cells;
pub use image_map::{
    MAX_IMAGE_SIDE, OBSTACLE_THRESHOLD, load_image_map, load_image_map_bytes, map_to_image, map_to_png_bytes,
    save_image_map,
};
pub use movingai::{
    ScenEntry, ScenFile, find_scen_map, load_movingai_map, load_scen, movingai_map_string, parse_movingai_map,
    parse_scen, save_movingai_map, save_scen, scen_string,
};
pub use ros::{RosMapMeta, RosMode, load_ros_map, load_ros_map_with_meta, parse_ros_yaml, save_ros_map};
pub use scan::{LoggedScan, ScanFormat, ScanLog, load_scan_log, parse_scan_log};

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
    /// A text file (`.map`, `.scen`, `.yaml`) is malformed.
    #[error("{path}:{line}: {message}")]
    Parse {
        /// The path.
        path: String,
        /// 1-based line.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// A file named inside another (a ROS yaml's `image`) failed.
    #[error("{path}: {what}: {source}")]
    Referenced {
        /// The file that names the other one.
        path: String,
        /// What it names (`image`).
        what: &'static str,
        /// The failure of the named file, naming it.
        source: alloc::boxed::Box<IoError>,
    },
    /// A `.scen` problem names a map that is in none of the searched folders.
    #[error("{path}:{line}: map '{map}' not found (looked in {searched})")]
    MissingMap {
        /// The `.scen` file.
        path: String,
        /// 1-based line of the problem.
        line: usize,
        /// The map field.
        map: String,
        /// The folders searched, comma-separated.
        searched: String,
    },
}

/// The lower-case extension of `path` (empty when none).
fn extension(path: &Path) -> String {
    path.extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default()
}

/// Reads a text file, naming it on failure.
fn read_text(path: &Path) -> Result<String, IoError> {
    std::fs::read_to_string(path).map_err(|e| IoError::File {
        path: path.display().to_string(),
        message: e.to_string(),
    })
}

/// Writes a file whole or not at all, naming it on failure: the bytes go
/// to a temporary file beside it, renamed into place once complete, so an
/// interruption or a full disk never leaves a truncated map that looks whole.
fn write_bytes(path: &Path, bytes: &[u8]) -> Result<(), IoError> {
    let name = path
        .file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
    let tmp = path.with_file_name(alloc::format!(".{name}.partial-{}", std::process::id()));
    let written = std::fs::write(&tmp, bytes).and_then(|()| std::fs::rename(&tmp, path));
    written.map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        IoError::File {
            path: path.display().to_string(),
            message: e.to_string(),
        }
    })
}

/// The first line of a (possibly multi-line) library message.
fn first_line(s: &str) -> String {
    s.lines().next().unwrap_or("").to_string()
}

/// Loads a map file, choosing the reader by extension: `.map` Moving AI,
/// `.yaml`/`.yml` ROS map_server, anything else an image (PNG, JPEG, BMP,
/// PGM/PPM).
pub fn load_map_file(path: &Path) -> Result<OccupancyGrid, IoError> {
    match extension(path).as_str() {
        "map" => load_movingai_map(path),
        "yaml" | "yml" => load_ros_map(path),
        _ => load_image_map(path),
    }
}

/// Saves a map file, choosing the writer by extension: `.map` Moving AI,
/// `.yaml`/`.yml` ROS map_server (with a `.pgm` beside it), anything else an
/// image (PNG, BMP, JPEG, PGM).
pub fn save_map_file(map: &OccupancyGrid, path: &Path) -> Result<(), IoError> {
    match extension(path).as_str() {
        "map" => save_movingai_map(map, path),
        "yaml" | "yml" => save_ros_map(map, path),
        _ => save_image_map(map, path),
    }
}

/// The map the project ships as `maps/default.png`: 640 × 400 cells, the
/// patent's window, with the block and the pocket of its figures. Embedded
/// so the CLI's demo and the GUI's first window need no file.
pub const DEFAULT_MAP_PNG: &[u8] = include_bytes!("../../../../maps/default.png");

/// Decodes [`DEFAULT_MAP_PNG`]. It always decodes; the error is kept so
/// callers handle it like any other map instead of panicking.
pub fn default_map() -> Result<OccupancyGrid, IoError> {
    load_image_map_bytes(DEFAULT_MAP_PNG, "maps/default.png", MAX_IMAGE_SIDE)
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_default_map_is_the_patents_640_by_400_window() {
        let map = super::default_map().expect("the shipped map decodes");
        assert_eq!((map.width(), map.height(), map.cell_size()), (640, 400, 1.0));
        let file = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../maps/default.png"));
        assert_eq!(super::load_image_map(file).expect("maps/default.png"), map);
    }
}
