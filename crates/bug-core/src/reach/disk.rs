//! The two disks the verdict is decided with, and the clearance each needs
//! at a cell centre.

use core::f64::consts::SQRT_2;

use crate::collision::Body;

/// Slack, in cells, taken off the inscribed disk's radius so that rounding
/// never turns a cell the car can occupy into a blocked one: far more than
/// the f32 rounding of the distance field (relative 2⁻²⁴, i.e. under 10⁻⁴
/// cells on a 1000-cell map) and the collision block's touch tolerance
/// (10⁻⁹).
pub const INSCRIBED_SLACK_CELLS: f64 = 1e-3;

/// Which disk a path length belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Disk {
    /// The disk around the whole body (circumradius, half the diagonal),
    /// grown by the collision block's cell margin: the car fits at every
    /// heading wherever its centre can go.
    Circumscribed,
    /// The disk inside the body (half its smaller side): wherever the car
    /// can be, this disk can be.
    Inscribed,
}

impl Disk {
    /// The lower-case name used in reports (`circumscribed`, `inscribed`).
    pub fn name(self) -> &'static str {
        match self {
            Disk::Circumscribed => "circumscribed",
            Disk::Inscribed => "inscribed",
        }
    }
}

/// The clearance thresholds, world units, compared with a cell centre's
/// clearance (its distance to the nearest obstacle cell centre, the map's
/// exact distance field): a cell lets a disk through when its clearance is
/// strictly greater than the disk's threshold.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiskRadii {
    /// Threshold of [`Disk::Circumscribed`]: half the body diagonal plus
    /// √2 × the cell size. This is exactly the quick accept of
    /// [`crate::collision::body_collides`]: a pose whose cell centre has
    /// more clearance than this collides at no heading.
    pub circumscribed: f64,
    /// Threshold of [`Disk::Inscribed`]: half the body's smaller side less
    /// [`INSCRIBED_SLACK_CELLS`] cells.
    pub inscribed: f64,
}

impl DiskRadii {
    /// The thresholds for `body` on a grid of cells of side `cell_size`.
    pub fn new(body: &Body, cell_size: f64) -> Self {
        Self {
            circumscribed: body.half_diagonal() + cell_size * SQRT_2,
            inscribed: 0.5 * body.length.min(body.width) - INSCRIBED_SLACK_CELLS * cell_size,
        }
    }

    /// The threshold of `disk`.
    pub fn of(&self, disk: Disk) -> f64 {
        match disk {
            Disk::Circumscribed => self.circumscribed,
            Disk::Inscribed => self.inscribed,
        }
    }
}
