//! `bug-fuzz`: the stable short fuzz runner ([`bug_fuzz::runner`]).

fn main() -> std::process::ExitCode {
    bug_fuzz::runner::main_with_args(std::env::args().skip(1))
}
