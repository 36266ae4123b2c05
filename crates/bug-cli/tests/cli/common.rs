//! The harness of the CLI tests: the built `bugsim`, the repository's maps,
//! the shared real data (when present) and small hand-made files.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A `bugsim` command.
pub fn bugsim() -> Command {
    Command::new(env!("CARGO_BIN_EXE_bugsim"))
}

/// Runs `bugsim ARGS` in `dir` and returns its output.
pub fn run_in(dir: &Path, args: &[&str]) -> Output {
    bugsim().current_dir(dir).args(args).output().expect("bugsim starts")
}

/// The repository root.
pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// `maps/NAME` of the repository.
pub fn map(name: &str) -> PathBuf {
    repo().join("maps").join(name)
}

/// `../shared/data` beside the repository, or `None` after printing why.
pub fn shared_data(test: &str) -> Option<PathBuf> {
    let p = repo().join("../shared/data");
    if p.is_dir() {
        Some(p)
    } else {
        println!("{test}: skipped, {} is absent", p.display());
        None
    }
}

/// Stdout as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Stderr as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Asserts a failure: exit code 2, exactly one line on stderr starting with
/// `bugsim: ` and containing `needle`, no panic.
pub fn assert_error(o: &Output, needle: &str) {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(2), "exit code; stderr: {err}");
    assert!(!err.contains("panicked"), "panic: {err}");
    assert_eq!(err.lines().count(), 1, "one line: {err}");
    assert!(err.starts_with("bugsim: "), "prefix: {err}");
    assert!(err.contains(needle), "expected '{needle}' in: {err}");
}

/// Asserts success and returns stdout.
pub fn assert_ok(o: &Output) -> String {
    assert!(o.status.success(), "failed: {}\n{}", stderr(o), stdout(o));
    stdout(o)
}

/// Writes a text file in `dir` and returns its path.
pub fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write fixture");
    p
}

/// A 12 × 8 Moving AI map with a wall and a gap, as text a reader can see.
pub const ROOM_MAP: &str = "type octile
height 8
width 12
map
@@@@@@@@@@@@
@..........@
@.....@....@
@.....@....@
@.....@....@
@..........@
@T....@...S@
@@@@@@@@@@@@
";
