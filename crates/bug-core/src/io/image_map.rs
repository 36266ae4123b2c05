//! Image maps: PNG, JPEG, BMP and PNM through the `image` crate.
//!
//! Grey < 128 is an obstacle (colour is converted to Rec. 601 luma first;
//! transparent pixels count as free). Images larger than [`MAX_IMAGE_SIDE`]
//! on a side are refused from their header, before any pixel is decoded.

use alloc::string::ToString;
use alloc::vec::Vec;
use std::io::Cursor;
use std::path::Path;

use image::{DynamicImage, GrayImage, ImageReader, Luma};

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
    let (width, height, cells) = image_cells_bytes(bytes, name, limit)?;
    OccupancyGrid::from_cells(width, height, 1.0, Vector::zeros(), cells).map_err(|source| IoError::Map {
        path: name.to_string(),
        source,
    })
}

/// Decodes image bytes to their size and obstacle flags (row-major from
/// the top row), without a grid's distance field; `name` labels errors,
/// `limit` caps each side. Grey and colour pixels are read where they are
/// decoded; only other layouts (16-bit, float) are converted to RGBA first.
pub fn image_cells_bytes(bytes: &[u8], name: &str, limit: u32) -> Result<(u32, u32, Vec<bool>), IoError> {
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
    let cells: Vec<bool> = match &img {
        DynamicImage::ImageLuma8(g) => g.pixels().map(|p| obstacle([p.0[0]; 3], 255)).collect(),
        DynamicImage::ImageLumaA8(g) => g.pixels().map(|p| obstacle([p.0[0]; 3], p.0[1])).collect(),
        DynamicImage::ImageRgb8(c) => c.pixels().map(|p| obstacle(p.0, 255)).collect(),
        DynamicImage::ImageRgba8(c) => c.pixels().map(|p| obstacle([p.0[0], p.0[1], p.0[2]], p.0[3])).collect(),
        other => other
            .to_rgba8()
            .pixels()
            .map(|p| obstacle([p.0[0], p.0[1], p.0[2]], p.0[3]))
            .collect(),
    };
    Ok((width, height, cells))
}

/// Whether a pixel is an obstacle: Rec. 601 luma, on a white background
/// for transparent pixels, below [`OBSTACLE_THRESHOLD`].
fn obstacle([r, g, b]: [u8; 3], a: u8) -> bool {
    let luma = (299 * u32::from(r) + 587 * u32::from(g) + 114 * u32::from(b)) / 1000;
    let alpha = u32::from(a);
    let grey = (luma * alpha + 255 * (255 - alpha)) / 255;
    grey < u32::from(OBSTACLE_THRESHOLD)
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
    let failed = |e: image::ImageError| IoError::File {
        path: path.display().to_string(),
        message: e.to_string(),
    };
    let format = image::ImageFormat::from_path(path).map_err(failed)?;
    let mut bytes = Cursor::new(Vec::new());
    map_to_image(map).write_to(&mut bytes, format).map_err(failed)?;
    // Encoded in memory, then written whole (see `write_bytes`).
    super::write_bytes(path, &bytes.into_inner())
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::format;
    use alloc::vec;

    /// CRC-32 (IEEE) as PNG chunks need it, bit by bit.
    fn crc32(bytes: &[u8]) -> u32 {
        let mut crc = 0xFFFF_FFFFu32;
        for &b in bytes {
            crc ^= u32::from(b);
            for _ in 0..8 {
                crc = if crc & 1 == 1 {
                    (crc >> 1) ^ 0xEDB8_8320
                } else {
                    crc >> 1
                };
            }
        }
        !crc
    }

    /// A PNG signature, an IHDR claiming `w` × `h`, and no pixel data.
    fn png_header_only(w: u32, h: u32) -> Vec<u8> {
        let mut out = vec![0x89, b'P', b'N', b'G', 0x0D, 0x0A, 0x1A, 0x0A];
        let mut chunk = b"IHDR".to_vec();
        chunk.extend_from_slice(&w.to_be_bytes());
        chunk.extend_from_slice(&h.to_be_bytes());
        chunk.extend_from_slice(&[8, 0, 0, 0, 0]); // 8-bit grey, no interlace
        out.extend_from_slice(&13u32.to_be_bytes());
        out.extend_from_slice(&chunk);
        out.extend_from_slice(&crc32(&chunk).to_be_bytes());
        // An empty IDAT: the decoder reads the header up to the first one.
        out.extend_from_slice(&0u32.to_be_bytes());
        out.extend_from_slice(b"IDAT");
        out.extend_from_slice(&crc32(b"IDAT").to_be_bytes());
        out
    }

    #[test]
    fn oversized_image_is_refused_from_its_header() {
        let bytes = png_header_only(9000, 100);
        let e = load_image_map_bytes(&bytes, "big.png", MAX_IMAGE_SIDE).expect_err("too large");
        assert_eq!(
            format!("{e}"),
            "big.png: image is 9000 x 100, larger than the limit 8192 x 8192"
        );
    }

    #[test]
    fn corrupt_bytes_name_the_file() {
        let e = load_image_map_bytes(b"not an image at all", "junk.png", MAX_IMAGE_SIDE).expect_err("junk");
        assert!(format!("{e}").starts_with("junk.png: not a readable image"), "{e}");
        let mut truncated = png_header_only(4, 4);
        truncated.truncate(20);
        assert!(load_image_map_bytes(&truncated, "cut.png", MAX_IMAGE_SIDE).is_err());
    }

    #[test]
    fn dark_colour_pixels_are_obstacles_and_png_round_trips() {
        // Red (luma 76) is an obstacle, yellow (luma 226) and transparent
        // black are free.
        let mut img = image::RgbaImage::new(3, 1);
        img.put_pixel(0, 0, image::Rgba([255, 0, 0, 255]));
        img.put_pixel(1, 0, image::Rgba([255, 255, 0, 255]));
        img.put_pixel(2, 0, image::Rgba([0, 0, 0, 0]));
        let mut bytes = Cursor::new(Vec::new());
        img.write_to(&mut bytes, image::ImageFormat::Png).expect("encode");
        let map = load_image_map_bytes(bytes.get_ref(), "c.png", MAX_IMAGE_SIDE).expect("decode");
        assert_eq!(map.cells(), &[true, false, false]);
        let again = load_image_map_bytes(&map_to_png_bytes(&map).expect("png"), "m.png", MAX_IMAGE_SIDE).expect("map");
        assert_eq!(again.cells(), map.cells());
    }
}
