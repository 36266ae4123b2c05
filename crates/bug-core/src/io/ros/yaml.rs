//! The map_server YAML, read with serde-saphyr.
//!
//! serde_yaml 0.9 is archived by its author (and took 53 s on a 200 KB file
//! of nested brackets before its depth limit). serde-saphyr (3.1, December
//! 2026, Bourumir Wyngs) is kept, pure safe Rust without libyaml, built to
//! be panic-free on malformed input and tested on wasm32 in its CI; its
//! default budget caps nesting at 64 levels and a document at 250 000
//! nodes, so a hostile file fails in milliseconds. Every key is read as a
//! loose `Node` with its line, so a wrong value gets this module's
//! message naming the key rather than a serde type error.

use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;
use std::path::PathBuf;

use serde::de::{self, Deserialize, Deserializer, IgnoredAny, MapAccess, SeqAccess, Visitor};
use serde_saphyr::Spanned;

use super::{RosMapMeta, RosMode};
use crate::io::IoError;

fn parse_err(name: &str, line: usize, message: impl Into<String>) -> IoError {
    IoError::Parse {
        path: name.to_string(),
        line,
        message: message.into(),
    }
}

/// One YAML value as the map_server keys need it. Read through
/// `deserialize_any`, so every key takes any YAML and a wrong kind gets this
/// module's message naming the key, not the YAML library's.
#[derive(Debug)]
enum Node {
    Bool(bool),
    Int(i64),
    Float(f64),
    Text(String),
    List(Vec<Node>),
    /// A mapping, null or anything else no map_server key accepts.
    Other,
}

impl Node {
    fn number(&self) -> Option<f64> {
        match *self {
            Node::Float(f) => Some(f),
            Node::Int(i) => Some(i as f64),
            _ => None,
        }
    }
}

impl<'de> Deserialize<'de> for Node {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(NodeVisitor)
    }
}

/// Builds a [`Node`] from whatever the YAML holds.
struct NodeVisitor;

impl<'de> Visitor<'de> for NodeVisitor {
    type Value = Node;

    fn expecting(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("a YAML value")
    }
    fn visit_bool<E: de::Error>(self, v: bool) -> Result<Node, E> {
        Ok(Node::Bool(v))
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Node, E> {
        Ok(Node::Int(v))
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Node, E> {
        Ok(i64::try_from(v).map_or(Node::Float(v as f64), Node::Int))
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Node, E> {
        Ok(Node::Float(v))
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<Node, E> {
        Ok(Node::Text(v.to_string()))
    }
    fn visit_unit<E: de::Error>(self) -> Result<Node, E> {
        Ok(Node::Other)
    }
    fn visit_none<E: de::Error>(self) -> Result<Node, E> {
        Ok(Node::Other)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Node, A::Error> {
        // The parser's depth budget bounds this recursion.
        let mut items = Vec::new();
        while let Some(item) = seq.next_element::<Node>()? {
            items.push(item);
        }
        Ok(Node::List(items))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Node, A::Error> {
        while map.next_entry::<IgnoredAny, IgnoredAny>()?.is_some() {}
        Ok(Node::Other)
    }
}

/// The map_server keys; others (`cost_translation_table`, comments, …) are
/// ignored as map_server ignores them. Each value keeps its line.
#[derive(Debug, serde::Deserialize)]
struct Fields {
    image: Option<Spanned<Node>>,
    resolution: Option<Spanned<Node>>,
    origin: Option<Spanned<Node>>,
    negate: Option<Spanned<Node>>,
    occupied_thresh: Option<Spanned<Node>>,
    free_thresh: Option<Spanned<Node>>,
    mode: Option<Spanned<Node>>,
}

/// 1-based line of a value (1 when the parser could not place it).
fn line_of(node: &Spanned<Node>) -> usize {
    usize::try_from(node.referenced.line()).map_or(1, |l| l.max(1))
}

/// Parses a map_server YAML text; errors give the 1-based line.
pub fn parse_ros_yaml(text: &str, name: &str) -> Result<RosMapMeta, IoError> {
    // The default budget bounds nesting (64), nodes and events, so a
    // hostile file fails fast instead of recursing or looping; one-line
    // messages, as the CLI prints them.
    let mut options = serde_saphyr::Options::default();
    options.with_snippet = false;
    let fields: Fields = serde_saphyr::from_str_with_options(text, options).map_err(|e| {
        let line = e.location().and_then(|l| usize::try_from(l.line()).ok()).unwrap_or(1);
        parse_err(name, line.max(1), crate::io::first_line(&e.to_string()))
    })?;
    let required =
        |node: Option<Spanned<Node>>, key: &str| node.ok_or_else(|| parse_err(name, 1, format!("missing key '{key}'")));
    let bad = |node: &Spanned<Node>, key: &str, what: &str| parse_err(name, line_of(node), format!("{key}: {what}"));
    let image_node = required(fields.image, "image")?;
    let Node::Text(image) = &image_node.value else {
        return Err(bad(&image_node, "image", "expected a file name"));
    };
    let resolution_node = required(fields.resolution, "resolution")?;
    let resolution = resolution_node
        .value
        .number()
        .filter(|r| r.is_finite() && *r > 0.0)
        .ok_or_else(|| bad(&resolution_node, "resolution", "expected a positive number"))?;
    let origin_node = required(fields.origin, "origin")?;
    let origin = match &origin_node.value {
        Node::List(items) => items.iter().map(Node::number).collect::<Option<Vec<f64>>>(),
        _ => None,
    }
    .filter(|o| o.len() == 3 && o.iter().all(|v| v.is_finite()))
    .ok_or_else(|| bad(&origin_node, "origin", "expected [x, y, yaw]"))?;
    let negate = match fields.negate {
        None => false,
        Some(n) => match n.value {
            Node::Bool(b) => b,
            Node::Int(i @ (0 | 1)) => i == 1,
            _ => return Err(bad(&n, "negate", "expected 0 or 1")),
        },
    };
    let thresh = |node: Option<Spanned<Node>>, key: &str, default: f64| -> Result<f64, IoError> {
        match node {
            None => Ok(default),
            Some(n) => n
                .value
                .number()
                .filter(|t| (0.0..=1.0).contains(t))
                .ok_or_else(|| bad(&n, key, "expected a number in [0, 1]")),
        }
    };
    let occupied_thresh = thresh(fields.occupied_thresh, "occupied_thresh", 0.65)?;
    let free_thresh_node = fields.free_thresh;
    let free_line = free_thresh_node.as_ref().map_or(1, line_of);
    let free_thresh = thresh(free_thresh_node, "free_thresh", 0.196)?;
    if free_thresh > occupied_thresh {
        return Err(parse_err(
            name,
            free_line,
            "free_thresh: must not exceed occupied_thresh",
        ));
    }
    let mode = match fields.mode {
        None => RosMode::Trinary,
        Some(n) => match &n.value {
            Node::Text(t) if t == "trinary" => RosMode::Trinary,
            Node::Text(t) if t == "scale" => RosMode::Scale,
            Node::Text(t) if t == "raw" => RosMode::Raw,
            _ => return Err(bad(&n, "mode", "expected trinary, scale or raw")),
        },
    };
    Ok(RosMapMeta {
        image: PathBuf::from(image),
        resolution,
        origin: [origin[0], origin[1], origin[2]],
        negate,
        occupied_thresh,
        free_thresh,
        mode,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const YAML: &str = "image: m.pgm\nresolution: 0.05\norigin: [-1.0, 2.5, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

    #[test]
    fn the_fields_of_a_map_server_file_are_read() {
        let meta = parse_ros_yaml(YAML, "m.yaml").expect("parses");
        assert_eq!(meta.image, PathBuf::from("m.pgm"));
        assert_eq!((meta.resolution, meta.origin), (0.05, [-1.0, 2.5, 0.0]));
        assert_eq!((meta.negate, meta.mode), (false, RosMode::Trinary));
        assert_eq!((meta.occupied_thresh, meta.free_thresh), (0.65, 0.196));
    }

    #[test]
    fn malformed_yaml_names_the_line() {
        let msg = |t: &str| format!("{}", parse_ros_yaml(t, "bad.yaml").expect_err("rejected"));
        assert_eq!(
            msg("image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\n"),
            "bad.yaml:2: resolution: expected a positive number"
        );
        assert_eq!(
            msg("image: m.pgm\nresolution: 0.1\norigin: [0, 0]\n"),
            "bad.yaml:3: origin: expected [x, y, yaw]"
        );
        assert_eq!(
            msg("image: m.pgm\norigin: [0, 0, 0]\n"),
            "bad.yaml:1: missing key 'resolution'"
        );
        assert!(msg("image: m.pgm\nresolution: 0.1\n  bad: : x\norigin: [0,0,0]\n").starts_with("bad.yaml:3: "));
        assert_eq!(
            msg("image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 3\n"),
            "bad.yaml:4: negate: expected 0 or 1"
        );
    }

    #[test]
    fn integers_booleans_block_lists_and_unknown_keys_are_read() {
        let text = "# saved by hand\nimage: \"m.pgm\"\nresolution: 1\norigin:\n  - -3\n  - 2.5\n  - 0\nnegate: true\nmode: scale\ncost_translation_table: {a: [1, 2]}\n";
        let meta = parse_ros_yaml(text, "m.yaml").expect("parses");
        assert_eq!(meta.image, PathBuf::from("m.pgm"));
        assert_eq!(meta.resolution, 1.0);
        assert_eq!(meta.origin, [-3.0, 2.5, 0.0]);
        assert!(meta.negate);
        assert_eq!(meta.mode, RosMode::Scale);
        assert_eq!((meta.occupied_thresh, meta.free_thresh), (0.65, 0.196));
    }

    #[test]
    fn a_wrong_kind_of_value_names_its_key_and_line() {
        let msg = |t: &str| format!("{}", parse_ros_yaml(t, "bad.yaml").expect_err("rejected"));
        assert_eq!(
            msg("resolution: 0.1\nimage: [m.pgm]\norigin: [0, 0, 0]\n"),
            "bad.yaml:2: image: expected a file name"
        );
        assert_eq!(
            msg("image: m.pgm\nresolution: 0.1\norigin: [0, x, 0]\n"),
            "bad.yaml:3: origin: expected [x, y, yaw]"
        );
        assert_eq!(
            msg("image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nfree_thresh: 0.9\n"),
            "bad.yaml:4: free_thresh: must not exceed occupied_thresh"
        );
        assert_eq!(
            msg("image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nmode: {raw: 1}\n"),
            "bad.yaml:4: mode: expected trinary, scale or raw"
        );
        assert!(msg("- image: m.pgm\n").starts_with("bad.yaml:1: "));
        assert!(msg("image: a.pgm\nimage: b.pgm\n").starts_with("bad.yaml:"));
    }

    #[test]
    fn a_200_kb_yaml_of_nested_brackets_is_refused_by_the_depth_limit() {
        // serde_yaml 0.9 took 53 s on this before its own limit (issue 16).
        let closed = format!(
            "image: m.pgm\nresolution: 0.1\norigin: {}{}\n",
            "[".repeat(100_000),
            "]".repeat(100_000)
        );
        let open = format!("image: m.pgm\norigin: {}", "[".repeat(200_000));
        let blocks = format!("image: m.pgm\norigin:\n{}", "- ".repeat(100_000));
        for text in [closed, open, blocks] {
            assert!(text.len() >= 200_000);
            let e = parse_ros_yaml(&text, "deep.yaml").expect_err("too deep");
            let msg = e.to_string();
            assert!(msg.starts_with("deep.yaml:"), "{msg}");
            assert!(!msg.contains('\n'), "one line: {msg}");
        }
    }
}
