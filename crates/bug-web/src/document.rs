//! The document the window edits: map, start, goal, algorithm, parameters
//! and marks — one scenario, saved and opened as one JSON file.
//!
//! Entry points: [`Document`], [`Document::to_json`] / [`Document::from_json`]
//! (the scenario file format, also what `window.bugsim.scenario()` returns),
//! [`Document::scenario`] (the `bug_core::params::Scenario` a run uses).
//!
//! The start heading is kept in degrees and turned into radians exactly as
//! `bugsim run --start X,Y,DEG` does, so the same numbers give the same run
//! in the browser and on the command line.

use base64::Engine as _;
use bug_core::io::{load_image_map_bytes, map_to_png_bytes};
use bug_core::params::UnknownAlgorithm;
use bug_core::prelude::*;
use serde::{Deserialize, Serialize};

/// The map the app opens on (`maps/default.png`, 640 × 400).
pub use bug_core::io::DEFAULT_MAP_PNG;

/// Identifies a bugsim scenario file.
pub const SCENARIO_FORMAT: &str = "bugsim-scenario";

/// The scenario file version this build writes and reads.
pub const SCENARIO_VERSION: u32 = 1;

/// A labelled mark placed on the map with the tool bar's Mark tool.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mark {
    /// World x.
    pub x: f64,
    /// World y.
    pub y: f64,
    /// The label shown beside it.
    pub label: String,
}

/// The start pose as the user gives it: position and heading in degrees.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StartPose {
    /// World x of the car's reference point.
    pub x: f64,
    /// World y of the car's reference point.
    pub y: f64,
    /// Heading in degrees from +X.
    pub theta_deg: f64,
}

impl StartPose {
    /// The engine's pose, converted as `bugsim run --start` converts.
    pub fn pose(&self) -> Pose {
        Pose::new(self.x, self.y, self.theta_deg.to_radians())
    }
}

/// Everything the window edits; see the module docs.
#[derive(Debug, Clone, PartialEq)]
pub struct Document {
    /// The environment map.
    pub map: OccupancyGrid,
    /// Start pose S.
    pub start: StartPose,
    /// Goal T.
    pub goal: Point,
    /// The algorithm Start runs.
    pub algorithm: AlgorithmKind,
    /// Run parameters.
    pub params: Params,
    /// Labelled marks.
    pub marks: Vec<Mark>,
}

/// The algorithm a fresh window selects: polyline Bug when this build has
/// it, else arc Bug, else the first one known.
pub fn default_algorithm() -> AlgorithmKind {
    AlgorithmKind::from_name("polyline-bug")
        .or_else(|| AlgorithmKind::from_name("arc-bug"))
        .or_else(|| AlgorithmKind::ALL.first().copied())
        .unwrap_or(AlgorithmKind::GoToGoal)
}

/// The default map, or a free 640 × 400 map should the shipped picture not
/// decode (it always does; this keeps startup panic-free).
pub fn default_map() -> OccupancyGrid {
    bug_core::io::default_map()
        .or_else(|_| blank_map(640, 400))
        .unwrap_or_else(|_| fallback_map())
}

/// A free map of `width` × `height` cells of side 1 (File → New map), or
/// the core's message if the size is invalid.
pub fn blank_map(width: u32, height: u32) -> Result<OccupancyGrid, bug_core::map::MapError> {
    OccupancyGrid::new(width, height, 1.0, Vector::zeros())
}

/// The smallest map, for when even a fresh map cannot be built: a 1 × 1
/// grid is always valid, so the loop ends on its first turn.
fn fallback_map() -> OccupancyGrid {
    loop {
        if let Ok(m) = OccupancyGrid::new(1, 1, 1.0, Vector::zeros()) {
            return m;
        }
    }
}

impl Default for Document {
    /// The patent's default scenario: `maps/default.png`, start (120, 200)
    /// heading 0°, goal (400, 200) — the walk distance 280 — and the
    /// patent's parameters.
    fn default() -> Self {
        Self {
            map: default_map(),
            start: StartPose {
                x: 120.0,
                y: 200.0,
                theta_deg: 0.0,
            },
            goal: Point::new(400.0, 200.0),
            algorithm: default_algorithm(),
            params: Params::default(),
            marks: Vec::new(),
        }
    }
}

/// Why a scenario file could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ScenarioError {
    /// Not JSON, or JSON of the wrong shape.
    #[error("not a bugsim scenario: {0}")]
    Syntax(String),
    /// The `format` field is not `bugsim-scenario`.
    #[error("not a bugsim scenario: format is '{0}', expected 'bugsim-scenario'")]
    Format(String),
    /// A newer version than this build reads.
    #[error("scenario version {0} is not supported (this build reads version 1)")]
    Version(u32),
    /// No known algorithm has that name (the message lists the known ones).
    #[error(transparent)]
    Algorithm(#[from] UnknownAlgorithm),
    /// The map part does not decode.
    #[error("scenario map: {0}")]
    Map(String),
}

/// The map inside a scenario file: a PNG (base64) or text rows (`#` = obstacle).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapFile {
    /// Width in cells.
    pub width: u32,
    /// Height in cells.
    pub height: u32,
    /// Side of one cell in world units.
    #[serde(default = "one")]
    pub cell_size: f64,
    /// World position of the bottom-left corner.
    #[serde(default)]
    pub origin: [f64; 2],
    /// The map as a PNG, base64 (standard alphabet, padded).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub png_base64: Option<String>,
    /// The map as text rows, top row first: `#` obstacle, `.` free.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rows: Option<Vec<String>>,
}

fn one() -> f64 {
    1.0
}

/// The scenario file, field by field.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Always `bugsim-scenario`.
    pub format: String,
    /// File version (1).
    pub version: u32,
    /// The map.
    pub map: MapFile,
    /// Start pose.
    pub start: StartPose,
    /// Goal [x, y].
    pub goal: [f64; 2],
    /// Algorithm CLI name.
    pub algorithm: String,
    /// Run parameters (missing fields take the patent defaults).
    #[serde(default)]
    pub params: Params,
    /// Labelled marks.
    #[serde(default)]
    pub marks: Vec<Mark>,
}

impl Document {
    /// The scenario a run of this document uses.
    pub fn scenario(&self) -> Scenario {
        Scenario::new(
            self.map.clone(),
            self.start.pose(),
            self.goal,
            self.params.clone(),
            self.algorithm,
        )
    }

    /// The file form of this document (map as a base64 PNG).
    pub fn to_file(&self) -> ScenarioFile {
        let png = map_to_png_bytes(&self.map).ok();
        let (png_base64, rows) = match png {
            Some(bytes) => (Some(base64::engine::general_purpose::STANDARD.encode(bytes)), None),
            None => (None, Some(map_rows(&self.map))),
        };
        let origin = self.map.origin();
        ScenarioFile {
            format: SCENARIO_FORMAT.to_string(),
            version: SCENARIO_VERSION,
            map: MapFile {
                width: self.map.width(),
                height: self.map.height(),
                cell_size: self.map.cell_size(),
                origin: [origin.x, origin.y],
                png_base64,
                rows,
            },
            start: self.start,
            goal: [self.goal.x, self.goal.y],
            algorithm: self.algorithm.name().to_string(),
            params: self.params.clone(),
            marks: self.marks.clone(),
        }
    }

    /// The scenario file as pretty JSON (File → Save scenario).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(&self.to_file()).unwrap_or_default()
    }

    /// Reads a scenario file. Parameters are read as given; the caller
    /// validates them before a run.
    pub fn from_json(text: &str) -> Result<Self, ScenarioError> {
        let file: ScenarioFile = serde_json::from_str(text).map_err(|e| ScenarioError::Syntax(e.to_string()))?;
        Self::from_file(file)
    }

    /// Builds a document from its file form.
    pub fn from_file(file: ScenarioFile) -> Result<Self, ScenarioError> {
        if file.format != SCENARIO_FORMAT {
            return Err(ScenarioError::Format(file.format));
        }
        if file.version != SCENARIO_VERSION {
            return Err(ScenarioError::Version(file.version));
        }
        let algorithm: AlgorithmKind = file.algorithm.parse()?;
        let map = decode_map(&file.map)?;
        Ok(Self {
            map,
            start: file.start,
            goal: Point::new(file.goal[0], file.goal[1]),
            algorithm,
            params: file.params,
            marks: file.marks,
        })
    }
}

/// The map as text rows, top row first: `#` obstacle, `.` free.
pub fn map_rows(map: &OccupancyGrid) -> Vec<String> {
    let w = map.width() as usize;
    map.cells()
        .chunks(w.max(1))
        .map(|row| row.iter().map(|&o| if o { '#' } else { '.' }).collect())
        .collect()
}

fn decode_map(m: &MapFile) -> Result<OccupancyGrid, ScenarioError> {
    let origin = Vector::new(m.origin[0], m.origin[1]);
    let grid = match (&m.png_base64, &m.rows) {
        (Some(b64), _) => {
            let bytes = base64::engine::general_purpose::STANDARD
                .decode(b64.trim())
                .map_err(|e| ScenarioError::Map(format!("png_base64 is not base64: {e}")))?;
            let g = load_image_map_bytes(&bytes, "png_base64", bug_core::io::MAX_IMAGE_SIDE)
                .map_err(|e| ScenarioError::Map(e.to_string()))?;
            OccupancyGrid::from_cells(g.width(), g.height(), m.cell_size, origin, g.cells().to_vec())
                .map_err(|e| ScenarioError::Map(e.to_string()))?
        }
        (None, Some(rows)) => {
            let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
            let g = OccupancyGrid::from_text(&refs).map_err(|e| ScenarioError::Map(e.to_string()))?;
            OccupancyGrid::from_cells(g.width(), g.height(), m.cell_size, origin, g.cells().to_vec())
                .map_err(|e| ScenarioError::Map(e.to_string()))?
        }
        (None, None) => return Err(ScenarioError::Map("neither png_base64 nor rows is given".to_string())),
    };
    if grid.width() != m.width || grid.height() != m.height {
        return Err(ScenarioError::Map(format!(
            "the picture is {} x {}, but width x height says {} x {}",
            grid.width(),
            grid.height(),
            m.width,
            m.height
        )));
    }
    Ok(grid)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_document_is_the_patent_scenario() {
        let d = Document::default();
        assert_eq!((d.map.width(), d.map.height()), (640, 400));
        assert_eq!(d.scenario().straight_distance(), 280.0);
        d.scenario().validate().expect("default scenario runs");
    }

    /// Found by the `web_scenario` fuzz target: a cell size written with 21
    /// digits parsed one ULP away from what its own save wrote, so the
    /// scenario did not read back the same (serde_json's fast float path).
    #[test]
    fn cell_size_2_18446744073709551615_reads_back_bit_for_bit() {
        let mut file = Document::default().to_file();
        file.map.cell_size = 1.0;
        let text = serde_json::to_string(&file)
            .expect("json")
            .replace("\"cell_size\":1.0", "\"cell_size\":2.18446744073709551615");
        let d = Document::from_json(&text).expect("reads");
        // The nearest double, as Python's correctly rounded float() gives it.
        assert_eq!(d.map.cell_size(), 2.1844674407370954);
        let again = Document::from_json(&d.to_json()).expect("reads back");
        assert_eq!(again.map.cell_size().to_bits(), d.map.cell_size().to_bits());
        assert_eq!(again, d);
    }

    #[test]
    fn json_round_trip_keeps_everything() {
        let mut d = Document::default();
        d.map.edit(|e| e.fill_rect(10, 10, 20, 30, true));
        d.marks.push(Mark {
            x: 5.0,
            y: 6.0,
            label: "door".into(),
        });
        d.params.rho = 1.5;
        let back = Document::from_json(&d.to_json()).expect("reads its own file");
        assert_eq!(back, d);
    }

    #[test]
    fn rows_maps_and_bad_files_are_read_or_rejected() {
        let text = r##"{"format":"bugsim-scenario","version":1,
            "map":{"width":3,"height":2,"rows":["#..","..."]},
            "start":{"x":1,"y":1,"theta_deg":0},"goal":[2,1],"algorithm":"go-to-goal"}"##;
        let d = Document::from_json(text).expect("rows map");
        assert!(d.map.is_occupied(0, 0) && !d.map.is_occupied(1, 0));
        let bad = text.replace("go-to-goal", "warp-drive");
        let e = Document::from_json(&bad).expect_err("unknown algorithm");
        assert!(e.to_string().starts_with("unknown algorithm 'warp-drive'"), "{e}");
        assert!(matches!(Document::from_json("{nope"), Err(ScenarioError::Syntax(_))));
        let wrong = text.replace("\"width\":3", "\"width\":4");
        assert!(matches!(Document::from_json(&wrong), Err(ScenarioError::Map(_))));
    }
}
