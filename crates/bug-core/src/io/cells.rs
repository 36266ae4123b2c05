//! A map file's [`MapCells`] alone, without the distance field that an
//! [`OccupancyGrid`](crate::map::OccupancyGrid) computes on every load:
//! what a summary of the file (`bugsim map info`) needs. An 8192 × 8192
//! image then costs its decoded pixels and one flag a cell, not an RGBA
//! copy and an exact Euclidean distance transform.

use std::path::Path;

use super::image_map::{MAX_IMAGE_SIDE, image_cells_bytes};
use super::{IoError, extension, load_map_file};
use crate::geom::Vector;
use crate::map::MapCells;
use alloc::string::ToString;

/// Loads a map file's cells, choosing the reader by extension as
/// [`load_map_file`] does. Images are decoded straight to cells; Moving AI
/// and ROS maps go through their grid readers (their files are grids
/// already, and small beside the images this is for).
pub fn load_map_cells(path: &Path) -> Result<MapCells, IoError> {
    match extension(path).as_str() {
        "map" | "yaml" | "yml" => load_map_file(path).map(|m| MapCells::from(&m)),
        _ => {
            let name = path.display().to_string();
            let bytes = std::fs::read(path).map_err(|e| IoError::File {
                path: name.clone(),
                message: e.to_string(),
            })?;
            let (width, height, cells) = image_cells_bytes(&bytes, &name, MAX_IMAGE_SIDE)?;
            Ok(MapCells {
                width,
                height,
                cell_size: 1.0,
                origin: Vector::zeros(),
                cells,
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::{format, vec};
    use image::{Luma, Rgba, RgbaImage};

    fn written(name: &str, img: &image::DynamicImage) -> std::path::PathBuf {
        let path = std::env::temp_dir().join(format!("bugsim-cells-{}-{name}", std::process::id()));
        img.save(&path).expect("write the test image");
        path
    }

    #[test]
    fn colour_and_transparency_read_by_luma_on_white() {
        // Red: luma 299·255/1000 = 76, an obstacle; transparent black lies
        // on white (255), free; grey 127 an obstacle, 128 free; black at
        // alpha 128: (0·128 + 255·127)/255 = 127, an obstacle.
        let px = [
            [255, 0, 0, 255],
            [0, 0, 0, 0],
            [127, 127, 127, 255],
            [128, 128, 128, 255],
            [0, 0, 0, 128],
        ];
        let img = RgbaImage::from_fn(5, 1, |x, _| Rgba(px[x as usize]));
        let path = written("rgba.png", &img.into());
        let cells = load_map_cells(&path).expect("the image");
        assert_eq!(cells.cells, vec![true, false, true, false, true]);
        assert_eq!((cells.width, cells.height, cells.cell_size), (5, 1, 1.0));
        assert_eq!(
            cells,
            MapCells::from(&super::super::load_image_map(&path).expect("grid"))
        );
        let _ = std::fs::remove_file(path);
    }

    #[test]
    fn rows_run_from_the_top_and_grey_images_read_directly() {
        // 2 × 3 grey: the top row black, the others white but one cell.
        let img = image::GrayImage::from_fn(2, 3, |x, y| Luma([if y == 0 || (x, y) == (1, 2) { 0 } else { 255 }]));
        let path = written("grey.png", &img.into());
        let cells = load_map_cells(&path).expect("the image");
        assert_eq!(cells.cells, vec![true, true, false, false, false, true]);
        assert!((cells.free_share() - 0.5).abs() < 1e-12);
        assert_eq!((cells.world_width(), cells.world_height()), (2.0, 3.0));
        let _ = std::fs::remove_file(path);
    }
}
