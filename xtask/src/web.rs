//! `cargo xtask web [--release] [--profile NAME] [--out DIR] [--wasm-opt]`: builds the static
//! site of the GUI.
//!
//! The pipeline is cargo → wasm-bindgen → optional wasm-opt, all driven from
//! here: [`build`] compiles the `bug-web` cdylib for `wasm32-unknown-unknown`
//! (in its own target dir, `target/web`, so it does not lock the native
//! builds), runs the wasm-bindgen glue generator as a library (the
//! `wasm-bindgen-cli-support` crate pinned to the exact version of
//! `wasm-bindgen`, so the two cannot drift), and copies `index.html` and the
//! help assets beside the output. The site is `bug_web.js` +
//! `bug_web_bg.wasm` + `index.html` + `help/`, default `target/site`.
//!
//! `--release` uses the workspace profile `wasm-release` (opt-level "z", LTO,
//! one codegen unit, panic = abort): the smallest module, and still a few
//! minutes on two cores. Without it the `dev` profile is used.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use anyhow::{Context, Result, bail};
use clap::Parser;

use crate::workspace_root;

/// The wasm target.
const WASM_TARGET: &str = "wasm32-unknown-unknown";
/// The stem of the generated files (`bug_web.js`, `bug_web_bg.wasm`).
pub const OUT_NAME: &str = "bug_web";

/// Options of `cargo xtask web`.
#[derive(Debug, Clone, Parser)]
#[command(
    name = "cargo xtask web",
    about = "Build the static web site (wasm32 + wasm-bindgen + index.html + help)"
)]
pub struct WebArgs {
    /// Optimised build (workspace profile `wasm-release`).
    #[arg(long)]
    pub release: bool,
    /// Cargo profile to build with instead (e.g. `release`: opt-level 3, faster code, bigger module).
    #[arg(long, value_name = "NAME")]
    pub profile: Option<String>,
    /// Output directory (default: target/site).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Shrink the module with `wasm-opt -Oz` from PATH (binaryen ≥ 116; Debian's 108 breaks the module).
    #[arg(long)]
    pub wasm_opt: bool,
}

/// A built site.
#[derive(Debug, Clone)]
pub struct Site {
    /// The directory to serve.
    pub dir: PathBuf,
    /// Size in bytes of the module cargo produced.
    pub cargo_wasm_bytes: u64,
    /// Size in bytes of the module the page loads (after wasm-bindgen and the optional wasm-opt).
    pub wasm_bytes: u64,
}

/// Runs `cargo xtask web`.
pub fn run(args: &[String]) -> Result<()> {
    let opts = WebArgs::parse_from(args);
    let site = build(&opts)?;
    println!("{}", describe(&site));
    Ok(())
}

/// One line naming the site and the module's sizes.
pub fn describe(site: &Site) -> String {
    format!(
        "web: site in {} ({OUT_NAME}_bg.wasm {}, cargo's module {})",
        site.dir.display(),
        megabytes(site.wasm_bytes),
        megabytes(site.cargo_wasm_bytes)
    )
}

fn megabytes(bytes: u64) -> String {
    format!("{:.2} MB", bytes as f64 / 1e6)
}

/// The output directory `opts` asks for.
pub fn out_dir(opts: &WebArgs) -> PathBuf {
    opts.out.clone().unwrap_or_else(|| workspace_root().join("target/site"))
}

/// Builds the site and returns where it is.
pub fn build(opts: &WebArgs) -> Result<Site> {
    let root = workspace_root();
    ensure_wasm_target()?;
    let profile = opts
        .profile
        .as_deref()
        .unwrap_or(if opts.release { "wasm-release" } else { "dev" });
    let cargo_wasm = cargo_build(&root, profile)?;
    let cargo_wasm_bytes = file_size(&cargo_wasm)?;
    let dir = out_dir(opts);
    fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    // The glue's init() fetches `{OUT_NAME}_bg.wasm` beside it unless told
    // otherwise (the library's default omits that path; the CLI's keeps it).
    // A release site drops the name and producers sections: a smaller
    // module, at the price of unnamed frames in a wasm stack trace.
    wasm_bindgen_cli_support::Bindgen::new()
        .input_path(&cargo_wasm)
        .out_name(OUT_NAME)
        .web(true)?
        .typescript(false)
        .omit_default_module_path(false)
        .remove_name_section(profile != "dev")
        .remove_producers_section(profile != "dev")
        .generate(&dir)
        .with_context(|| format!("wasm-bindgen on {}", cargo_wasm.display()))?;
    let wasm = dir.join(format!("{OUT_NAME}_bg.wasm"));
    if opts.wasm_opt {
        wasm_opt(&wasm)?;
    }
    copy_assets(&root.join("crates/bug-web"), &dir)?;
    Ok(Site {
        wasm_bytes: file_size(&wasm)?,
        dir,
        cargo_wasm_bytes,
    })
}

fn file_size(path: &Path) -> Result<u64> {
    Ok(fs::metadata(path)
        .with_context(|| format!("reading {}", path.display()))?
        .len())
}

/// Installs the wasm32 target through rustup when it is missing.
fn ensure_wasm_target() -> Result<()> {
    let out = Command::new("rustup")
        .args(["target", "list", "--installed"])
        .output()
        .context("running rustup (is Rust installed through rustup?)")?;
    if String::from_utf8_lossy(&out.stdout)
        .lines()
        .any(|l| l.trim() == WASM_TARGET)
    {
        return Ok(());
    }
    println!("web: installing the rust target {WASM_TARGET}");
    run_checked(Command::new("rustup").args(["target", "add", WASM_TARGET]))
}

/// Builds the bug-web cdylib and returns the path of its .wasm.
fn cargo_build(root: &Path, profile: &str) -> Result<PathBuf> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    println!("web: cargo build -p bug-web --lib --target {WASM_TARGET} --profile {profile} --target-dir target/web");
    let out = Command::new(cargo)
        .current_dir(root)
        .args([
            "build",
            "-p",
            "bug-web",
            "--lib",
            "--target",
            WASM_TARGET,
            "--profile",
            profile,
        ])
        .arg("--target-dir")
        .arg(root.join("target/web"))
        .args(["--message-format", "json-render-diagnostics"])
        .stderr(Stdio::inherit())
        .output()
        .context("starting cargo")?;
    if !out.status.success() {
        bail!("cargo build of bug-web for {WASM_TARGET} failed");
    }
    find_cdylib(&String::from_utf8_lossy(&out.stdout))
}

/// Picks the bug-web cdylib's .wasm out of cargo's JSON messages.
fn find_cdylib(messages: &str) -> Result<PathBuf> {
    for line in messages.lines() {
        let Ok(msg) = serde_json::from_str::<serde_json::Value>(line) else {
            continue;
        };
        let target = &msg["target"];
        let is_cdylib = target["kind"]
            .as_array()
            .is_some_and(|k| k.iter().any(|s| s == "cdylib"));
        if msg["reason"] != "compiler-artifact"
            || target["name"] != "bug_web" && target["name"] != "bug-web"
            || !is_cdylib
        {
            continue;
        }
        let files = msg["filenames"]
            .as_array()
            .into_iter()
            .flatten()
            .filter_map(|f| f.as_str());
        if let Some(wasm) = files.into_iter().find(|f| f.ends_with(".wasm")) {
            return Ok(PathBuf::from(wasm));
        }
    }
    bail!("cargo built no .wasm for bug-web (does crates/bug-web declare crate-type = [\"cdylib\", ...]?)")
}

/// Runs `wasm-opt -Oz` in place with the features rustc enables for wasm32.
fn wasm_opt(wasm: &Path) -> Result<()> {
    println!("web: wasm-opt -Oz {}", wasm.display());
    let features = [
        "--enable-bulk-memory",
        "--enable-nontrapping-float-to-int",
        "--enable-sign-ext",
        "--enable-mutable-globals",
        "--enable-multivalue",
        "--enable-reference-types",
    ];
    run_checked(
        Command::new("wasm-opt")
            .arg("-Oz")
            .args(features)
            .arg(wasm)
            .arg("-o")
            .arg(wasm),
    )
}

/// Copies `index.html` and `help/` of the bug-web crate into the site.
fn copy_assets(crate_dir: &Path, site: &Path) -> Result<()> {
    let index = crate_dir.join("index.html");
    if !index.is_file() {
        bail!("{} is missing: the page that loads {OUT_NAME}.js", index.display());
    }
    fs::copy(&index, site.join("index.html")).with_context(|| format!("copying {}", index.display()))?;
    let help = crate_dir.join("help");
    let site_help = site.join("help");
    if site_help.exists() {
        fs::remove_dir_all(&site_help).with_context(|| format!("removing the old {}", site_help.display()))?;
    }
    if help.is_dir() {
        copy_dir(&help, &site_help)?;
    }
    Ok(())
}

fn copy_dir(from: &Path, to: &Path) -> Result<()> {
    fs::create_dir_all(to).with_context(|| format!("creating {}", to.display()))?;
    for entry in fs::read_dir(from).with_context(|| format!("reading {}", from.display()))? {
        let entry = entry?;
        let dest = to.join(entry.file_name());
        if entry.file_type()?.is_dir() {
            copy_dir(&entry.path(), &dest)?;
        } else {
            fs::copy(entry.path(), &dest).with_context(|| format!("copying {}", entry.path().display()))?;
        }
    }
    Ok(())
}

/// Runs a command with inherited output and fails with its name if it fails.
pub fn run_checked(cmd: &mut Command) -> Result<()> {
    let name = format!("{cmd:?}");
    let status = cmd.status().with_context(|| format!("starting {name}"))?;
    if !status.success() {
        bail!("{name} failed ({status})");
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn picks_the_cdylib_among_cargo_messages() {
        let messages = concat!(
            r#"{"reason":"compiler-artifact","target":{"name":"egui","kind":["lib"]},"filenames":["/t/libegui.rlib"]}"#,
            "\n",
            r#"{"reason":"compiler-artifact","target":{"name":"bug_web","kind":["cdylib","rlib"]},"#,
            r#""filenames":["/t/bug_web.wasm","/t/libbug_web.rlib"]}"#,
            "\n",
            r#"{"reason":"build-finished","success":true}"#,
        );
        assert_eq!(find_cdylib(messages).unwrap(), PathBuf::from("/t/bug_web.wasm"));
    }

    #[test]
    fn no_cdylib_is_an_error() {
        let messages = r#"{"reason":"compiler-artifact","target":{"name":"bug-web","kind":["bin"]},"filenames":["/t/bug-web.wasm"]}"#;
        assert!(find_cdylib(messages).is_err());
    }
}
