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

use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;
use std::path::{Path, PathBuf};

use image::codecs::pnm::{PnmEncoder, PnmSubtype, SampleEncoding};
use image::{ExtendedColorType, ImageEncoder, ImageReader};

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

fn parse_err(name: &str, line: usize, message: impl Into<String>) -> IoError {
    IoError::Parse {
        path: name.to_string(),
        line,
        message: message.into(),
    }
}

/// 1-based line where `key:` starts a line of `text` (1 when absent).
fn key_line(text: &str, key: &str) -> usize {
    text.lines()
        .position(|l| {
            l.trim_start()
                .strip_prefix(key)
                .is_some_and(|r| r.trim_start().starts_with(':'))
        })
        .map_or(1, |i| i + 1)
}

fn number(v: &serde_yaml::Value) -> Option<f64> {
    v.as_f64().or_else(|| v.as_i64().map(|i| i as f64))
}

/// Parses a map_server YAML text; errors give the 1-based line.
pub fn parse_ros_yaml(text: &str, name: &str) -> Result<RosMapMeta, IoError> {
    let doc: serde_yaml::Value = serde_yaml::from_str(text).map_err(|e| {
        let line = e.location().map_or(1, |l| l.line());
        parse_err(name, line, crate::io::first_line(&e.to_string()))
    })?;
    let map = doc
        .as_mapping()
        .ok_or_else(|| parse_err(name, 1, "expected a mapping of map_server keys"))?;
    let get = |key: &str| map.get(serde_yaml::Value::from(key));
    let bad = |key: &str, what: &str| parse_err(name, key_line(text, key), format!("{key}: {what}"));
    let image = get("image")
        .ok_or_else(|| parse_err(name, 1, "missing key 'image'"))?
        .as_str()
        .ok_or_else(|| bad("image", "expected a file name"))?;
    let resolution = number(get("resolution").ok_or_else(|| parse_err(name, 1, "missing key 'resolution'"))?)
        .filter(|r| r.is_finite() && *r > 0.0)
        .ok_or_else(|| bad("resolution", "expected a positive number"))?;
    let origin_v = get("origin").ok_or_else(|| parse_err(name, 1, "missing key 'origin'"))?;
    let origin: Vec<f64> = origin_v
        .as_sequence()
        .map(|s| s.iter().filter_map(number).filter(|v| v.is_finite()).collect())
        .unwrap_or_default();
    if origin.len() != 3 || origin_v.as_sequence().map(Vec::len) != Some(3) {
        return Err(bad("origin", "expected [x, y, yaw]"));
    }
    let negate = match get("negate") {
        None => false,
        Some(v) => v
            .as_bool()
            .or_else(|| v.as_i64().filter(|i| *i == 0 || *i == 1).map(|i| i == 1))
            .ok_or_else(|| bad("negate", "expected 0 or 1"))?,
    };
    let thresh = |key: &str, default: f64| -> Result<f64, IoError> {
        match get(key) {
            None => Ok(default),
            Some(v) => number(v)
                .filter(|t| (0.0..=1.0).contains(t))
                .ok_or_else(|| bad(key, "expected a number in [0, 1]")),
        }
    };
    let occupied_thresh = thresh("occupied_thresh", 0.65)?;
    let free_thresh = thresh("free_thresh", 0.196)?;
    if free_thresh > occupied_thresh {
        return Err(bad("free_thresh", "must not exceed occupied_thresh"));
    }
    let mode = match get("mode").map(|m| m.as_str()) {
        None | Some(Some("trinary")) => RosMode::Trinary,
        Some(Some("scale")) => RosMode::Scale,
        Some(Some("raw")) => RosMode::Raw,
        Some(_) => return Err(bad("mode", "expected trinary, scale or raw")),
    };
    Ok(RosMapMeta {
        image: PathBuf::from(image),
        resolution,
        origin: [origin[0], origin[1], origin[2]],
        negate,
        occupied_thresh,
        free_thresh,
        mode,
    })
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

    #[test]
    fn malformed_yaml_names_the_line() {
        let msg = |t: &str| format!("{}", parse_ros_yaml(t, "bad.yaml").expect_err("rejected"));
        assert_eq!(
            msg("image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\n"),
            "bad.yaml:2: resolution: expected a positive number"
        );
        assert_eq!(
            msg("image: m.pgm\nresolution: 0.1\norigin: [0, 0]\n"),
            "bad.yaml:3: origin: expected [x, y, yaw]"
        );
        assert_eq!(
            msg("image: m.pgm\norigin: [0, 0, 0]\n"),
            "bad.yaml:1: missing key 'resolution'"
        );
        assert!(msg("image: m.pgm\nresolution: 0.1\n  bad: : x\norigin: [0,0,0]\n").starts_with("bad.yaml:3: "));
        assert_eq!(
            msg("image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 3\n"),
            "bad.yaml:4: negate: expected 0 or 1"
        );
    }
}
