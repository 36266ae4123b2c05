//! CI's short fuzz step as a test target without libtest's harness:
//! `cargo test --workspace --test short_fuzz -- --runs 10000`
//! ([`bug_fuzz::runner`] says why a test target and not `cargo run`).

fn main() -> std::process::ExitCode {
    bug_fuzz::runner::main_with_args(std::env::args().skip(1))
}
