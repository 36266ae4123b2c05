//! The client's messages and how a line becomes one, in memory bounded by
//! the line rather than by what it claims: the `type` is read first with
//! every other value skipped, then the line again as that message, whose
//! `ranges` stop at [`MAX_RANGES`]. (serde's internally tagged enums buffer
//! a whole message as generic values before looking at its tag — 200 000
//! `null`s in a 1 MiB line would take 6 MB — so they are not used here.)

use core::fmt;

use serde::de::{Error, SeqAccess, Visitor};
use serde::{Deserialize, Deserializer};

use super::MAX_RANGES;

/// A message from the client.
#[derive(Debug)]
pub(super) enum ClientMessage {
    Hello(Hello),
    Scan(ScanMessage),
    Pose(PoseMessage),
}

impl ClientMessage {
    /// Reads one line's message.
    pub(super) fn parse(text: &str) -> Result<Self, serde_json::Error> {
        #[derive(Deserialize)]
        struct Tag {
            #[serde(rename = "type")]
            kind: String,
        }
        let tag: Tag = serde_json::from_str(text)?;
        match tag.kind.as_str() {
            "hello" => serde_json::from_str(text).map(Self::Hello),
            "scan" => serde_json::from_str(text).map(Self::Scan),
            "pose" => serde_json::from_str(text).map(Self::Pose),
            other => Err(serde_json::Error::unknown_variant(other, &["hello", "scan", "pose"])),
        }
    }
}

#[derive(Debug, Deserialize)]
pub(super) struct Hello {
    pub version: u32,
    pub goal: [f64; 2],
    #[serde(default)]
    pub start: Option<[f64; 3]>,
}

#[derive(Debug, Deserialize)]
pub(super) struct ScanMessage {
    #[serde(default)]
    pub pose: Option<[f64; 3]>,
    pub angle_min: f64,
    pub angle_increment: f64,
    #[serde(deserialize_with = "at_most_max_ranges")]
    pub ranges: Vec<Option<f64>>,
    #[serde(default)]
    pub max_range: Option<f64>,
}

#[derive(Debug, Deserialize)]
pub(super) struct PoseMessage {
    pub pose: [f64; 3],
}

/// Deserializes an array of ranges (numbers or `null`), failing at its
/// `MAX_RANGES + 1`-th value instead of collecting all of them first.
fn at_most_max_ranges<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Option<f64>>, D::Error> {
    d.deserialize_seq(Ranges)
}

struct Ranges;

impl<'de> Visitor<'de> for Ranges {
    type Value = Vec<Option<f64>>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "an array of at most {MAX_RANGES} ranges")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
        let mut out = Vec::with_capacity(seq.size_hint().unwrap_or(0).min(MAX_RANGES));
        while let Some(r) = seq.next_element::<Option<f64>>()? {
            if out.len() == MAX_RANGES {
                return Err(A::Error::custom(format!("ranges: more than {MAX_RANGES} values")));
            }
            out.push(r);
        }
        Ok(out)
    }
}
