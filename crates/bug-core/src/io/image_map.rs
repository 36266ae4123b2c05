//! Image maps: PNG, JPEG, BMP and PNM through the `image` crate.
//!
//! Grey < 128 is an obstacle (colour is converted to Rec. 601 luma first;
//! transparent pixels count as free). Images larger than [`MAX_IMAGE_SIDE`]
//! on a side are refused from their header, before any pixel is decoded.

use alloc::string::ToString;
use alloc::vec::Vec;
use std::io::Cursor;
use std::path::Path;

use image::{GrayImage, ImageReader, Luma};

use super::IoError;
use crate::geom::Vector;
use crate::map::OccupancyGrid;

/// Largest accepted image side, in pixels (8192 × 8192 by default).
pub const MAX_IMAGE_SIDE: u32 = 8192;

/// Grey levels below this are obstacles.
pub const OBSTACLE_THRESHOLD: u8 = 128;

/// Loads an image file as a map with cell size 1 and origin (0, 0).
pub fn load_image_map(path: &Path) -> Result<OccupancyGrid, IoError> {
    let name = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| IoError::File {
        path: name.clone(),
        message: e.to_string(),
    })?;
    load_image_map_bytes(&bytes, &name, MAX_IMAGE_SIDE)
}

/// Decodes image bytes as a map; `name` labels errors, `limit` caps each side.
pub fn load_image_map_bytes(bytes: &[u8], name: &str, limit: u32) -> Result<OccupancyGrid, IoError> {
    let bad = |e: &dyn core::fmt::Display| IoError::BadImage {
        path: name.to_string(),
        message: e.to_string(),
    };
    let reader = ImageReader::new(Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| bad(&e))?;
    if reader.format().is_none() {
        return Err(bad(&"unknown format"));
    }
    let (width, height) = reader.into_dimensions().map_err(|e| bad(&e))?;
    if width > limit || height > limit {
        return Err(IoError::TooLarge {
            path: name.to_string(),
            width,
            height,
            limit,
        });
    }
    let img = ImageReader::new(Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| bad(&e))?
        .decode()
        .map_err(|e| bad(&e))?;
    let rgba = img.to_rgba8();
    let cells: Vec<bool> = rgba
        .pixels()
        .map(|p| {
            let [r, g, b, a] = p.0;
            // Rec. 601 luma on a white background for transparent pixels.
            let luma = (299 * u32::from(r) + 587 * u32::from(g) + 114 * u32::from(b)) / 1000;
            let alpha = u32::from(a);
            let grey = (luma * alpha + 255 * (255 - alpha)) / 255;
            grey < u32::from(OBSTACLE_THRESHOLD)
        })
        .collect();
    OccupancyGrid::from_cells(width, height, 1.0, Vector::zeros(), cells).map_err(|source| IoError::Map {
        path: name.to_string(),
        source,
    })
}

/// The map as a greyscale image: obstacle black, free white.
pub fn map_to_image(map: &OccupancyGrid) -> GrayImage {
    let mut img = GrayImage::new(map.width(), map.height());
    for (i, px) in img.pixels_mut().enumerate() {
        *px = Luma([if map.cells()[i] { 0 } else { 255 }]);
    }
    img
}

/// Encodes the map as PNG bytes.
pub fn map_to_png_bytes(map: &OccupancyGrid) -> Result<Vec<u8>, IoError> {
    let mut out = Cursor::new(Vec::new());
    map_to_image(map)
        .write_to(&mut out, image::ImageFormat::Png)
        .map_err(|e| IoError::File {
            path: "<png>".to_string(),
            message: e.to_string(),
        })?;
    Ok(out.into_inner())
}

/// Saves the map as an image; the format follows the extension.
pub fn save_image_map(map: &OccupancyGrid, path: &Path) -> Result<(), IoError> {
    map_to_image(map).save(path).map_err(|e| IoError::File {
        path: path.display().to_string(),
        message: e.to_string(),
    })
}
