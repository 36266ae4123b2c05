//! Pictures of a run: SVG (from [`crate::svg::frame_to_svg`]), PNG (the same
//! SVG rasterised by resvg/tiny-skia) and an animated GIF (one frame every N
//! steps, encoded by `image`). `bugsim render`, `bugsim run --svg/--png/
//! --gif` and `bugsim demo` drive a run through [`drive`] or [`drive_sim`],
//! the pictures [`PictureArgs`] asks for written as it goes.

use alloc::rc::Rc;
use alloc::sync::Arc;
use core::cell::RefCell;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use anyhow::{Context, Result, anyhow, bail};
use bug_core::collision::body_polygon;
use bug_core::number::Short;
use bug_core::prelude::*;
use clap::Args;
use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, RgbaImage};
use resvg::{tiny_skia, usvg};

use crate::output::{check_outputs, write_atomic};
use crate::svg::{SvgOptions, default_zoom, frame_to_svg};

/// The most pixels a PNG or GIF frame may have: 8192 × 8192, the largest
/// map at zoom 1 (256 MiB as RGBA). A larger zoom would ask for gigabytes
/// and end in an allocation failure.
const MAX_PIXELS: f64 = 8192.0 * 8192.0;

/// Picture outputs, shared by `run` and `render`.
#[derive(Debug, Clone, Default, Args)]
pub struct PictureArgs {
    /// Write the final picture as SVG (vector, with a legend).
    #[arg(long)]
    pub svg: Option<PathBuf>,
    /// Write the final picture as PNG (map width × zoom by height × zoom pixels).
    #[arg(long)]
    pub png: Option<PathBuf>,
    /// Write an animated GIF of the run.
    #[arg(long)]
    pub gif: Option<PathBuf>,
    /// Pixels per map cell (default: the longer side at least 640 pixels).
    #[arg(long)]
    pub zoom: Option<f64>,
    /// Draw the car's outline every N steps (default: about 10 outlines).
    #[arg(long)]
    pub every: Option<u64>,
    /// One GIF frame every N steps (default: 80 to 160 frames over the run).
    #[arg(long)]
    pub gif_every: Option<u64>,
}

impl PictureArgs {
    /// Whether any picture is asked for.
    pub fn any(&self) -> bool {
        self.svg.is_some() || self.png.is_some() || self.gif.is_some()
    }

    fn zoom_for(&self, map: &OccupancyGrid) -> Result<f64> {
        let zoom = match self.zoom {
            None => default_zoom(map),
            Some(z) if z.is_finite() && z > 0.0 && z <= 64.0 => z,
            Some(z) => bail!("--zoom {}: must lie in (0, 64]", Short(z)),
        };
        let (w, h) = (f64::from(map.width()) * zoom, f64::from(map.height()) * zoom);
        if (self.png.is_some() || self.gif.is_some()) && w * h > MAX_PIXELS {
            // The largest zoom that fits, rounded down to a hundredth.
            let fits = (MAX_PIXELS / (f64::from(map.width()) * f64::from(map.height()))).sqrt();
            bail!(
                "--zoom {zoom}: a {w:.0} x {h:.0} picture is more than the limit of {MAX_PIXELS} pixels \
                 (at most --zoom {:.2} for this map)",
                (fits * 100.0).floor() / 100.0
            );
        }
        Ok(zoom)
    }
}

/// The fonts resvg uses for the legend: Hack, embedded, so pictures look
/// the same on every machine.
fn font_db() -> Arc<usvg::fontdb::Database> {
    static DB: OnceLock<Arc<usvg::fontdb::Database>> = OnceLock::new();
    DB.get_or_init(|| {
        let mut db = usvg::fontdb::Database::new();
        db.load_font_data(epaint_default_fonts::HACK_REGULAR.to_vec());
        db.set_monospace_family("Hack");
        db.set_sans_serif_family("Hack");
        Arc::new(db)
    })
    .clone()
}

/// Rasterises SVG text to an RGBA pixmap of its own size.
pub fn rasterise(svg: &str) -> Result<tiny_skia::Pixmap> {
    let opts = usvg::Options {
        fontdb: font_db(),
        font_family: String::from("Hack"),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &opts).map_err(|e| anyhow!("internal SVG does not parse: {e}"))?;
    let size = tree.size().to_int_size();
    let mut pixmap = tiny_skia::Pixmap::new(size.width(), size.height())
        .ok_or_else(|| anyhow!("picture size {} x {} is invalid", size.width(), size.height()))?;
    resvg::render(&tree, tiny_skia::Transform::identity(), &mut pixmap.as_mut());
    Ok(pixmap)
}

/// PNG bytes of SVG text.
pub fn svg_to_png(svg: &str) -> Result<Vec<u8>> {
    rasterise(svg)?.encode_png().map_err(|e| anyhow!("encoding PNG: {e}"))
}

fn to_rgba(pixmap: tiny_skia::Pixmap) -> Result<RgbaImage> {
    let (w, h) = (pixmap.width(), pixmap.height());
    // The background is opaque white, so premultiplied equals straight alpha.
    RgbaImage::from_raw(w, h, pixmap.take()).ok_or_else(|| anyhow!("pixmap of {w} x {h} has the wrong length"))
}

/// Frames kept when the GIF's interval is automatic: between this and twice it.
const GIF_FRAMES: usize = 80;

/// A GIF's bytes, kept in memory while it is encoded and written whole at
/// the end ([`write_atomic`]): the encoder owns its writer and cannot give
/// it back, so it writes into this shared buffer.
#[derive(Debug, Clone, Default)]
struct SharedBytes(Rc<RefCell<Vec<u8>>>);

impl Write for SharedBytes {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.0.borrow_mut().extend_from_slice(buf);
        Ok(buf.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

/// GIF frames to a file: encoded as they come for a fixed interval; with an
/// automatic one, kept as SVG text and thinned (every other frame dropped,
/// interval doubled) whenever twice [`GIF_FRAMES`] pile up, then encoded at
/// the end — one pass over the run, bounded memory. The file appears, whole,
/// when the run ends.
struct GifOut {
    path: PathBuf,
    encoder: GifEncoder<SharedBytes>,
    bytes: SharedBytes,
    every: u64,
    auto: bool,
    pending: Vec<(u64, String)>,
}

impl GifOut {
    fn create(path: &Path, every: Option<u64>) -> Result<Self> {
        let bytes = SharedBytes::default();
        let mut encoder = GifEncoder::new_with_speed(bytes.clone(), 20);
        encoder
            .set_repeat(Repeat::Infinite)
            .with_context(|| format!("writing {}", path.display()))?;
        Ok(Self {
            path: path.to_path_buf(),
            encoder,
            bytes,
            every: every.unwrap_or(1),
            auto: every.is_none(),
            pending: Vec::new(),
        })
    }

    fn wants(&self, step: u64) -> bool {
        step.is_multiple_of(self.every)
    }

    fn encode(&mut self, svg: &str, delay_ms: u32) -> Result<()> {
        let img = to_rgba(rasterise(svg)?)?;
        let frame = image::Frame::from_parts(img, 0, 0, Delay::from_numer_denom_ms(delay_ms, 1));
        self.encoder
            .encode_frame(frame)
            .with_context(|| format!("writing {}", self.path.display()))
    }

    fn push(&mut self, step: u64, svg: String) -> Result<()> {
        if !self.auto {
            return self.encode(&svg, 80);
        }
        self.pending.push((step, svg));
        if self.pending.len() >= 2 * GIF_FRAMES {
            self.every *= 2;
            let every = self.every;
            self.pending.retain(|(s, _)| s.is_multiple_of(every));
        }
        Ok(())
    }

    /// Encodes what is pending, then the last frame, held 2.5 s.
    fn finish(mut self, last: &str) -> Result<()> {
        for (_, svg) in core::mem::take(&mut self.pending) {
            self.encode(&svg, 80)?;
        }
        self.encode(last, 2500)?;
        let Self {
            path, encoder, bytes, ..
        } = self;
        // Dropping the encoder writes the GIF's trailer into the buffer.
        drop(encoder);
        let data = bytes.0.take();
        write_atomic(&path, &data)
    }
}

/// One line under the picture.
fn caption(r: &Report, step: u64, done: bool) -> String {
    if done {
        format!(
            "{}: {} after {} steps, path {:.1}",
            r.algorithm,
            r.outcome.name(),
            r.steps,
            r.path_length
        )
    } else {
        format!("{}: step {step}", r.algorithm)
    }
}

/// Runs `scenario` to the end, writing the pictures `pics` asks for; keeps
/// a trace when `trace` is set. Returns the report and the trace.
pub fn drive(scenario: Scenario, pics: &PictureArgs, trace: bool) -> Result<(Report, Option<Trace>)> {
    drive_sim(Simulation::new(scenario).map_err(|e| anyhow!("{e}"))?, pics, trace)
}

/// As [`drive`], for a simulation the caller set up (e.g. online sensing).
pub fn drive_sim(mut sim: Simulation, pics: &PictureArgs, trace: bool) -> Result<(Report, Option<Trace>)> {
    let zoom = pics.zoom_for(sim.map())?;
    if pics.every == Some(0) || pics.gif_every == Some(0) {
        bail!("--every and --gif-every must be at least 1");
    }
    let body = sim.params().body();
    if trace {
        sim = sim.with_trace();
    }
    check_outputs(&[
        ("--svg", pics.svg.as_deref()),
        ("--png", pics.png.as_deref()),
        ("--gif", pics.gif.as_deref()),
    ])?;
    let mut gif = pics
        .gif
        .as_deref()
        .map(|p| GifOut::create(p, pics.gif_every))
        .transpose()?;
    let still = pics.svg.is_some() || pics.png.is_some();
    let mut poses = Vec::new();
    let plain = SvgOptions {
        zoom,
        ..SvgOptions::default()
    };
    loop {
        let step = sim.steps();
        if still {
            poses.push(sim.pose());
        }
        if let Some(g) = gif.as_mut()
            && g.wants(step)
        {
            let text = caption(&sim.report(), step, false);
            let svg = frame_to_svg(
                sim.map(),
                &sim.frame(),
                &SvgOptions {
                    caption: Some(&text),
                    ..plain.clone()
                },
            );
            g.push(step, svg)?;
        }
        if sim.step().is_some() {
            break;
        }
    }
    let report = sim.report();
    let frame = sim.frame();
    let text = caption(&report, report.steps, true);
    if let Some(g) = gif {
        let svg = frame_to_svg(
            sim.map(),
            &frame,
            &SvgOptions {
                caption: Some(&text),
                ..plain.clone()
            },
        );
        g.finish(&svg)?;
    }
    if still {
        let every = pics.every.unwrap_or_else(|| (report.steps / 10).max(1));
        let ghosts: Vec<[Point; 4]> = poses
            .iter()
            .step_by(usize::try_from(every).unwrap_or(usize::MAX))
            .map(|p| body_polygon(p, &body))
            .collect();
        let label = format!("car every {every} steps");
        let svg = frame_to_svg(
            sim.map(),
            &frame,
            &SvgOptions {
                ghosts: &ghosts,
                ghost_label: &label,
                caption: Some(&text),
                ..plain
            },
        );
        if let Some(path) = &pics.svg {
            write_atomic(path, svg.as_bytes())?;
        }
        if let Some(path) = &pics.png {
            write_atomic(path, &svg_to_png(&svg)?)?;
        }
    }
    Ok((report, sim.trace().cloned()))
}
