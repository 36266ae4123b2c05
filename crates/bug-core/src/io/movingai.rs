//! Moving AI grid benchmarks: `.map` grids and their `.scen` problem lists
//! (N. Sturtevant, "Benchmarks for Grid-Based Pathfinding", 2012).
//!
//! A `.map` is a four-line header — `type octile`, `height H`, `width W`,
//! `map` — then H rows of W characters. `.` (ground), `G` (ground) and `S`
//! (swamp) are passable; `@` and `O` (out of bounds), `T` (trees) and `W`
//! (water) are obstacles. Swamp is passable in the benchmarks' own rules, so
//! it stays free here; water is only passable from water there, which a
//! ground vehicle never is, so it is an obstacle. Line endings may be LF or
//! CRLF.
//!
//! A `.scen` starts with `version 1` (or `version 1.0`), then one problem a
//! line: `bucket map width height start_x start_y goal_x goal_y optimal`,
//! separated by tabs or spaces. Coordinates are (column, row) with row 0 at
//! the top, exactly the grid's own (col, row), so a problem's start is the
//! centre of [`OccupancyGrid::cell_center`]`(x, y)` in the world frame and
//! its optimal length (8-connected, diagonal √2, no corner cutting) is in
//! cells: multiply by the cell size for world units.

use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;
use core::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::{IoError, MAX_IMAGE_SIDE, read_text, write_bytes};
use crate::geom::{Point, Vector};
use crate::map::OccupancyGrid;

/// Whether a Moving AI terrain character is passable (`None`: not a terrain
/// character).
pub fn movingai_passable(c: char) -> Option<bool> {
    match c {
        '.' | 'G' | 'S' => Some(true),
        '@' | 'O' | 'T' | 'W' => Some(false),
        _ => None,
    }
}

fn parse_err(name: &str, line: usize, message: impl Into<String>) -> IoError {
    IoError::Parse {
        path: name.to_string(),
        line,
        message: message.into(),
    }
}

/// Reads `key N` from header line `line`.
fn header_number(name: &str, line: usize, text: Option<&str>, key: &str) -> Result<u32, IoError> {
    let text = text.ok_or_else(|| parse_err(name, line, format!("missing '{key} N' header line")))?;
    let mut parts = text.split_whitespace();
    let (k, v) = (parts.next(), parts.next());
    if k != Some(key) || parts.next().is_some() {
        return Err(parse_err(
            name,
            line,
            format!("expected '{key} N', found '{}'", text.trim()),
        ));
    }
    let n: u32 = v
        .and_then(|v| v.parse().ok())
        .ok_or_else(|| parse_err(name, line, format!("'{}' is not a whole number", v.unwrap_or(""))))?;
    if n == 0 || n > MAX_IMAGE_SIDE {
        return Err(parse_err(
            name,
            line,
            format!("{key} {n} is outside 1..={MAX_IMAGE_SIDE}"),
        ));
    }
    Ok(n)
}

/// Parses the text of a `.map` file as a grid with cell size 1 and origin
/// (0, 0); `name` labels errors, which give the 1-based line.
pub fn parse_movingai_map(text: &str, name: &str) -> Result<OccupancyGrid, IoError> {
    let mut lines = text.lines().map(|l| l.strip_suffix('\r').unwrap_or(l));
    let kind = lines.next().unwrap_or("");
    if kind.split_whitespace().next() != Some("type") {
        return Err(parse_err(
            name,
            1,
            format!("expected 'type octile', found '{}'", kind.trim()),
        ));
    }
    let height = header_number(name, 2, lines.next(), "height")?;
    let width = header_number(name, 3, lines.next(), "width")?;
    if lines.next().map(str::trim) != Some("map") {
        return Err(parse_err(name, 4, "expected the line 'map'"));
    }
    let mut cells = Vec::with_capacity(width as usize * height as usize);
    let mut rows = 0u32;
    for (i, row) in lines.enumerate() {
        let line = i + 5;
        if rows == height {
            if row.trim().is_empty() {
                continue;
            }
            return Err(parse_err(
                name,
                line,
                format!("more than the {height} rows the header gives"),
            ));
        }
        let got = row.chars().count();
        if got != width as usize {
            return Err(parse_err(
                name,
                line,
                format!("row has {got} characters, expected {width}"),
            ));
        }
        for (col, c) in row.chars().enumerate() {
            let free = movingai_passable(c)
                .ok_or_else(|| parse_err(name, line, format!("column {}: unknown terrain '{c}'", col + 1)))?;
            cells.push(!free);
        }
        rows += 1;
    }
    if rows < height {
        return Err(parse_err(
            name,
            rows as usize + 5,
            format!("only {rows} rows, the header gives height {height}"),
        ));
    }
    OccupancyGrid::from_cells(width, height, 1.0, Vector::zeros(), cells).map_err(|source| IoError::Map {
        path: name.to_string(),
        source,
    })
}

/// Loads a `.map` file (cell size 1, origin (0, 0)).
pub fn load_movingai_map(path: &Path) -> Result<OccupancyGrid, IoError> {
    let name = path.display().to_string();
    parse_movingai_map(&read_text(path)?, &name)
}

/// The grid as `.map` text: `.` free, `@` obstacle (cell size and origin
/// are not part of the format).
pub fn movingai_map_string(map: &OccupancyGrid) -> String {
    let (w, h) = (map.width() as usize, map.height() as usize);
    let mut s = String::with_capacity((w + 1) * h + 48);
    let _ = write!(s, "type octile\nheight {h}\nwidth {w}\nmap\n");
    for row in map.cells().chunks(w) {
        s.extend(row.iter().map(|&o| if o { '@' } else { '.' }));
        s.push('\n');
    }
    s
}

/// Saves the grid as a `.map` file.
pub fn save_movingai_map(map: &OccupancyGrid, path: &Path) -> Result<(), IoError> {
    write_bytes(path, movingai_map_string(map).as_bytes())
}

/// One problem of a `.scen` file.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenEntry {
    /// 1-based line in the file (0 when built in code).
    pub line: usize,
    /// Difficulty bucket (optimal length / 4, rounded down, in the benchmarks).
    pub bucket: u32,
    /// The map field as written (often a repository path; match on its file name).
    pub map: String,
    /// Map width the problem is for.
    pub map_width: u32,
    /// Map height the problem is for.
    pub map_height: u32,
    /// Start cell (column, row), row 0 at the top.
    pub start: (u32, u32),
    /// Goal cell (column, row).
    pub goal: (u32, u32),
    /// Optimal 8-connected path length, in cells.
    pub optimal: f64,
}

impl ScenEntry {
    /// The map field's file name (`maps/dao/arena.map` → `arena.map`).
    pub fn map_file_name(&self) -> &str {
        self.map.rsplit(['/', '\\']).next().unwrap_or(&self.map)
    }

    /// World centre of the start cell on `map`.
    pub fn start_point(&self, map: &OccupancyGrid) -> Point {
        map.cell_center(i64::from(self.start.0), i64::from(self.start.1))
    }

    /// World centre of the goal cell on `map`.
    pub fn goal_point(&self, map: &OccupancyGrid) -> Point {
        map.cell_center(i64::from(self.goal.0), i64::from(self.goal.1))
    }

    /// The optimal length in world units of `map` (cells × cell size).
    pub fn optimal_world(&self, map: &OccupancyGrid) -> f64 {
        self.optimal * map.cell_size()
    }
}

/// A parsed `.scen` file.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenFile {
    /// The version field (`1` or `1.0`).
    pub version: String,
    /// The problems, in file order.
    pub entries: Vec<ScenEntry>,
}

fn field<T: core::str::FromStr>(name: &str, line: usize, what: &str, text: &str) -> Result<T, IoError> {
    text.parse()
        .map_err(|_| parse_err(name, line, format!("{what} '{text}' is not a valid number")))
}

/// Parses the text of a `.scen` file; errors give the 1-based line.
pub fn parse_scen(text: &str, name: &str) -> Result<ScenFile, IoError> {
    let mut lines = text.lines().map(|l| l.strip_suffix('\r').unwrap_or(l));
    let first = lines.next().unwrap_or("");
    let mut head = first.split_whitespace();
    let version = match (head.next(), head.next(), head.next()) {
        (Some("version"), Some(v), None) => v.to_string(),
        _ => {
            return Err(parse_err(
                name,
                1,
                format!("expected 'version 1', found '{}'", first.trim()),
            ));
        }
    };
    let mut entries = Vec::new();
    for (i, text) in lines.enumerate() {
        let line = i + 2;
        if text.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = text.split_whitespace().collect();
        if f.len() != 9 {
            return Err(parse_err(
                name,
                line,
                format!(
                    "expected 9 fields (bucket map width height start_x start_y goal_x goal_y optimal), found {}",
                    f.len()
                ),
            ));
        }
        let e = ScenEntry {
            line,
            bucket: field(name, line, "bucket", f[0])?,
            map: f[1].to_string(),
            map_width: field(name, line, "width", f[2])?,
            map_height: field(name, line, "height", f[3])?,
            start: (field(name, line, "start x", f[4])?, field(name, line, "start y", f[5])?),
            goal: (field(name, line, "goal x", f[6])?, field(name, line, "goal y", f[7])?),
            optimal: field(name, line, "optimal length", f[8])?,
        };
        let inside = |(x, y): (u32, u32)| x < e.map_width && y < e.map_height;
        if !inside(e.start) || !inside(e.goal) {
            return Err(parse_err(
                name,
                line,
                format!("start or goal lies outside the {} x {} map", e.map_width, e.map_height),
            ));
        }
        if !(e.optimal.is_finite() && e.optimal >= 0.0) {
            return Err(parse_err(
                name,
                line,
                format!("optimal length {} is invalid", e.optimal),
            ));
        }
        entries.push(e);
    }
    Ok(ScenFile { version, entries })
}

/// Loads a `.scen` file.
pub fn load_scen(path: &Path) -> Result<ScenFile, IoError> {
    let name = path.display().to_string();
    parse_scen(&read_text(path)?, &name)
}

/// The file as `.scen` text (tab-separated, optimal length with 8 decimals).
pub fn scen_string(scen: &ScenFile) -> String {
    let mut s = format!("version {}\n", scen.version);
    for e in &scen.entries {
        let _ = writeln!(
            s,
            "{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{:.8}",
            e.bucket, e.map, e.map_width, e.map_height, e.start.0, e.start.1, e.goal.0, e.goal.1, e.optimal
        );
    }
    s
}

/// Saves a `.scen` file.
pub fn save_scen(scen: &ScenFile, path: &Path) -> Result<(), IoError> {
    write_bytes(path, scen_string(scen).as_bytes())
}

/// Finds the map a `.scen` problem names, by file name: first in each of
/// `dirs`, then beside the `.scen`, then in `../maps/` from it.
pub fn find_scen_map(scen_path: &Path, entry: &ScenEntry, dirs: &[PathBuf]) -> Result<PathBuf, IoError> {
    let file = entry.map_file_name();
    let here = scen_path.parent().unwrap_or_else(|| Path::new(""));
    let mut searched: Vec<PathBuf> = dirs.to_vec();
    searched.push(here.to_path_buf());
    searched.push(here.join("../maps"));
    for dir in &searched {
        let candidate = dir.join(file);
        if candidate.is_file() {
            return Ok(candidate);
        }
    }
    let looked: Vec<String> = searched
        .iter()
        .map(|d| {
            let s = d.display().to_string();
            if s.is_empty() { String::from(".") } else { s }
        })
        .collect();
    Err(IoError::MissingMap {
        path: scen_path.display().to_string(),
        line: entry.line,
        map: entry.map.clone(),
        searched: looked.join(", "),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const TINY: &str = "type octile\nheight 3\nwidth 4\nmap\n.@..\nGTSW\n...O\n";

    #[test]
    fn tiny_map_reads_terrain_and_frame() {
        let g = parse_movingai_map(TINY, "tiny.map").expect("parses");
        assert_eq!((g.width(), g.height(), g.cell_size()), (4, 3, 1.0));
        let blocked: Vec<bool> = g.cells().to_vec();
        #[rustfmt::skip]
        let expected = [
            false, true, false, false,
            false, true, false, true,
            false, false, false, true,
        ];
        assert_eq!(blocked, expected);
        // Row 0 of the file is the top of the world: (1, 0) is at y = 2.5.
        assert!(g.is_occupied_at(Point::new(1.5, 2.5)));
        assert!(!g.is_occupied_at(Point::new(1.5, 0.5)));
    }

    #[test]
    fn map_round_trips_through_text() {
        let g = parse_movingai_map(TINY, "tiny.map").expect("parses");
        let text = movingai_map_string(&g);
        assert_eq!(text, "type octile\nheight 3\nwidth 4\nmap\n.@..\n.@.@\n...@\n");
        assert_eq!(parse_movingai_map(&text, "again").expect("parses").cells(), g.cells());
    }

    #[test]
    fn crlf_is_accepted() {
        let g = parse_movingai_map(&TINY.replace('\n', "\r\n"), "crlf.map").expect("parses");
        assert_eq!(g.width(), 4);
    }

    #[test]
    fn malformed_maps_name_the_line() {
        let msg = |t: &str| format!("{}", parse_movingai_map(t, "bad.map").expect_err("rejected"));
        assert_eq!(
            msg("type octile\nheigth 3\nwidth 4\nmap\n"),
            "bad.map:2: expected 'height N', found 'heigth 3'"
        );
        assert_eq!(
            msg("type octile\nheight 2\nwidth 2\nmap\n..\n.\n"),
            "bad.map:6: row has 1 characters, expected 2"
        );
        assert_eq!(
            msg("type octile\nheight 1\nwidth 2\nmap\n.x\n"),
            "bad.map:5: column 2: unknown terrain 'x'"
        );
        assert_eq!(
            msg("type octile\nheight 3\nwidth 2\nmap\n..\n"),
            "bad.map:6: only 1 rows, the header gives height 3"
        );
        assert_eq!(
            msg("type octile\nheight 1\nwidth 9999\nmap\n"),
            "bad.map:3: width 9999 is outside 1..=8192"
        );
    }

    #[test]
    fn scen_reads_fields_and_world_points() {
        let text = "version 1\n0\tmaps/x/tiny.map\t4\t3\t0\t0\t3\t0\t3.41421356\n\n";
        let s = parse_scen(text, "t.scen").expect("parses");
        assert_eq!(s.version, "1");
        let e = &s.entries[0];
        assert_eq!(
            (e.line, e.map_file_name(), e.start, e.goal),
            (2, "tiny.map", (0, 0), (3, 0))
        );
        let g = parse_movingai_map(TINY, "tiny.map").expect("parses");
        let (a, b) = (e.start_point(&g), e.goal_point(&g));
        assert_eq!((a.x, a.y, b.x, b.y), (0.5, 2.5, 3.5, 2.5));
        let again = parse_scen(&scen_string(&s), "again").expect("parses");
        assert_eq!(again.entries[0].optimal, e.optimal);
        assert_eq!(again.entries[0].goal, e.goal);
    }

    #[test]
    fn malformed_scen_names_the_line() {
        let msg = |t: &str| format!("{}", parse_scen(t, "bad.scen").expect_err("rejected"));
        assert_eq!(msg("versio 1\n"), "bad.scen:1: expected 'version 1', found 'versio 1'");
        assert!(msg("version 1\n0 a.map 4 3 0 0 3 0\n").starts_with("bad.scen:2: expected 9 fields"));
        assert_eq!(
            msg("version 1\n0 a.map 4 3 0 0 3 zero 1.0\n"),
            "bad.scen:2: goal y 'zero' is not a valid number"
        );
        assert_eq!(
            msg("version 1\n\n0 a.map 4 3 0 0 4 0 1.0\n"),
            "bad.scen:3: start or goal lies outside the 4 x 3 map"
        );
    }
}
