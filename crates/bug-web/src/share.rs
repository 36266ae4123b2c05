//! Share by link: the whole scenario in the URL fragment, `#s=<data>`.
//!
//! Entry points: [`encode`] (a document → the fragment, without `#`),
//! [`decode`] (a link, a fragment or `s=<data>` → the document),
//! [`is_share_fragment`], [`LinkError`].
//!
//! `<data>` is base64url (no padding) of one version byte ([`LINK_VERSION`])
//! followed by the zlib stream (deflate plus an Adler-32 checksum, so a
//! damaged link is refused rather than read as another map) of the
//! scenario file's compact JSON — the very file File → Save scenario
//! writes, read back by [`Document::from_json`].
//!
//! Measured on 640 × 400 maps, the link's `#s=…` in characters (the page's
//! address comes before it):
//!
//! | map                                  | PNG in the file | text rows | cells as bits |
//! |--------------------------------------|-----------------|-----------|---------------|
//! | `maps/default.png`                   | 1271            | 2086      | 878           |
//! | free, with walls, a box and a stroke | 1950            | 2487      | 1267          |
//!
//! The file's own PNG form is used: it is shorter than the file's other
//! map form (text rows, which a link could carry with no new format), and
//! a bit-packed grid, shorter again, would be a second map format to keep;
//! both lengths are far below what chat programs accept (about 8000).
//!
//! Decoding never allocates more than [`MAX_SCENARIO_BYTES`] for the
//! inflated text, so a hostile link cannot ask for gigabytes.

use base64::Engine as _;

use crate::document::{Document, ScenarioError};

/// What a share fragment starts with (help pages use `help/`).
pub const PREFIX: &str = "s=";

/// The link format version this build writes and reads (the first byte).
pub const LINK_VERSION: u8 = 1;

/// The largest scenario text a link may inflate to: 8 MiB, far above any
/// link that would survive a chat (a hand-written file with a text-rows map
/// of 2800 × 2800 cells still fits).
pub const MAX_SCENARIO_BYTES: usize = 8 << 20;

/// zlib level 10 of miniz: the slowest and smallest (the text is a few
/// kilobytes).
const LEVEL: u8 = 10;

const B64: base64::engine::GeneralPurpose = base64::engine::general_purpose::URL_SAFE_NO_PAD;

/// Why a link does not open; each message is one line.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LinkError {
    /// The fragment does not start with `s=`.
    #[error("it is not a bugsim share link (its address does not end in #s=…)")]
    NotALink,
    /// The data is not base64url (a character outside `A–Z a–z 0–9 - _`,
    /// or a length no base64 has).
    #[error("the link is damaged (not base64url)")]
    Base64,
    /// Nothing after `s=`.
    #[error("the link is empty after #s=")]
    Empty,
    /// A link format this build does not read: a link from a newer
    /// bugsim, or (far more often) a damaged one.
    #[error("the link is damaged or needs a newer bugsim (link format {0}; this build reads {LINK_VERSION})")]
    Version(u8),
    /// The compressed data does not inflate (truncated or corrupt).
    #[error("the link is damaged or cut short ({0})")]
    Inflate(String),
    /// It inflates (or its scenario would) to more than [`MAX_SCENARIO_BYTES`].
    #[error("the scenario is larger than the {} MiB a link may carry", MAX_SCENARIO_BYTES >> 20)]
    TooLarge,
    /// The inflated data is not UTF-8 text.
    #[error("the link's scenario is not text")]
    NotText,
    /// The text is not a scenario this build reads.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
}

/// Whether a URL fragment (without `#`) is a share link's.
pub fn is_share_fragment(hash: &str) -> bool {
    hash.starts_with(PREFIX)
}

/// The fragment (without `#`) that carries `doc`: `s=<data>`; refused
/// ([`LinkError::TooLarge`]) when the scenario file would exceed
/// [`MAX_SCENARIO_BYTES`], which no link could then open.
pub fn encode(doc: &Document) -> Result<String, LinkError> {
    let json = serde_json::to_vec(&doc.to_file()).map_err(|_| LinkError::TooLarge)?;
    if json.len() > MAX_SCENARIO_BYTES {
        return Err(LinkError::TooLarge);
    }
    let mut data = vec![LINK_VERSION];
    data.extend(miniz_oxide::deflate::compress_to_vec_zlib(&json, LEVEL));
    Ok(format!("{PREFIX}{}", B64.encode(data)))
}

/// The scenario file text a link carries. `link` may be a whole address,
/// a fragment with or without `#`, or just `s=<data>`.
pub fn decode_json(link: &str) -> Result<String, LinkError> {
    let hash = link.trim().rsplit_once('#').map_or(link.trim(), |(_, h)| h);
    let data = hash.strip_prefix(PREFIX).ok_or(LinkError::NotALink)?;
    if data.is_empty() {
        return Err(LinkError::Empty);
    }
    let bytes = B64.decode(data).map_err(|_| LinkError::Base64)?;
    let (&version, packed) = bytes.split_first().ok_or(LinkError::Empty)?;
    if version != LINK_VERSION {
        return Err(LinkError::Version(version));
    }
    let json =
        miniz_oxide::inflate::decompress_to_vec_zlib_with_limit(packed, MAX_SCENARIO_BYTES).map_err(|e| {
            match e.status {
                miniz_oxide::inflate::TINFLStatus::HasMoreOutput => LinkError::TooLarge,
                _ => LinkError::Inflate(e.to_string()),
            }
        })?;
    String::from_utf8(json).map_err(|_| LinkError::NotText)
}

/// The document a link carries; see [`decode_json`]. Parameters are read
/// as given; the caller validates them, as for an opened file.
pub fn decode(link: &str) -> Result<Document, LinkError> {
    Ok(Document::from_json(&decode_json(link)?)?)
}

#[cfg(test)]
mod tests {
    use bug_core::prelude::*;

    use super::*;
    use crate::document::Mark;

    /// The default scenario with a few walls drawn, a mark and changed
    /// parameters: what a user shares.
    fn drawn() -> Document {
        let mut d = Document {
            map: crate::document::blank_map(640, 400).expect("map"),
            ..Document::default()
        };
        crate::tools::paint_polyline(
            &mut d.map,
            &[
                Point::new(250.0, 60.0),
                Point::new(250.0, 340.0),
                Point::new(330.0, 340.0),
            ],
            4.0,
        );
        crate::tools::paint_rect(&mut d.map, Point::new(420.0, 40.0), Point::new(520.0, 120.0), true);
        crate::tools::paint_stroke(&mut d.map, Point::new(60.0, 300.0), Point::new(200.0, 360.0), 6.0, true);
        d.marks.push(Mark {
            x: 300.0,
            y: 100.0,
            label: "door".into(),
        });
        d.params.rho = 1.5;
        d.start.theta_deg = 12.5;
        d
    }

    fn data_of(fragment: &str) -> Vec<u8> {
        B64.decode(fragment.strip_prefix(PREFIX).expect("prefix"))
            .expect("base64")
    }

    fn fragment_of(bytes: &[u8]) -> String {
        format!("{PREFIX}{}", B64.encode(bytes))
    }

    #[test]
    fn a_real_scenario_round_trips_exactly() {
        for d in [Document::default(), drawn()] {
            let link = encode(&d).expect("encodes");
            assert!(link.starts_with("s=") && is_share_fragment(&link));
            assert!(link.bytes().all(|b| b.is_ascii_alphanumeric() || b"-_=".contains(&b)));
            let back = decode(&format!("https://example.invalid/bugsim/?backend=gl#{link}")).expect("decodes");
            assert_eq!(back, d);
            assert_eq!(back.to_json(), d.to_json(), "the scenario file is the same");
            assert_eq!(decode(&format!("#{link}")).expect("fragment"), d);
        }
    }

    #[test]
    fn typical_links_are_short_enough_for_a_chat() {
        let default = encode(&Document::default()).expect("encodes").len() + 1;
        let drawn = encode(&drawn()).expect("encodes").len() + 1;
        println!("link fragment lengths: default map {default}, drawn map {drawn}");
        assert!(default < 4000 && drawn < 4000, "{default} {drawn}");
    }

    #[test]
    fn a_truncated_link_is_refused() {
        let link = encode(&drawn()).expect("encodes");
        for cut in [link.len() - 1, link.len() - 7, link.len() / 2, 10] {
            let e = decode(&link[..cut]).expect_err("truncated");
            assert!(matches!(e, LinkError::Inflate(_) | LinkError::Base64), "cut {cut}: {e}");
        }
        assert_eq!(decode("s="), Err(LinkError::Empty));
        assert_eq!(decode("help/contents"), Err(LinkError::NotALink));
    }

    #[test]
    fn corrupt_base64_is_refused() {
        let link = encode(&Document::default()).expect("encodes");
        let bad = format!("{}*{}", &link[..20], &link[21..]);
        assert!(matches!(decode(&bad), Err(LinkError::Base64)));
        assert!(matches!(
            decode("s=garbage"),
            Err(LinkError::Base64) | Err(LinkError::Version(_))
        ));
        let e = decode("s=garbage!").expect_err("garbage");
        assert!(e.to_string().starts_with("the link is damaged"), "{e}");
    }

    #[test]
    fn corrupt_deflate_is_refused_by_the_checksum() {
        let mut bytes = data_of(&encode(&drawn()).expect("encodes"));
        // A flipped bit in the middle: the data may still inflate, but not
        // to the text whose checksum the stream carries.
        let mid = bytes.len() / 2;
        bytes[mid] ^= 0x10;
        assert!(matches!(decode(&fragment_of(&bytes)), Err(LinkError::Inflate(_))));
        assert!(matches!(
            decode(&fragment_of(&[LINK_VERSION, 1, 2, 3, 4, 5])),
            Err(LinkError::Inflate(_))
        ));
    }

    #[test]
    fn a_wrong_version_is_refused() {
        let mut bytes = data_of(&encode(&Document::default()).expect("encodes"));
        bytes[0] = 2;
        let e = decode(&fragment_of(&bytes)).expect_err("version 2");
        assert_eq!(e, LinkError::Version(2));
        assert_eq!(
            e.to_string(),
            "the link is damaged or needs a newer bugsim (link format 2; this build reads 1)"
        );
    }

    #[test]
    fn bad_content_is_refused_with_the_scenario_message() {
        let pack_text = |text: &[u8]| {
            let mut bytes = vec![LINK_VERSION];
            bytes.extend(miniz_oxide::deflate::compress_to_vec_zlib(text, 6));
            fragment_of(&bytes)
        };
        assert!(matches!(
            decode(&pack_text(b"{\"not\": \"a scenario\"}")),
            Err(LinkError::Scenario(ScenarioError::Syntax(_)))
        ));
        assert_eq!(decode(&pack_text(&[0xff, 0xfe, 0])), Err(LinkError::NotText));
        let newer = Document::default()
            .to_json()
            .replace("\"version\": 1", "\"version\": 9");
        assert_eq!(
            decode(&pack_text(newer.as_bytes())),
            Err(LinkError::Scenario(ScenarioError::Version(9)))
        );
    }

    #[test]
    fn an_oversized_decompression_stops_at_the_cap() {
        // 1 GiB of spaces deflates to about a megabyte; here 64 MiB suffice
        // to pass the cap without the test itself using much memory.
        let bomb = vec![b' '; 64 << 20];
        let mut bytes = vec![LINK_VERSION];
        bytes.extend(miniz_oxide::deflate::compress_to_vec_zlib(&bomb, 6));
        assert!(bytes.len() < 1 << 20, "{}", bytes.len());
        assert_eq!(decode(&fragment_of(&bytes)), Err(LinkError::TooLarge));
    }
}
