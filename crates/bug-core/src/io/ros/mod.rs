//! ROS map_server maps: a `.yaml` description beside a `.pgm`/`.png` image.
//!
//! The YAML gives `image` (relative to the YAML), `resolution` (metres per
//! pixel), `origin` [x, y, yaw] (pose of the lower-left pixel's corner),
//! `negate`, `occupied_thresh`, `free_thresh` and optionally `mode`
//! (`trinary`, `scale` or `raw`). As in map_server, a pixel's channels are
//! averaged to v (alpha ignored), p = (255 − v)/255 (p = v/255 when negated),
//! p > occupied_thresh is occupied, p < free_thresh is free and anything
//! between is unknown; in `raw` mode v itself is the occupancy in percent
//! (values above 100 are unknown). **Unknown cells are obstacles**: a vehicle
//! must not plan through space nobody has mapped.
//!
//! Frames: the grid's cell size is the resolution and its origin the YAML's
//! (x, y), so world coordinates are the map's own, in metres, Y up. The yaw
//! is kept in [`RosMapMeta`] but not applied, as most map_server consumers
//! do. Saving writes `NAME.yaml` and `NAME.pgm` (0 occupied, 254 free, as
//! map_saver does) with the grid's cell size and origin.

mod yaml;

use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;
use std::path::{Path, PathBuf};

use image::codecs::pnm::{PnmEncoder, PnmSubtype, SampleEncoding};
use image::{ExtendedColorType, ImageEncoder, ImageReader};

pub use self::yaml::parse_ros_yaml;
use super::{IoError, MAX_IMAGE_SIDE, read_text, write_bytes};
use crate::geom::Vector;
use crate::map::OccupancyGrid;

/// How map_server turns pixel values into occupancy.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RosMode {
    /// Occupied / free / unknown by the thresholds (the default).
    Trinary,
    /// The same thresholds; in between is a graded cost in ROS (unknown here).
    Scale,
    /// The pixel value is the occupancy in percent.
    Raw,
}

/// The fields of a map_server YAML file.
#[derive(Debug, Clone, PartialEq)]
pub struct RosMapMeta {
    /// The image file, as written (relative to the YAML file).
    pub image: PathBuf,
    /// Metres per pixel.
    pub resolution: f64,
    /// Pose (x, y, yaw) of the lower-left pixel.
    pub origin: [f64; 3],
    /// Whether white means occupied.
    pub negate: bool,
    /// Occupancy above this is an obstacle.
    pub occupied_thresh: f64,
    /// Occupancy below this is free.
    pub free_thresh: f64,
    /// Interpretation mode.
    pub mode: RosMode,
}

impl RosMapMeta {
    /// Whether a pixel of grey level `v` is an obstacle (unknown counts as one).
    pub fn is_obstacle(&self, v: u8) -> bool {
        let (occupied, free) = match self.mode {
            RosMode::Raw => {
                if v > 100 {
                    return true;
                }
                let p = f64::from(v) / 100.0;
                (p > self.occupied_thresh, p < self.free_thresh)
            }
            RosMode::Trinary | RosMode::Scale => {
                let v = f64::from(v);
                let p = if self.negate { v / 255.0 } else { (255.0 - v) / 255.0 };
                (p > self.occupied_thresh, p < self.free_thresh)
            }
        };
        occupied || !free
    }
}

/// Decodes an image to averaged grey levels, refusing huge images from
/// their header.
fn read_grey(path: &Path) -> Result<(u32, u32, Vec<u8>), IoError> {
    let name = path.display().to_string();
    let bad = |e: &dyn core::fmt::Display| IoError::BadImage {
        path: name.clone(),
        message: e.to_string(),
    };
    let open = || {
        ImageReader::open(path)
            .map_err(|e| IoError::File {
                path: name.clone(),
                message: e.to_string(),
            })?
            .with_guessed_format()
            .map_err(|e| bad(&e))
    };
    let (width, height) = open()?.into_dimensions().map_err(|e| bad(&e))?;
    if width > MAX_IMAGE_SIDE || height > MAX_IMAGE_SIDE {
        return Err(IoError::TooLarge {
            path: name.clone(),
            width,
            height,
            limit: MAX_IMAGE_SIDE,
        });
    }
    let rgb = open()?.decode().map_err(|e| bad(&e))?.to_rgb8();
    let grey = rgb
        .pixels()
        .map(|p| {
            let [r, g, b] = p.0;
            ((u32::from(r) + u32::from(g) + u32::from(b)) / 3) as u8
        })
        .collect();
    Ok((width, height, grey))
}

/// Loads a map_server map and its description.
pub fn load_ros_map_with_meta(yaml: &Path) -> Result<(OccupancyGrid, RosMapMeta), IoError> {
    let name = yaml.display().to_string();
    let meta = parse_ros_yaml(&read_text(yaml)?, &name)?;
    let image = yaml.parent().unwrap_or_else(|| Path::new("")).join(&meta.image);
    let (width, height, grey) = read_grey(&image).map_err(|e| IoError::Referenced {
        path: name.clone(),
        what: "image",
        source: alloc::boxed::Box::new(e),
    })?;
    let cells = grey.iter().map(|&v| meta.is_obstacle(v)).collect();
    let origin = Vector::new(meta.origin[0], meta.origin[1]);
    // The resolution and origin are the yaml's, so a map they put out of
    // bounds is the yaml's fault.
    let grid = OccupancyGrid::from_cells(width, height, meta.resolution, origin, cells)
        .map_err(|source| IoError::Map { path: name, source })?;
    Ok((grid, meta))
}

/// Loads a map_server map: cell size = resolution, origin = the YAML's (x, y).
pub fn load_ros_map(yaml: &Path) -> Result<OccupancyGrid, IoError> {
    load_ros_map_with_meta(yaml).map(|(g, _)| g)
}

/// Saves `NAME.yaml` and `NAME.pgm` beside it.
pub fn save_ros_map(map: &OccupancyGrid, yaml: &Path) -> Result<(), IoError> {
    let pgm = yaml.with_extension("pgm");
    let pgm_name = pgm
        .file_name()
        .map_or_else(|| String::from("map.pgm"), |n| n.to_string_lossy().into_owned());
    let pixels: Vec<u8> = map.cells().iter().map(|&o| if o { 0 } else { 254 }).collect();
    let mut bytes = Vec::new();
    PnmEncoder::new(&mut bytes)
        .with_subtype(PnmSubtype::Graymap(SampleEncoding::Binary))
        .write_image(&pixels, map.width(), map.height(), ExtendedColorType::L8)
        .map_err(|e| IoError::File {
            path: pgm.display().to_string(),
            message: e.to_string(),
        })?;
    write_bytes(&pgm, &bytes)?;
    let o = map.origin();
    let text = format!(
        "image: {pgm_name}\nmode: trinary\nresolution: {}\norigin: [{}, {}, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
        map.cell_size(),
        o.x,
        o.y
    );
    write_bytes(yaml, text.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    const YAML: &str = "image: m.pgm\nresolution: 0.05\norigin: [-1.0, 2.5, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

    #[test]
    fn thresholds_follow_map_server() {
        let meta = parse_ros_yaml(YAML, "m.yaml").expect("parses");
        assert_eq!(meta.origin, [-1.0, 2.5, 0.0]);
        // 254 free, 0 occupied, 205 unknown (p = 0.196..., above free_thresh).
        assert!(!meta.is_obstacle(254));
        assert!(meta.is_obstacle(0));
        assert!(meta.is_obstacle(205));
        // Levine's grey 216: p = 0.153 < 0.196, free.
        assert!(!meta.is_obstacle(216));
        let negated = RosMapMeta { negate: true, ..meta };
        assert!(negated.is_obstacle(254) && !negated.is_obstacle(0));
    }

    #[test]
    fn raw_mode_reads_percent() {
        let meta = parse_ros_yaml(&(YAML.to_string() + "mode: raw\n"), "m.yaml").expect("parses");
        assert_eq!(meta.mode, RosMode::Raw);
        assert!(!meta.is_obstacle(0) && meta.is_obstacle(100) && meta.is_obstacle(255));
    }
}
