//! The parameter list in docs/cli.md is the parameter table: this test
//! writes the list from `bug_core::params::PARAM_TABLE` (and the rules
//! between parameters from `CROSS_RULES`) and fails when the docs say
//! anything else, printing the text they should hold. After a change to
//! the table, rewrite the docs' list with
//!
//! ```sh
//! BUGSIM_WRITE_DOCS=1 cargo test -p bug-tests --test docs_params
//! ```

use std::fmt::Write as _;

use bug_core::params::{CROSS_RULES, PARAM_TABLE, ParamGroup};
use bug_tests::repo_root;

/// The line before the generated list.
const BEGIN: &str = "<!-- parameter list: generated from bug_core::params::PARAM_TABLE, \
                     checked by tests/tests/docs_params.rs -->";

/// The line after it.
const END: &str = "<!-- end of parameter list -->";

/// The list as docs/cli.md must hold it, between `BEGIN` and `END`.
fn parameter_list() -> String {
    let mut out = String::new();
    for &group in ParamGroup::ALL {
        let _ = writeln!(out, "\n### {}\n", group.label());
        out.push_str("| key (`--set`) | parameter | default | valid | unit | meaning |\n");
        out.push_str("|---|---|---|---|---|---|\n");
        for spec in PARAM_TABLE.iter().filter(|s| s.group == group) {
            let _ = writeln!(
                out,
                "| `{}` | {} | {} | {} | {} | {} |",
                spec.key,
                spec.label,
                spec.default_value(),
                spec.range_text(),
                spec.unit,
                spec.doc
            );
        }
    }
    out.push_str("\n### Rules between parameters\n\n");
    out.push_str("Checked after each parameter's own range, in this order:\n\n");
    for rule in CROSS_RULES {
        let _ = writeln!(out, "- {}", rule.doc);
    }
    out.push('\n');
    out
}

#[test]
fn docs_list_every_parameter_as_the_table_does() {
    let path = repo_root().join("docs/cli.md");
    let docs = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let (Some(begin), Some(end)) = (docs.find(BEGIN), docs.find(END)) else {
        panic!("{} lacks the lines\n{BEGIN}\n{END}", path.display());
    };
    let start = begin + BEGIN.len() + 1;
    let expected = parameter_list();
    if docs.get(start..end) == Some(expected.as_str()) {
        return;
    }
    if std::env::var_os("BUGSIM_WRITE_DOCS").is_some() {
        let rewritten = format!("{}{}{}", &docs[..start], expected, &docs[end..]);
        std::fs::write(&path, rewritten).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        return;
    }
    panic!(
        "{} disagrees with PARAM_TABLE; between its marker lines it should read:\n{expected}\n\
         (BUGSIM_WRITE_DOCS=1 cargo test -p bug-tests --test docs_params writes it)",
        path.display()
    );
}
