//! `cargo xtask e2e`: the browser end-to-end tests of the GUI.
//!
//! Installs what the tests need without prompting (Debian's `chromium` through
//! apt-get, Node.js if absent, the pinned `playwright-core` through `npm ci` in
//! `xtask/e2e`), builds the release site, runs `bugsim run` on the default
//! scenario of each algorithm for the reference numbers (the dev-profile
//! binary `cargo test` has already built in CI: the numbers must not depend
//! on the profile any more than on the target), serves the site on a
//! free loopback port from a thread of this process, and runs the Playwright
//! tests (`xtask/e2e/app.test.mjs`, node's test runner) in headless Chromium
//! once per rendering backend: WebGL2 (SwiftShader, the base flags) with the
//! full suite, and WebGPU (Vulkan on SwiftShader) with the smoke suite — the
//! page loads and draws on WebGPU and the patent pair's default runs advance and animate
//! for a few seconds; the backend-independent tests (drawing, import, reload,
//! help) are skipped there, since a WebGPU frame on SwiftShader takes about a
//! second (`--webgpu-full` runs the full suite on WebGPU too). Screenshots and
//! measurements go to `target/e2e/`. Exits non-zero if any test on any
//! backend fails. `cargo xtask ci` runs it as its last step.

use std::fs;
use std::path::Path;
use std::process::Command;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::{Parser, ValueEnum};

use crate::web::{self, WebArgs, run_checked};
use crate::{serve, workspace_root};

/// Where Debian puts the browser.
const CHROMIUM: &str = "/usr/bin/chromium";
/// The default scenario: the app opens on it, and the CLI is run on it.
const DEFAULT_MAP: &str = "maps/default.png";
const DEFAULT_START: &str = "120,200,0";
const DEFAULT_GOAL: &str = "400,200";
/// The algorithms the browser runs to the goal by default, on the default
/// map and on the drawn one: the patent's pair and the classic Bug2 and
/// TangentBug. Each costs a reference run and two browser runs
/// (BENCHMARKS.md, "Web").
const DEFAULT_ALGOS: &[&str] = &["polyline-bug", "arc-bug", "bug2", "tangent-bug"];
/// The algorithms the WebGPU smoke suite watches animate, of those asked
/// for: the patent's pair. What it checks (the backend draws and animates
/// a run) does not depend on the algorithm, and each run costs about 50 s
/// of SwiftShader frames there.
const SMOKE_ALGOS: &[&str] = &["polyline-bug", "arc-bug"];

/// A rendering path of wgpu in the browser.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Backend {
    /// WebGL2 on SwiftShader (Chromium's base flags).
    Webgl2,
    /// WebGPU on Vulkan/SwiftShader (`--enable-unsafe-webgpu` and friends).
    Webgpu,
}

impl Backend {
    fn name(self) -> &'static str {
        match self {
            Self::Webgl2 => "webgl2",
            Self::Webgpu => "webgpu",
        }
    }
}

/// Options of `cargo xtask e2e`.
#[derive(Debug, Parser)]
#[command(name = "cargo xtask e2e", about = "Browser end-to-end tests in headless Chromium")]
pub struct E2eArgs {
    /// Algorithms whose default scenario is run and compared with `bugsim run`.
    #[arg(long = "algo", value_name = "NAME", default_values = DEFAULT_ALGOS)]
    pub algos: Vec<String>,
    /// Backends to test (repeatable).
    #[arg(long = "backend", value_enum, default_values_t = [Backend::Webgl2, Backend::Webgpu])]
    pub backends: Vec<Backend>,
    /// Run the full suite on WebGPU too (by default WebGPU runs the smoke
    /// suite: its SwiftShader frames are too slow to wait for whole runs and
    /// every mouse test).
    #[arg(long)]
    pub webgpu_full: bool,
    /// Longest wait, in seconds, for one run to reach its end on the full suite.
    #[arg(long, value_name = "SECS", default_value_t = 900)]
    pub run_timeout: u64,
    /// Test the site already in target/site instead of building it.
    #[arg(long)]
    pub no_build: bool,
}

/// Runs `cargo xtask e2e`.
pub fn run(args: &[String]) -> Result<()> {
    let opts = E2eArgs::parse_from(args);
    let root = workspace_root();
    let started = Instant::now();
    let e2e_dir = root.join("xtask/e2e");
    let out_dir = root.join("target/e2e");
    clear_artifacts(&out_dir)?;

    ensure_browser_and_node()?;
    ensure_npm_packages(&e2e_dir)?;
    let site_opts = WebArgs {
        release: true,
        profile: None,
        out: None,
        wasm_opt: false,
    };
    let site_dir = web::out_dir(&site_opts);
    if opts.no_build {
        if !site_dir.join("index.html").is_file() || !site_dir.join(format!("{}_bg.wasm", web::OUT_NAME)).is_file() {
            bail!(
                "--no-build, but {} holds no built site: run `cargo xtask web --release` first",
                site_dir.display()
            );
        }
        println!("e2e: testing the existing site in {}", site_dir.display());
    } else {
        println!("{}", web::describe(&web::build(&site_opts)?));
    }
    for algo in &opts.algos {
        reference_run(&root, algo, &out_dir.join(format!("cli-{algo}.json")))?;
    }

    let listener = serve::bind(0)?;
    let url = format!("http://{}/", listener.local_addr()?);
    serve::spawn(listener, site_dir.clone());
    println!("e2e: serving {} at {url}", site_dir.display());

    let mut failed = Vec::new();
    for backend in &opts.backends {
        let suite = if *backend == Backend::Webgl2 || opts.webgpu_full {
            "full"
        } else {
            "smoke"
        };
        println!("\n=== e2e: {} ({suite} suite) ===", backend.name());
        let status = Command::new("node")
            .current_dir(&e2e_dir)
            .args(["--test", "--test-reporter=spec", "--test-concurrency=1", "app.test.mjs"])
            .env("BUGSIM_URL", &url)
            .env("BUGSIM_BACKEND", backend.name())
            .env("BUGSIM_SUITE", suite)
            .env("BUGSIM_RUN_TIMEOUT_S", opts.run_timeout.to_string())
            .env("BUGSIM_CHROMIUM", CHROMIUM)
            .env("BUGSIM_OUT", &out_dir)
            .env("BUGSIM_ALGOS", suite_algos(&opts.algos, suite).join(","))
            .env("BUGSIM_WASM", site_dir.join(format!("{}_bg.wasm", web::OUT_NAME)))
            .env("BUGSIM_MAPS", root.join("maps"))
            .status()
            .context("starting node")?;
        if !status.success() {
            failed.push(backend.name());
        }
    }
    let secs = started.elapsed().as_secs_f64();
    if !failed.is_empty() {
        bail!(
            "browser tests failed on {} after {secs:.0} s (screenshots in target/e2e)",
            failed.join(", ")
        );
    }
    println!("e2e: all browser tests passed in {secs:.0} s; screenshots and measurements in target/e2e");
    Ok(())
}

/// The algorithms `suite` runs of those asked for: all on the full suite;
/// on the smoke suite those of [`SMOKE_ALGOS`], or the first if none is.
fn suite_algos<'a>(algos: &'a [String], suite: &str) -> Vec<&'a str> {
    let all = algos.iter().map(String::as_str);
    if suite == "full" {
        return all.collect();
    }
    let smoke: Vec<_> = all.clone().filter(|a| SMOKE_ALGOS.contains(a)).collect();
    if smoke.is_empty() { all.take(1).collect() } else { smoke }
}

/// Creates `dir`, removing the screenshots and JSON files an earlier run left there.
fn clear_artifacts(dir: &Path) -> Result<()> {
    fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    for entry in fs::read_dir(dir).with_context(|| format!("reading {}", dir.display()))? {
        let path = entry?.path();
        if path.extension().is_some_and(|e| e == "png" || e == "json") {
            fs::remove_file(&path).with_context(|| format!("removing {}", path.display()))?;
        }
    }
    Ok(())
}

/// Runs `bugsim run` on the default scenario of `algo`, writing its JSON report.
fn reference_run(root: &Path, algo: &str, json: &Path) -> Result<()> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut cmd = Command::new(cargo);
    cmd.current_dir(root)
        .args([
            "run",
            "--quiet",
            "-p",
            "bug-cli",
            "--",
            "run",
            "--map",
            DEFAULT_MAP,
            "--algo",
            algo,
        ])
        .args(["--start", DEFAULT_START, "--goal", DEFAULT_GOAL, "--json"])
        .arg(json);
    println!("e2e: reference numbers: bugsim run --algo {algo} on the default scenario");
    run_checked(&mut cmd).with_context(|| format!("the reference run of {algo}"))
}

/// Installs Chromium, and Node.js with npm, through apt-get when absent.
fn ensure_browser_and_node() -> Result<()> {
    let mut missing = Vec::new();
    if !Path::new(CHROMIUM).is_file() {
        missing.push("chromium");
    }
    if !has_program("node") || !has_program("npm") {
        missing.extend(["nodejs", "npm"]);
    }
    if missing.is_empty() {
        return Ok(());
    }
    println!("e2e: installing {} with apt-get", missing.join(" "));
    let sudo = !is_root();
    run_checked(apt(sudo).arg("update"))?;
    run_checked(
        apt(sudo)
            .args(["install", "-y", "--no-install-recommends"])
            .args(&missing),
    )?;
    if !Path::new(CHROMIUM).is_file() {
        bail!("apt-get installed chromium but {CHROMIUM} is still missing");
    }
    Ok(())
}

fn apt(sudo: bool) -> Command {
    let mut cmd = if sudo {
        let mut c = Command::new("sudo");
        c.arg("apt-get");
        c
    } else {
        Command::new("apt-get")
    };
    cmd.env("DEBIAN_FRONTEND", "noninteractive");
    cmd
}

fn has_program(name: &str) -> bool {
    Command::new(name)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

fn is_root() -> bool {
    Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "0")
}

/// Runs `npm ci` in `dir` unless node_modules already holds the pinned
/// playwright-core.
fn ensure_npm_packages(dir: &Path) -> Result<()> {
    let wanted = pinned_version(&dir.join("package.json"), "playwright-core")?;
    let installed = dir.join("node_modules/playwright-core/package.json");
    if installed.is_file() && installed_version(&installed)? == wanted {
        return Ok(());
    }
    println!("e2e: npm ci in {} (playwright-core {wanted})", dir.display());
    run_checked(
        Command::new("npm")
            .current_dir(dir)
            .args(["ci", "--no-audit", "--no-fund"]),
    )
}

fn read_json(path: &Path) -> Result<serde_json::Value> {
    let text = fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    serde_json::from_str(&text).with_context(|| format!("parsing {}", path.display()))
}

fn pinned_version(package_json: &Path, package: &str) -> Result<String> {
    let json = read_json(package_json)?;
    json["dependencies"][package]
        .as_str()
        .map(str::to_string)
        .with_context(|| format!("{} does not pin {package}", package_json.display()))
}

fn installed_version(package_json: &Path) -> Result<String> {
    let json = read_json(package_json)?;
    Ok(json["version"].as_str().unwrap_or_default().to_string())
}
