//! `cargo xtask mcu`: bug-core on a Cortex-M4F in QEMU, checked bit for bit
//! against the host.
//!
//! Installs what it needs (the rustup target `thumbv7em-none-eabihf`,
//! rustup's `llvm-tools` for the sizes, Debian's `qemu-system-arm` through
//! apt-get), checks the firmware workspace `firmware/` (its own, outside the
//! project's: fmt, clippy `-D warnings` on host and board, the format's
//! tests), records the default scenario's scans with `bug-record` into
//! `target/mcu/scans.bin` together with the host's decisions on them
//! (`target/mcu/native.txt`), builds the firmware `bug-mps2` in release
//! around that log, runs it on QEMU's `mps2-an386` and compares its
//! decisions (`target/mcu/board.txt`) with the host's line by line: every
//! number is an f64's bit pattern, so equal lines are equal bits. Fails on
//! the first decision that differs, naming it. Then reports flash and RAM
//! use against issue 16's budget and the instructions per decision.

use core::time::Duration;
use std::collections::HashMap;
use std::fs::{self, File};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

use anyhow::{Context, Result, bail};

use crate::web::run_checked;
use crate::workspace_root;

/// The board's Rust target.
const TARGET: &str = "thumbv7em-none-eabihf";
/// The recorded run's step: the patent's 0.02 takes 38 869 scans, a log of
/// about 8 MB (more than the board's 4 MiB of code memory) and an hour of
/// emulation; a step of 1 takes 813 scans of the same obstacles.
const STEP: &str = "1";
/// Longest the board may take (it needs about 15 s).
const QEMU_TIMEOUT: Duration = Duration::from_secs(300);
/// Issue 16's budget for the polyline Bug pilot.
const FLASH_BUDGET: u64 = 256 * 1024;
const RAM_BUDGET: u64 = 96 * 1024;

/// Runs the task.
pub fn run() -> Result<()> {
    let started = Instant::now();
    let root = workspace_root();
    let target_dir = std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from);
    let out = target_dir.join("mcu");
    ensure_tools()?;
    // `cargo SUBCOMMAND` on the firmware workspace, into the same target
    // directory as the project's.
    let cargo = |subcommand: &str| {
        let mut cmd = Command::new("cargo");
        cmd.arg(subcommand)
            .arg("--manifest-path")
            .arg(root.join("firmware/Cargo.toml"))
            .env("CARGO_TARGET_DIR", &target_dir)
            .env("BUGSIM_SCAN_LOG", out.join("scans.bin"))
            .current_dir(&root);
        cmd
    };
    run_checked(cargo("fmt").args(["--all", "--check"]))?;
    let mut record = cargo("run");
    record.args(["--quiet", "-p", "bug-record", "--"]);
    record.arg(root.join("maps/default.png")).arg(&out).arg(STEP);
    run_checked(&mut record).context("recording the default scenario")?;
    let host_crates = ["-p", "bug-replay", "-p", "bug-record"];
    let deny = ["--", "-D", "warnings"];
    run_checked(cargo("clippy").arg("--all-targets").args(host_crates).args(deny))?;
    run_checked(cargo("test").arg("--quiet").args(host_crates))?;
    let board = ["-p", "bug-mps2", "--target", TARGET, "--release"];
    run_checked(cargo("clippy").args(board).args(deny))?;
    run_checked(cargo("build").args(board))?;
    let elf = target_dir.join(TARGET).join("release/bug-mps2");
    let qemu_started = Instant::now();
    let board_out = run_qemu(&elf, &out)?;
    let qemu_secs = qemu_started.elapsed().as_secs_f64();
    let native = fs::read_to_string(out.join("native.txt")).context("reading the host's decisions")?;
    let decisions = compare(&native, &board_out)?;
    println!("mcu: {decisions} decisions on the board, bit for bit the host's (QEMU {qemu_secs:.1} s)");
    let usage = Usage::parse(&board_out)?;
    let sizes = Sections::of(&elf)?;
    for line in report(&sizes, &usage) {
        println!("mcu: {line}");
    }
    println!("mcu: done in {:.0} s", started.elapsed().as_secs_f64());
    Ok(())
}

/// Installs the rustup target, llvm-tools and QEMU when missing.
fn ensure_tools() -> Result<()> {
    // Both are quick no-ops when already installed.
    run_checked(
        Command::new("rustup")
            .args(["target", "add", TARGET])
            .stdout(Stdio::null()),
    )?;
    run_checked(
        Command::new("rustup")
            .args(["component", "add", "llvm-tools"])
            .stdout(Stdio::null()),
    )?;
    if has_qemu() {
        return Ok(());
    }
    println!("mcu: installing qemu-system-arm with apt-get");
    let root = Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| o.stdout.starts_with(b"0\n"));
    let apt = |args: &[&str]| {
        let mut cmd = Command::new(if root { "apt-get" } else { "sudo" });
        if !root {
            cmd.arg("apt-get");
        }
        cmd.args(args).env("DEBIAN_FRONTEND", "noninteractive");
        cmd
    };
    let install = ["install", "-y", "--no-install-recommends", "qemu-system-arm"];
    // A fresh machine may have no package lists yet: update once and retry.
    if run_checked(&mut apt(&install)).is_err() {
        run_checked(&mut apt(&["update"]))?;
        run_checked(&mut apt(&install))?;
    }
    if !has_qemu() {
        bail!("apt-get installed qemu-system-arm but `qemu-system-arm --version` still fails");
    }
    Ok(())
}

fn has_qemu() -> bool {
    Command::new("qemu-system-arm")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

/// Runs the firmware on QEMU's mps2-an386 and returns what it printed.
/// `-icount shift=0`: one instruction per virtual nanosecond, which the
/// firmware's SysTick turns into instruction counts.
fn run_qemu(elf: &Path, out: &Path) -> Result<String> {
    let stdout_path = out.join("board.txt");
    let stderr_path = out.join("board.err");
    let mut child = Command::new("qemu-system-arm")
        .args(["-M", "mps2-an386", "-nographic", "-monitor", "none"])
        .args(["-semihosting-config", "enable=on,target=native", "-icount", "shift=0"])
        .arg("-kernel")
        .arg(elf)
        .stdin(Stdio::null())
        .stdout(File::create(&stdout_path)?)
        .stderr(File::create(&stderr_path)?)
        .spawn()
        .context("starting qemu-system-arm")?;
    let deadline = Instant::now() + QEMU_TIMEOUT;
    let status = loop {
        if let Some(status) = child.try_wait()? {
            break status;
        }
        if Instant::now() > deadline {
            child.kill()?;
            child.wait()?;
            bail!("the board did not finish in {} s", QEMU_TIMEOUT.as_secs());
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    let printed = fs::read_to_string(&stdout_path)?;
    if !status.success() {
        let errors = fs::read_to_string(&stderr_path).unwrap_or_default();
        let last = printed.lines().rfind(|l| !l.starts_with('#')).unwrap_or("none");
        bail!(
            "the board failed ({status}) after the decision `{last}`: {}",
            errors.trim().replace('\n', " / ")
        );
    }
    Ok(printed)
}

/// Compares the board's decision lines with the host's; returns how many
/// there are, or names the first that differs.
fn compare(native: &str, board: &str) -> Result<usize> {
    let host: Vec<&str> = native.lines().collect();
    let got: Vec<&str> = board.lines().filter(|l| !l.starts_with('#')).collect();
    for (i, (h, b)) in host.iter().zip(&got).enumerate() {
        if h != b {
            bail!("decision {i} differs: host `{h}`, board `{b}`{}", first_field(h, b));
        }
    }
    if host.len() != got.len() {
        bail!("the host made {} decisions, the board {}", host.len(), got.len());
    }
    Ok(host.len())
}

/// The first differing field of two decision lines, with the values of
/// the bit patterns in it.
fn first_field(host: &str, board: &str) -> String {
    let Some((h, b)) = host
        .split([' ', ':', ',', '='])
        .zip(board.split([' ', ':', ',', '=']))
        .find(|(h, b)| h != b)
    else {
        return String::new();
    };
    let value = |bits: &str| {
        u64::from_str_radix(bits, 16)
            .ok()
            .filter(|_| bits.len() == 16)
            .map(f64::from_bits)
    };
    match (value(h), value(b)) {
        (Some(x), Some(y)) => format!(" (first at {h} = {x:e} on the host, {b} = {y:e} on the board)"),
        _ => format!(" (first at `{h}` against `{b}`)"),
    }
}

/// The board's closing `#` lines: what the run used.
#[derive(Debug, Default, PartialEq)]
struct Usage {
    values: HashMap<String, u64>,
}

impl Usage {
    /// Reads every `key value` pair of the `#` lines (after each line's
    /// first word, which names it).
    fn parse(board: &str) -> Result<Self> {
        let mut values = HashMap::new();
        for line in board.lines().filter_map(|l| l.strip_prefix('#')) {
            let words: Vec<&str> = line.split_whitespace().skip(1).collect();
            for pair in words.chunks(2) {
                if let [key, value] = pair
                    && let Ok(v) = value.parse()
                {
                    values.insert((*key).to_string(), v);
                }
            }
        }
        Ok(Self { values })
    }

    fn get(&self, key: &str) -> Result<u64> {
        self.values
            .get(key)
            .copied()
            .with_context(|| format!("the board did not report {key}"))
    }
}

/// Section sizes of the firmware, from llvm-size.
#[derive(Debug, Default, PartialEq)]
struct Sections {
    sizes: HashMap<String, u64>,
}

impl Sections {
    /// Runs rustup's llvm-size on `elf`.
    fn of(elf: &Path) -> Result<Self> {
        let libdir = Command::new("rustc").args(["--print", "target-libdir"]).output()?;
        let libdir = PathBuf::from(String::from_utf8_lossy(&libdir.stdout).trim());
        let tool = libdir
            .parent()
            .map(|p| p.join("bin/llvm-size"))
            .context("rustc's target-libdir")?;
        let out = Command::new(&tool)
            .arg("-A")
            .arg(elf)
            .output()
            .with_context(|| format!("running {}", tool.display()))?;
        if !out.status.success() {
            bail!("{} -A {} failed", tool.display(), elf.display());
        }
        Ok(Self::parse(&String::from_utf8_lossy(&out.stdout)))
    }

    /// Reads `llvm-size -A`'s `name size address` rows.
    fn parse(text: &str) -> Self {
        let sizes = text
            .lines()
            .filter_map(|l| {
                let mut w = l.split_whitespace();
                let name = w.next().filter(|n| n.starts_with('.'))?;
                Some((name.to_string(), w.next()?.parse().ok()?))
            })
            .collect();
        Self { sizes }
    }

    fn sum(&self, names: &[&str]) -> u64 {
        names.iter().filter_map(|n| self.sizes.get(*n)).sum()
    }
}

fn kib(bytes: u64) -> String {
    format!("{:.1} KiB", bytes as f64 / 1024.0)
}

/// Flash, RAM and instructions, against the budget.
fn report(sections: &Sections, usage: &Usage) -> Vec<String> {
    let mut lines = Vec::new();
    let flash = sections.sum(&[".vector_table", ".text", ".rodata", ".data"]);
    let over = |used: u64, budget: u64| {
        if used <= budget {
            format!("within the {} budget", kib(budget))
        } else {
            format!("OVER the {} budget by {}", kib(budget), kib(used - budget))
        }
    };
    lines.push(format!(
        "flash {flash} B ({}): .text {}, .rodata {}, vectors {}; {}",
        kib(flash),
        sections.sum(&[".text"]),
        sections.sum(&[".rodata"]),
        sections.sum(&[".vector_table"]),
        over(flash, FLASH_BUDGET)
    ));
    lines.push(format!(
        "scan log {} B in its own region (not counted as firmware)",
        sections.sum(&[".scan_log"])
    ));
    let fields = ["heap_peak", "heap_size", "stack_peak", "stack_size", "decisions"];
    let got: Result<Vec<u64>> = fields.iter().map(|k| usage.get(k)).collect();
    let [heap_peak, heap_size, stack_peak, stack_size, decisions] = match got.as_deref() {
        Ok(&[a, b, c, d, e]) => [a, b, c, d, e],
        _ => return lines,
    };
    let statics = sections.sum(&[".data", ".bss", ".uninit"]).saturating_sub(heap_size);
    let used = statics + heap_peak + stack_peak;
    lines.push(format!(
        "RAM used {used} B ({}): heap peak {heap_peak}, stack peak {stack_peak}, statics {statics}; {}; \
         reserved {} (heap {}, stack {})",
        kib(used),
        over(used, RAM_BUDGET),
        kib(statics + heap_size + stack_size),
        kib(heap_size),
        kib(stack_size)
    ));
    if let (Ok(total), Ok(max), Ok(loop_expected), Ok(loop_counted)) = (
        usage.get("instructions_total"),
        usage.get("instructions_max"),
        usage.get("loop_instructions"),
        usage.get("counted"),
    ) {
        lines.push(format!(
            "instructions per decision: mean {}, max {max} (QEMU -icount shift=0 and SysTick; \
             a loop of {loop_expected} instructions counted as {loop_counted})",
            total / decisions.max(1)
        ));
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    const HOST: &str = "0 straight:3ff0000000000000 go_to_goal - - -\n1 turn:3fb999999999999a avoid_turn - - -\n";

    #[test]
    fn equal_decisions_pass_and_the_usage_lines_are_skipped() {
        let board = format!("# calibration loop_instructions 2 counted 2\n{HOST}# usage decisions 2\n");
        assert_eq!(compare(HOST, &board).unwrap(), 2);
    }

    #[test]
    fn the_first_differing_decision_is_named_with_its_values() {
        // 0x3fb999999999999a is 0.1; one bit less is the next f64 below it.
        let board = HOST.replace("3fb999999999999a", "3fb9999999999999");
        let e = compare(HOST, &board).unwrap_err().to_string();
        assert!(e.starts_with("decision 1 differs"), "{e}");
        assert!(e.contains("3fb999999999999a = 1e-1 on the host"), "{e}");
        assert!(
            e.contains("3fb9999999999999 = 9.999999999999999e-2 on the board"),
            "{e}"
        );
    }

    #[test]
    fn a_board_that_stops_early_fails() {
        let board = HOST.lines().next().unwrap_or_default();
        let e = compare(HOST, board).unwrap_err().to_string();
        assert_eq!(e, "the host made 2 decisions, the board 1");
    }

    #[test]
    fn sizes_and_usage_make_the_budget_lines() {
        let sections = Sections::parse(
            "elf  :\nsection size addr\n.vector_table 1024 0\n.text 200000 1024\n.rodata 1000 9\n\
             .scan_log 5000 262144\n.bss 70000 536870912\nTotal 277024\n",
        );
        let usage = Usage::parse(
            "# calibration loop_instructions 2000000 counted 2000000\n0 stop stopped - goal -\n\
             # usage decisions 4 instructions_total 400 instructions_max 200 heap_peak 50000 heap_size 65536 \
             stack_peak 4096 stack_size 30000\n",
        )
        .unwrap();
        let lines = report(&sections, &usage);
        // Flash: 1024 + 200000 + 1000 = 202024 B ≤ 262144. RAM: statics are
        // 70000 − 65536 = 4464 B, plus 50000 + 4096 = 58560 B ≤ 98304.
        assert!(lines[0].starts_with("flash 202024 B (197.3 KiB)"), "{}", lines[0]);
        assert!(lines[0].ends_with("within the 256.0 KiB budget"), "{}", lines[0]);
        assert_eq!(lines[1], "scan log 5000 B in its own region (not counted as firmware)");
        assert!(lines[2].starts_with("RAM used 58560 B"), "{}", lines[2]);
        assert!(lines[2].contains("within the 96.0 KiB budget"), "{}", lines[2]);
        assert!(
            lines[3].starts_with("instructions per decision: mean 100, max 200"),
            "{}",
            lines[3]
        );
    }
}
