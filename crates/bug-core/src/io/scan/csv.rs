//! The CSV reader: one scan per line, `x,y,theta,angle_min,angle_increment,
//! r0,r1,...`, an optional header (see [`super`]).

use alloc::string::String;
use alloc::vec::Vec;

use super::{Collector, LoggedScan, Record, check_beams, finite, finite_pose, parse_lines};
use crate::io::IoError;

/// Reads every line of `text` into `out`; a first line whose first field is
/// not a number is the header.
pub(super) fn parse_into(text: &str, out: &mut Collector<'_>) -> Result<(), IoError> {
    let mut first = true;
    parse_lines(text, out, |t, line| {
        let fields: Vec<&str> = t.split(',').map(str::trim).collect();
        let is_first = core::mem::replace(&mut first, false);
        if is_first && fields.first().is_some_and(|f| f.parse::<f64>().is_err()) {
            return Ok(None); // the header
        }
        parse_fields(&fields, line).map(|s| Some(Record::Scan(s)))
    })
}

fn parse_fields(fields: &[&str], line: usize) -> Result<LoggedScan, String> {
    if fields.len() < 6 {
        return Err(alloc::format!(
            "{} fields, expected x,y,theta,angle_min,angle_increment and at least one range",
            fields.len()
        ));
    }
    let num = |k: usize, what: &str| -> Result<f64, String> {
        let f = fields[k];
        f.parse::<f64>()
            .map_err(|_| alloc::format!("{what} (field {}) '{f}' is not a number", k + 1))
    };
    let pose = finite_pose(num(0, "x")?, num(1, "y")?, num(2, "theta")?)?;
    let angle_min = finite("angle_min", num(3, "angle_min")?)?;
    let angle_increment = finite("angle_increment", num(4, "angle_increment")?)?;
    let mut ranges = Vec::with_capacity(fields.len() - 5);
    for (k, f) in fields.iter().enumerate().skip(5) {
        ranges.push(if f.is_empty() { f64::NAN } else { num(k, "range")? });
    }
    check_beams(ranges.len())?;
    Ok(LoggedScan {
        line,
        pose,
        angle_min,
        angle_increment,
        ranges,
        max_range: None,
        timestamp: None,
    })
}
