//! A batch that stops early keeps what it finished: [`Interrupt`] turns
//! SIGINT/SIGTERM into a flag the workers check between runs (a second
//! signal ends the process at once), and [`Previous`] reads the rows of an
//! earlier, interrupted CSV so `--resume` runs only what is missing.

use core::sync::atomic::{AtomicBool, Ordering};
use std::collections::HashMap;
use std::path::Path;
use std::sync::OnceLock;

use anyhow::{Result, anyhow, bail};

use crate::results::COLUMNS;

/// Set by the first SIGINT/SIGTERM of the process.
static STOP: AtomicBool = AtomicBool::new(false);

/// Exit status of a process ended by SIGINT, as shells report it.
const INTERRUPTED_EXIT: i32 = 130;

/// The stop request of a batch: the workers take no new run once it is set.
#[derive(Debug, Clone, Copy)]
pub struct Interrupt;

impl Interrupt {
    /// Installs the signal handler (once per process) and returns the flag.
    pub fn install() -> Result<Self> {
        static INSTALLED: OnceLock<Result<(), String>> = OnceLock::new();
        INSTALLED
            .get_or_init(|| {
                ctrlc::set_handler(|| {
                    if STOP.swap(true, Ordering::SeqCst) {
                        // A second signal: the user will not wait for the
                        // runs in flight.
                        std::process::exit(INTERRUPTED_EXIT);
                    }
                    eprintln!("bugsim: interrupted; finishing the runs in flight (again to quit at once)");
                })
                .map_err(|e| e.to_string())
            })
            .clone()
            .map_err(|e| anyhow!("installing the Ctrl-C handler: {e}"))?;
        Ok(Self)
    }

    /// The flag the workers read.
    pub fn flag(self) -> &'static AtomicBool {
        &STOP
    }

    /// Whether a signal came.
    pub fn requested(self) -> bool {
        STOP.load(Ordering::SeqCst)
    }
}

/// The rows of an earlier CSV, by (id, algorithm), as their lines.
#[derive(Debug, Default)]
pub struct Previous(HashMap<(String, String), String>);

impl Previous {
    /// Reads `path` (absent: no rows). Its header must be this version's,
    /// and every line a whole row, or the resume would mix formats.
    pub fn read(path: &Path) -> Result<Self> {
        let text = match std::fs::read_to_string(path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Self::default()),
            Err(e) => bail!("--resume: {}: {e}", path.display()),
        };
        let mut lines = text.lines();
        if lines.next() != Some(COLUMNS) {
            bail!(
                "--resume: {}: not a bugsim batch CSV (its header differs)",
                path.display()
            );
        }
        let columns = COLUMNS.split(',').count();
        let mut rows = HashMap::new();
        for (i, line) in lines.enumerate() {
            let fields = split_csv(line);
            if fields.len() != columns {
                bail!(
                    "--resume: {}:{}: {} fields, expected {columns}",
                    path.display(),
                    i + 2,
                    fields.len()
                );
            }
            rows.insert((fields[0].clone(), fields[2].clone()), line.to_string());
        }
        Ok(Self(rows))
    }

    /// The earlier line of run (id, algorithm), if it finished then.
    pub fn line(&self, id: &str, algorithm: &str) -> Option<&str> {
        self.0.get(&(id.to_string(), algorithm.to_string())).map(String::as_str)
    }

    /// How many rows it holds.
    pub fn len(&self) -> usize {
        self.0.len()
    }
}

/// The fields of one CSV line as `Row::csv` writes them (quotes around a
/// field holding a comma, quote or newline; `""` inside for a quote).
fn split_csv(line: &str) -> Vec<String> {
    let mut fields = Vec::new();
    let mut field = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                field.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => fields.push(core::mem::take(&mut field)),
            _ => field.push(c),
        }
    }
    fields.push(field);
    fields
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_lines_split_as_row_csv_quotes_them() {
        assert_eq!(
            split_csv("a,\"b,c\",\"say \"\"hi\"\"\",,x"),
            ["a", "b,c", "say \"hi\"", "", "x"]
        );
    }
}
