//! Every help page opens and lays out (every glyph it uses exists in the
//! app's fonts: the harness panics on a missing glyph). The help's pictures
//! are made by `cargo run -p bug-web --example help_pictures`.

use bug_web::Action;

use crate::common::*;

#[test]
fn every_help_page_opens_and_renders_its_text() {
    let mut h = harness();
    for p in bug_web::help::PAGES {
        apply(&mut h, Action::OpenHelp(p.id.to_string()));
        frames(&mut h, 1);
        assert_eq!(h.state().help().page(), p.id);
        assert!(
            shows(&h, &format!("#help/{}", p.id)),
            "{}: the page address is shown",
            p.id
        );
    }
}
