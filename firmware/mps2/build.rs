//! Puts memory.x where the linker finds it and links with cortex-m-rt's
//! link.x; the scan log's path comes from `BUGSIM_SCAN_LOG` (set by
//! `cargo xtask mcu`), read by `include_bytes!` in main.rs.

use std::path::PathBuf;

fn main() -> Result<(), std::io::Error> {
    let out = PathBuf::from(std::env::var_os("OUT_DIR").unwrap_or_default());
    std::fs::write(out.join("memory.x"), include_bytes!("memory.x"))?;
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rustc-link-arg-bins=-Tlink.x");
    println!("cargo:rerun-if-changed=memory.x");
    println!("cargo:rerun-if-env-changed=BUGSIM_SCAN_LOG");
    Ok(())
}
