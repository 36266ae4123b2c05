//! `bugsim map from-scans LOG`: the patent's third way to make a map
//! (claims 2–3, \[0066\]–\[0071\]) — laser scans taken at known poses, placed in
//! the world by p_W = k·R(θ)·p_A + t_A and fused into an occupancy grid
//! (bug_core::mapping), written as an image or a ROS map pair.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow, bail};
use bug_core::io::{ScanLog, load_scan_log};
use bug_core::mapping::{BeamFan, Bounds, CellCounts, CellState, LogOddsGrid, LogOddsParams};
use bug_core::number::{MAX_LENGTH, Short};
use clap::{Args, ValueEnum};
use image::{GrayImage, Luma};
use indicatif::{ProgressBar, ProgressStyle};

/// Cells of free margin around the data.
const MARGIN: u32 = 2;
/// Logs with at least this many scans get a progress bar.
const PROGRESS_FROM: usize = 200;

/// What unknown cells (never observed, or evidence both ways) become.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Unknown {
    /// Obstacles: a car may only drive where the scans saw free space.
    Obstacle,
    /// Free space.
    Free,
}

/// Arguments of `bugsim map from-scans`.
#[derive(Debug, Args)]
pub struct FromScansArgs {
    /// Scan log: CARMEN (.log/.clf), JSON Lines (.json/.jsonl) or CSV (.csv).
    pub log: PathBuf,
    /// Cell size of the map, in world units (metres for the real logs).
    #[arg(long)]
    pub resolution: f64,
    /// Readings at or beyond this (log units) are no return; their free
    /// space is traced up to it. Default: the log's own max range.
    #[arg(long)]
    pub max_range: Option<f64>,
    /// Scale k of p_W = k·R(θ)·p_A + t_A: log range units → world units
    /// (poses are already in world units).
    #[arg(long, default_value_t = 1.0)]
    pub k: f64,
    /// Use every Nth scan.
    #[arg(long, default_value_t = 1)]
    pub every: usize,
    /// Skip malformed lines (and say how many) instead of failing.
    #[arg(long)]
    pub lenient: bool,
    /// What unknown cells become in the output.
    #[arg(long, value_enum, default_value_t = Unknown::Obstacle)]
    pub unknown: Unknown,
    /// Output: an image (.png, .bmp, .pgm; unknown cells dark grey when they
    /// are obstacles, light grey when free) or a ROS map pair (.yaml + .pgm).
    #[arg(long)]
    pub out: PathBuf,
}

/// Runs `bugsim map from-scans`.
pub fn execute(a: &FromScansArgs) -> Result<()> {
    check(a)?;
    let log = load_scan_log(&a.log, a.lenient).map_err(|e| anyhow!("{e}"))?;
    if let Some(first) = log.skipped.first() {
        eprintln!(
            "bugsim: {}: skipped {} malformed line(s); first at line {}: {}",
            a.log.display(),
            log.skipped.len(),
            first.line,
            first.message
        );
    }
    let grid = fuse(&log, a)?;
    let unknown_is_obstacle = a.unknown == Unknown::Obstacle;
    let counts = grid.counts();
    if is_yaml(&a.out) {
        let map = grid
            .to_occupancy_grid(unknown_is_obstacle)
            .map_err(|e| anyhow!("{e}"))?;
        bug_core::io::save_map_file(&map, &a.out).map_err(|e| anyhow!("{e}"))?;
    } else {
        let format = image::ImageFormat::from_path(&a.out).with_context(|| format!("writing {}", a.out.display()))?;
        let mut bytes = std::io::Cursor::new(Vec::new());
        fused_image(&grid, unknown_is_obstacle)
            .write_to(&mut bytes, format)
            .with_context(|| format!("writing {}", a.out.display()))?;
        crate::output::write_atomic(&a.out, &bytes.into_inner())?;
    }
    println!("{}", summary(a, &log, &grid, counts));
    Ok(())
}

fn check(a: &FromScansArgs) -> Result<()> {
    if !(a.resolution > 0.0 && a.resolution <= MAX_LENGTH) {
        bail!(
            "--resolution {}: must be a number of world units per cell in (0, 1e6]",
            Short(a.resolution)
        );
    }
    if !(a.k.is_finite() && a.k > 0.0) {
        bail!("--k {}: must be positive", a.k);
    }
    if a.every == 0 {
        bail!("--every 0: must be at least 1");
    }
    if let Some(m) = a.max_range
        && !(m.is_finite() && m > 0.0)
    {
        bail!("--max-range {m}: must be positive");
    }
    Ok(())
}

fn is_yaml(p: &Path) -> bool {
    p.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("yaml") || e.eq_ignore_ascii_case("yml"))
}

/// Sizes a grid on the data, then fuses every `every`th scan into it.
pub fn fuse(log: &ScanLog, a: &FromScansArgs) -> Result<LogOddsGrid> {
    let chosen: Vec<_> = log.scans.iter().step_by(a.every).collect();
    let scan_of = |s: &bug_core::io::LoggedScan| s.to_scan(log.max_range_for(s, a.max_range));
    let mut bounds = Bounds::empty();
    for s in &chosen {
        let scan = scan_of(s);
        bounds.include_scan(&bug_core::mapping::scan_transform(&scan, a.k), &BeamFan::of_scan(&scan));
    }
    let mut grid = LogOddsGrid::covering(&bounds, a.resolution, MARGIN, LogOddsParams::default())
        .map_err(|e| anyhow!("{}: {e}", a.log.display()))?;
    let bar = (chosen.len() >= PROGRESS_FROM).then(|| {
        let bar = ProgressBar::new(chosen.len() as u64);
        if let Ok(style) = ProgressStyle::with_template("{bar:40} {pos}/{len} scans fused, eta {eta}") {
            bar.set_style(style);
        }
        bar
    });
    for s in &chosen {
        grid.insert_scan(&scan_of(s), a.k);
        if let Some(b) = &bar {
            b.inc(1);
        }
    }
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    Ok(grid)
}

/// Grey levels: occupied 0, free 255, unknown 100 when it is an obstacle
/// (below the image reader's threshold 128) or 205 when free (map_saver's
/// unknown grey), so reading the picture back gives the same map.
pub fn fused_image(grid: &LogOddsGrid, unknown_is_obstacle: bool) -> GrayImage {
    let unknown = if unknown_is_obstacle { 100 } else { 205 };
    let mut img = GrayImage::new(grid.width(), grid.height());
    for (i, px) in img.pixels_mut().enumerate() {
        *px = Luma([match grid.state(i) {
            CellState::Occupied => 0,
            CellState::Free => 255,
            CellState::Unknown => unknown,
        }]);
    }
    img
}

fn summary(a: &FromScansArgs, log: &ScanLog, grid: &LogOddsGrid, c: CellCounts) -> String {
    let total = (c.occupied + c.free + c.unknown).max(1) as f64;
    let pct = |n: usize| 100.0 * n as f64 / total;
    let o = grid.origin();
    format!(
        "{}: fused {} of {} scans ({} lines skipped) into {} x {} cells of {} (origin {:.3}, {:.3}): \
         {:.1} % occupied, {:.1} % free, {:.1} % unknown -> {}",
        a.log.display(),
        grid.scans(),
        log.scans.len(),
        log.skipped.len(),
        grid.width(),
        grid.height(),
        grid.cell_size(),
        o.x,
        o.y,
        pct(c.occupied),
        pct(c.free),
        pct(c.unknown),
        a.out.display()
    )
}
