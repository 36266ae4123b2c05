//! `bugsim grid-bug2`: the Robotics Toolbox's grid Bug2 (a point robot,
//! cell to cell, [`bug_core::grid_bug2`]) on a map; prints the cells, the
//! path length, the hit points and the run's wall time, and optionally
//! writes the cells as CSV or the whole result as JSON.

use core::time::Duration;
use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Result, anyhow, bail};
use bug_core::grid_bug2::{Cell, GridBug2, GridBug2Path, ToolboxGrid};
use clap::{Args, ValueEnum};
use serde::Serialize;

use crate::common::{load_map, parse_point, write_text};

/// How cells are written on the command line and in the output.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum CellFrame {
    /// The toolbox's cells: column x, y counted up from the bottom row
    /// (bugsim's world frame in cells).
    Toolbox,
    /// The picture's cells: column, row counted down from the top row.
    Image,
}

/// Arguments of `bugsim grid-bug2`.
#[derive(Debug, Args)]
pub struct GridBug2Args {
    /// The map (any format `bugsim map` reads); one cell per pixel or grid cell.
    #[arg(long)]
    pub map: PathBuf,
    /// Start cell X,Y (integers, in --frame).
    #[arg(long)]
    pub start: String,
    /// Goal cell X,Y (integers, in --frame).
    #[arg(long)]
    pub goal: String,
    /// Frame of the cells given and printed.
    #[arg(long, value_enum, default_value_t = CellFrame::Toolbox)]
    pub frame: CellFrame,
    /// Write the path as CSV (x,y per cell, in --frame).
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Print one JSON object (cells, length, hit and leave points, wall time) instead of text.
    #[arg(long)]
    pub json: bool,
    /// Run this many times and report the median wall time.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..))]
    pub repeat: u32,
    /// Give up after this many moves (default: 8 per cell of the map).
    #[arg(long)]
    pub max_steps: Option<usize>,
}

/// The JSON output: cells in the frame asked for.
#[derive(Debug, Serialize)]
struct JsonReport {
    frame: CellFrame,
    cells: Vec<(i64, i64)>,
    length: f64,
    hit_points: Vec<(i64, i64)>,
    leave_points: Vec<(i64, i64)>,
    runs: u32,
    wall_time_s: f64,
}

/// Runs `bugsim grid-bug2`.
pub fn execute(args: &GridBug2Args) -> Result<()> {
    crate::output::check_outputs(&[("--csv", args.csv.as_deref())])?;
    let map = load_map(&args.map)?;
    let mut planner = GridBug2::new(&map);
    if let Some(n) = args.max_steps {
        planner = planner.with_max_steps(n);
    }
    let framing = Framing {
        grid: planner.grid(),
        frame: args.frame,
    };
    let start = framing.to_toolbox(parse_cell("--start", &args.start)?);
    let goal = framing.to_toolbox(parse_cell("--goal", &args.goal)?);
    let mut times = Vec::with_capacity(args.repeat as usize);
    let mut result = None;
    for _ in 0..args.repeat {
        let t0 = Instant::now();
        let path = planner.run(start, goal).map_err(|e| anyhow!("grid-bug2: {e}"))?;
        times.push(t0.elapsed());
        result = Some(path);
    }
    let path = result.ok_or_else(|| anyhow!("grid-bug2: no run"))?;
    let wall = median(&mut times);
    let show = |cells: &[Cell]| framing.show(cells);
    if let Some(csv) = &args.csv {
        write_text(csv, &csv_text(&show(&path.cells), args.frame))?;
    }
    if args.json {
        let report = JsonReport {
            frame: args.frame,
            cells: show(&path.cells),
            length: path.length(),
            hit_points: show(&path.hit_points),
            leave_points: show(&path.leave_points),
            runs: args.repeat,
            wall_time_s: wall.as_secs_f64(),
        };
        println!("{}", serde_json::to_string(&report)?);
    } else {
        print_summary(&path, &framing, args.repeat, wall);
    }
    Ok(())
}

fn print_summary(path: &GridBug2Path, framing: &Framing<'_>, runs: u32, wall: Duration) {
    let list = |cells: &[Cell]| {
        framing
            .show(cells)
            .iter()
            .map(|(x, y)| format!("({x}, {y})"))
            .collect::<Vec<_>>()
            .join(" ")
    };
    println!(
        "grid-bug2: goal reached: {} cells, length {:.4}, {} hit point(s) {}, {} leave point(s) {}, wall time {:.3} ms{}",
        path.cells.len(),
        path.length(),
        path.hit_points.len(),
        list(&path.hit_points),
        path.leave_points.len(),
        list(&path.leave_points),
        wall.as_secs_f64() * 1e3,
        if runs > 1 {
            format!(" (median of {runs})")
        } else {
            String::new()
        },
    );
}

/// The path as CSV: a comment line naming the frame, then `x,y` rows.
fn csv_text(cells: &[(i64, i64)], frame: CellFrame) -> String {
    let frame = match frame {
        CellFrame::Toolbox => "toolbox cells (x, y up from the bottom row)",
        CellFrame::Image => "image cells (column, row down from the top)",
    };
    let mut text = format!("# bugsim grid-bug2 path, {frame}\nx,y\n");
    for (x, y) in cells {
        text.push_str(&format!("{x},{y}\n"));
    }
    text
}

/// Parses `X,Y` as a cell: two integers.
fn parse_cell(flag: &str, s: &str) -> Result<(i64, i64)> {
    let p = parse_point(flag, s)?;
    let whole = |v: f64| v.fract() == 0.0 && v.abs() < 1e15;
    if !(whole(p.x) && whole(p.y)) {
        bail!("{flag} {s}: a cell is two integers X,Y");
    }
    Ok((p.x as i64, p.y as i64))
}

/// The map in the toolbox's frame and the frame cells are written in.
struct Framing<'a> {
    grid: ToolboxGrid<'a>,
    frame: CellFrame,
}

impl Framing<'_> {
    fn to_toolbox(&self, (x, y): (i64, i64)) -> Cell {
        match self.frame {
            CellFrame::Toolbox => Cell::new(x, y),
            CellFrame::Image => self.grid.from_image(x, y),
        }
    }

    fn show(&self, cells: &[Cell]) -> Vec<(i64, i64)> {
        cells
            .iter()
            .map(|&cell| match self.frame {
                CellFrame::Toolbox => (cell.x, cell.y),
                CellFrame::Image => self.grid.to_image(cell),
            })
            .collect()
    }
}

fn median(times: &mut [Duration]) -> Duration {
    times.sort_unstable();
    times.get(times.len() / 2).copied().unwrap_or_default()
}
