//! Every help page opens and lays out (every glyph it uses exists in the
//! app's fonts: the harness panics on a missing glyph). The help's pictures
//! are made by `cargo run -p bug-web --example help_pictures`.

mod common;

use common::*;

#[test]
fn every_help_page_opens_and_renders_its_text() {
    let mut h = harness();
    for p in bug_web::help::PAGES {
        h.state_mut().help.open_page(p.id);
        frames(&mut h, 2);
        assert_eq!(h.state().help.page, p.id);
        assert!(
            shows(&h, &format!("#help/{}", p.id)),
            "{}: the page address is shown",
            p.id
        );
    }
}
