//! A small Markdown renderer for the help pages: headings, paragraphs,
//! bullet and numbered lists, tables, code blocks, quotes, pictures, and
//! inline bold, italics, code and links.
//!
//! Entry points: [`parse_blocks`] (text → [`Block`]s, pure and tested),
//! [`parse_inline`], [`show`] (draws blocks; returns the link clicked).
//! Only what the help pages use is supported.

use egui::{Color32, RichText};

/// An inline piece of text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Span {
    /// Plain, **bold**, *italic* or `code` text.
    Text {
        /// The text.
        text: String,
        /// Bold.
        bold: bool,
        /// Italic.
        italic: bool,
        /// Code.
        code: bool,
    },
    /// `[text](target)`.
    Link {
        /// What is shown.
        text: String,
        /// A page id, `#help/<id>`, or an address.
        target: String,
    },
}

/// A block of a page.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Block {
    /// `#`, `##`, `###` heading (level 1–3).
    Heading(u8, Vec<Span>),
    /// A paragraph.
    Paragraph(Vec<Span>),
    /// A bullet (`- `) or numbered (`1. `) item; `marker` is "•" or "1.".
    Item {
        /// "•" or the number with its dot.
        marker: String,
        /// The item text.
        spans: Vec<Span>,
    },
    /// A table: rows of cells (the separator row dropped; first row is the header).
    Table(Vec<Vec<Vec<Span>>>),
    /// A fenced code block.
    Code(String),
    /// A `> ` quote (shown as a note).
    Quote(Vec<Span>),
    /// `![alt](path)` on its own line.
    Image {
        /// Alternative text (also the caption).
        alt: String,
        /// The path, e.g. `img/window.png`.
        path: String,
    },
}

fn text(s: &str, bold: bool, italic: bool, code: bool) -> Span {
    Span::Text {
        text: s.to_string(),
        bold,
        italic,
        code,
    }
}

/// Splits a line into spans.
pub fn parse_inline(line: &str) -> Vec<Span> {
    let mut out = Vec::new();
    let mut plain = String::new();
    let chars: Vec<char> = line.chars().collect();
    let mut i = 0;
    let flush = |plain: &mut String, out: &mut Vec<Span>| {
        if !plain.is_empty() {
            out.push(text(plain, false, false, false));
            plain.clear();
        }
    };
    let find =
        |from: usize, pat: &[char]| -> Option<usize> { (from..chars.len()).find(|&k| chars[k..].starts_with(pat)) };
    while i < chars.len() {
        let c = chars[i];
        if c == '`'
            && let Some(end) = find(i + 1, &['`'])
        {
            flush(&mut plain, &mut out);
            out.push(text(&chars[i + 1..end].iter().collect::<String>(), false, false, true));
            i = end + 1;
            continue;
        }
        if c == '*'
            && chars.get(i + 1) == Some(&'*')
            && let Some(end) = find(i + 2, &['*', '*'])
        {
            flush(&mut plain, &mut out);
            out.push(text(&chars[i + 2..end].iter().collect::<String>(), true, false, false));
            i = end + 2;
            continue;
        }
        if c == '*'
            && chars.get(i + 1).is_some_and(|n| !n.is_whitespace())
            && let Some(end) = find(i + 1, &['*'])
        {
            flush(&mut plain, &mut out);
            out.push(text(&chars[i + 1..end].iter().collect::<String>(), false, true, false));
            i = end + 1;
            continue;
        }
        if c == '['
            && let Some(close) = find(i + 1, &[']', '('])
            && let Some(end) = find(close + 2, &[')'])
        {
            flush(&mut plain, &mut out);
            out.push(Span::Link {
                text: chars[i + 1..close].iter().collect(),
                target: chars[close + 2..end].iter().collect(),
            });
            i = end + 1;
            continue;
        }
        plain.push(c);
        i += 1;
    }
    flush(&mut plain, &mut out);
    out
}

fn table_cells(line: &str) -> Vec<String> {
    let t = line.trim().trim_start_matches('|').trim_end_matches('|');
    t.split('|').map(|c| c.trim().to_string()).collect()
}

fn is_separator_row(line: &str) -> bool {
    table_cells(line)
        .iter()
        .all(|c| !c.is_empty() && c.chars().all(|ch| ch == '-' || ch == ':'))
}

fn numbered(line: &str) -> Option<(String, &str)> {
    let digits: String = line.chars().take_while(char::is_ascii_digit).collect();
    if digits.is_empty() {
        return None;
    }
    let rest = line[digits.len()..].strip_prefix(". ")?;
    Some((format!("{digits}."), rest))
}

/// Parses a page into blocks.
pub fn parse_blocks(page: &str) -> Vec<Block> {
    let mut blocks = Vec::new();
    let mut para: Vec<&str> = Vec::new();
    let mut lines = page.lines().peekable();
    let end_para = |para: &mut Vec<&str>, blocks: &mut Vec<Block>| {
        if !para.is_empty() {
            blocks.push(Block::Paragraph(parse_inline(&para.join(" "))));
            para.clear();
        }
    };
    while let Some(line) = lines.next() {
        let t = line.trim_end();
        let trimmed = t.trim_start();
        if trimmed.starts_with("```") {
            end_para(&mut para, &mut blocks);
            let mut code = Vec::new();
            for l in lines.by_ref() {
                if l.trim_start().starts_with("```") {
                    break;
                }
                code.push(l);
            }
            blocks.push(Block::Code(code.join("\n")));
        } else if trimmed.is_empty() {
            end_para(&mut para, &mut blocks);
        } else if let Some(h) = trimmed.strip_prefix("### ") {
            end_para(&mut para, &mut blocks);
            blocks.push(Block::Heading(3, parse_inline(h)));
        } else if let Some(h) = trimmed.strip_prefix("## ") {
            end_para(&mut para, &mut blocks);
            blocks.push(Block::Heading(2, parse_inline(h)));
        } else if let Some(h) = trimmed.strip_prefix("# ") {
            end_para(&mut para, &mut blocks);
            blocks.push(Block::Heading(1, parse_inline(h)));
        } else if let Some(item) = trimmed.strip_prefix("- ").or_else(|| trimmed.strip_prefix("* ")) {
            end_para(&mut para, &mut blocks);
            blocks.push(Block::Item {
                marker: "•".to_string(),
                spans: parse_inline(item),
            });
        } else if let Some((marker, item)) = numbered(trimmed) {
            end_para(&mut para, &mut blocks);
            blocks.push(Block::Item {
                marker,
                spans: parse_inline(item),
            });
        } else if let Some(q) = trimmed.strip_prefix("> ") {
            end_para(&mut para, &mut blocks);
            blocks.push(Block::Quote(parse_inline(q)));
        } else if trimmed.starts_with('|') {
            end_para(&mut para, &mut blocks);
            let mut rows = vec![trimmed];
            while let Some(next) = lines.peek() {
                if next.trim_start().starts_with('|') {
                    rows.push(next.trim());
                    lines.next();
                } else {
                    break;
                }
            }
            let table = rows
                .into_iter()
                .filter(|r| !is_separator_row(r))
                .map(|r| table_cells(r).iter().map(|c| parse_inline(c)).collect())
                .collect();
            blocks.push(Block::Table(table));
        } else if let Some(rest) = trimmed.strip_prefix("![")
            && let Some((alt, tail)) = rest.split_once("](")
            && let Some(path) = tail.strip_suffix(')')
        {
            end_para(&mut para, &mut blocks);
            blocks.push(Block::Image {
                alt: alt.to_string(),
                path: path.to_string(),
            });
        } else {
            para.push(trimmed);
        }
    }
    end_para(&mut para, &mut blocks);
    blocks
}

fn rich(span_text: &str, bold: bool, italic: bool, code: bool, size: Option<f32>) -> RichText {
    let mut r = RichText::new(span_text);
    if let Some(s) = size {
        r = r.size(s);
    }
    if bold {
        r = r.strong();
    }
    if italic {
        r = r.italics();
    }
    if code {
        r = r.code();
    }
    r
}

fn show_spans(ui: &mut egui::Ui, spans: &[Span], size: Option<f32>, clicked: &mut Option<String>) {
    ui.horizontal_wrapped(|ui| {
        ui.spacing_mut().item_spacing.x = 0.0;
        for s in spans {
            match s {
                Span::Text {
                    text,
                    bold,
                    italic,
                    code,
                } => {
                    ui.label(rich(text, *bold || size.is_some(), *italic, *code, size));
                }
                Span::Link { text, target } => {
                    if ui
                        .link(rich(text, false, false, false, size))
                        .on_hover_text(target)
                        .clicked()
                    {
                        *clicked = Some(target.clone());
                    }
                }
            }
        }
    });
}

/// Draws `blocks`; `image` turns a picture path into a texture (or `None`
/// if the picture is missing). Returns the target of a link clicked.
pub fn show(
    ui: &mut egui::Ui,
    blocks: &[Block],
    mut image: impl FnMut(&egui::Ui, &str) -> Option<egui::TextureHandle>,
) -> Option<String> {
    let mut clicked = None;
    for (i, b) in blocks.iter().enumerate() {
        match b {
            Block::Heading(level, spans) => {
                if i > 0 {
                    ui.add_space(6.0);
                }
                let size = match level {
                    1 => 24.0,
                    2 => 19.0,
                    _ => 16.0,
                };
                show_spans(ui, spans, Some(size), &mut clicked);
            }
            Block::Paragraph(spans) => {
                show_spans(ui, spans, None, &mut clicked);
                ui.add_space(4.0);
            }
            Block::Item { marker, spans } => {
                ui.horizontal(|ui| {
                    ui.add_space(8.0);
                    ui.label(marker.as_str());
                    ui.vertical(|ui| show_spans(ui, spans, None, &mut clicked));
                });
            }
            Block::Quote(spans) => {
                egui::Frame::new()
                    .fill(ui.visuals().faint_bg_color)
                    .stroke(egui::Stroke::new(1.0, Color32::from_rgb(230, 160, 0)))
                    .inner_margin(6.0)
                    .show(ui, |ui| show_spans(ui, spans, None, &mut clicked));
            }
            Block::Code(code) => {
                egui::Frame::new()
                    .fill(ui.visuals().extreme_bg_color)
                    .inner_margin(6.0)
                    .show(ui, |ui| {
                        ui.label(RichText::new(code).monospace());
                    });
            }
            Block::Table(rows) => {
                egui::Grid::new(("help_table", i)).striped(true).show(ui, |ui| {
                    for (r, row) in rows.iter().enumerate() {
                        for cell in row {
                            let spans: Vec<Span> = if r == 0 {
                                cell.iter()
                                    .map(|s| match s {
                                        Span::Text { text, italic, code, .. } => Span::Text {
                                            text: text.clone(),
                                            bold: true,
                                            italic: *italic,
                                            code: *code,
                                        },
                                        other => other.clone(),
                                    })
                                    .collect()
                            } else {
                                cell.clone()
                            };
                            show_spans(ui, &spans, None, &mut clicked);
                        }
                        ui.end_row();
                    }
                });
                ui.add_space(4.0);
            }
            Block::Image { alt, path } => match image(ui, path) {
                Some(tex) => {
                    let size = tex.size_vec2();
                    let w = ui.available_width().min(size.x);
                    let scale = if size.x > 0.0 { w / size.x } else { 1.0 };
                    ui.add(egui::Image::new(&tex).fit_to_exact_size(size * scale));
                    ui.label(RichText::new(alt.as_str()).italics().weak());
                }
                None => {
                    ui.colored_label(Color32::RED, format!("[picture {path} is missing]"));
                }
            },
        }
    }
    clicked
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inline_spans_are_split() {
        let s = parse_inline("Press **Start**, see [arc Bug](arc-bug) and `bugsim run`.");
        assert_eq!(
            s,
            vec![
                text("Press ", false, false, false),
                text("Start", true, false, false),
                text(", see ", false, false, false),
                Span::Link {
                    text: "arc Bug".into(),
                    target: "arc-bug".into()
                },
                text(" and ", false, false, false),
                text("bugsim run", false, false, true),
                text(".", false, false, false),
            ]
        );
    }

    #[test]
    fn blocks_are_recognised() {
        let page = "# Title\n\nOne\ntwo.\n\n- a\n1. b\n\n| k | v |\n|---|---|\n| x | 1 |\n\n```\ncode\n```\n![Pic](img/a.png)\n> note";
        let b = parse_blocks(page);
        assert!(matches!(&b[0], Block::Heading(1, _)));
        assert_eq!(b[1], Block::Paragraph(vec![text("One two.", false, false, false)]));
        assert!(matches!(&b[2], Block::Item { marker, .. } if marker == "•"));
        assert!(matches!(&b[3], Block::Item { marker, .. } if marker == "1."));
        assert!(matches!(&b[4], Block::Table(rows) if rows.len() == 2));
        assert_eq!(b[5], Block::Code("code".into()));
        assert_eq!(
            b[6],
            Block::Image {
                alt: "Pic".into(),
                path: "img/a.png".into()
            }
        );
        assert!(matches!(&b[7], Block::Quote(_)));
    }
}
