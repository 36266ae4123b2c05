//! The files bugsim writes: checked before any work starts, written whole
//! or not at all.
//!
//! A long batch whose `--csv` names a missing folder used to fail only
//! after its last run, losing every result; now each command checks its
//! outputs first ([`check_outputs`]). And each file is written to a
//! temporary file in the same folder, then renamed over the target
//! ([`write_atomic`]): a rename within one folder replaces the file in one
//! step, so an interrupted run or a full disk leaves the old file or none,
//! never a truncated one that looks whole.

use core::sync::atomic::{AtomicU64, Ordering};
use std::fs::{self, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Result, anyhow, bail};

/// The folder `path` goes into (`.` for a bare file name).
fn folder_of(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// A temporary name beside `path` for `purpose`, unique to this process
/// and this call.
fn temporary_beside(path: &Path, purpose: &str) -> PathBuf {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let name = path.file_name().map_or_else(|| "out".into(), |n| n.to_string_lossy());
    folder_of(path).join(format!(".{name}.bugsim-{purpose}-{}-{n}", std::process::id()))
}

/// Checks that `path`, given with `flag`, can be written: its folder exists
/// and takes a new file, and the path is not a folder. Nothing is left
/// behind.
pub fn check_writable(flag: &str, path: &Path) -> Result<()> {
    let folder = folder_of(path);
    if !folder.is_dir() {
        bail!(
            "{flag} {}: the folder {} does not exist",
            path.display(),
            folder.display()
        );
    }
    if path.is_dir() {
        bail!("{flag} {}: is a folder, not a file", path.display());
    }
    let probe = temporary_beside(path, "check");
    OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&probe)
        .map_err(|e| anyhow!("{flag} {}: cannot write in {}: {e}", path.display(), folder.display()))?;
    // The probe is empty and ours; failing to remove it loses nothing.
    let _ = fs::remove_file(&probe);
    Ok(())
}

/// [`check_writable`] for each output given (`None` = not asked for).
pub fn check_outputs(outputs: &[(&str, Option<&Path>)]) -> Result<()> {
    for (flag, path) in outputs {
        if let Some(p) = path {
            check_writable(flag, p)?;
        }
    }
    Ok(())
}

/// Writes `bytes` to `path` whole or not at all (module documentation).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let tmp = temporary_beside(path, "partial");
    let written = (|| {
        let mut file = OpenOptions::new().write(true).create_new(true).open(&tmp)?;
        file.write_all(bytes)?;
        file.sync_all()?;
        fs::rename(&tmp, path)
    })();
    written.map_err(|e| {
        let _ = fs::remove_file(&tmp);
        anyhow!("writing {}: {e}", path.display())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("bugsim-output-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        dir
    }

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn a_missing_folder_is_named_before_any_work() {
        let dir = scratch("missing");
        let path = dir.join("no/such/folder/out.csv");
        let e = check_writable("--csv", &path).unwrap_err().to_string();
        assert!(e.starts_with("--csv "), "{e}");
        assert!(e.contains("does not exist") && e.contains("no/such/folder"), "{e}");
        let e = check_writable("--json", &dir).unwrap_err().to_string();
        assert!(e.contains("is a folder"), "{e}");
        assert!(names(&dir).is_empty(), "the check leaves nothing behind");
    }

    #[test]
    fn a_writable_path_passes_and_leaves_nothing() {
        let dir = scratch("ok");
        check_outputs(&[("--csv", Some(&dir.join("a.csv"))), ("--json", None)]).unwrap();
        assert!(names(&dir).is_empty());
    }

    #[test]
    fn atomic_writes_replace_the_file_and_leave_no_temporary() {
        let dir = scratch("atomic");
        let path = dir.join("rows.csv");
        write_atomic(&path, b"old\n").unwrap();
        write_atomic(&path, b"new, longer\n").unwrap();
        assert_eq!(fs::read(&path).unwrap(), b"new, longer\n");
        assert_eq!(names(&dir), ["rows.csv"]);
    }

    #[test]
    fn a_failed_write_leaves_the_old_file_whole() {
        let dir = scratch("failed");
        let path = dir.join("out.json");
        write_atomic(&path, b"{\"whole\": true}\n").unwrap();
        // Renaming onto a folder fails after the temporary was written.
        let onto = dir.join("sub");
        fs::create_dir_all(onto.join("inside")).unwrap();
        assert!(write_atomic(&onto, b"x").is_err());
        assert_eq!(fs::read(&path).unwrap(), b"{\"whole\": true}\n");
        assert_eq!(names(&dir), ["out.json", "sub"], "no temporary left");
    }
}
