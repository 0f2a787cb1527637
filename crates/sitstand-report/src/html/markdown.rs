//! Markdown → HTML for the project's own documents (docs/deviations.md in report.html), by
//! pulldown-cmark: CommonMark plus GitHub-style pipe tables and strikethrough.
//!
//! Three filters on its event stream keep the output fit for embedding in a page:
//! - headings shift so that the document's `#` becomes `<h{base}>` (capped at `<h6>`), below
//!   the page's own section heading;
//! - raw HTML in the source is shown as text, escaped, never injected into the page;
//! - links whose URL has an executable scheme (`javascript:`, `vbscript:`, `data:`) keep their
//!   text but lose the link.

use pulldown_cmark::{html, CowStr, Event, HeadingLevel, Options, Parser, Tag, TagEnd};

/// Renders `md`; `#` becomes `<h{base}>`.
pub fn to_html(md: &str, base: usize) -> String {
    let shift = |level: HeadingLevel| {
        HeadingLevel::try_from((level as usize + base.max(1) - 1).min(6))
            .unwrap_or(HeadingLevel::H6)
    };
    let mut in_unsafe_link = false;
    let events = Parser::new_ext(md, Options::ENABLE_TABLES | Options::ENABLE_STRIKETHROUGH)
        .filter_map(|event| match event {
            Event::Start(Tag::Heading {
                level,
                id,
                classes,
                attrs,
            }) => Some(Event::Start(Tag::Heading {
                level: shift(level),
                id,
                classes,
                attrs,
            })),
            Event::End(TagEnd::Heading(level)) => Some(Event::End(TagEnd::Heading(shift(level)))),
            Event::Html(raw) | Event::InlineHtml(raw) => Some(Event::Text(raw)),
            Event::Start(Tag::Link { ref dest_url, .. }) if !is_safe_url(dest_url) => {
                in_unsafe_link = true;
                None
            }
            Event::End(TagEnd::Link) if in_unsafe_link => {
                in_unsafe_link = false;
                None
            }
            other => Some(other),
        });
    let mut out = String::with_capacity(md.len() * 3 / 2);
    html::push_html(&mut out, events);
    out
}

/// Whether a link target may be followed: not a script or inline-data URL.
fn is_safe_url(url: &CowStr) -> bool {
    let scheme = url.trim_start().to_ascii_lowercase();
    !["javascript:", "vbscript:", "data:"]
        .iter()
        .any(|s| scheme.starts_with(s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headings_lists_paragraphs_and_code() {
        let md = "# Deviations\n\nIntro text\ncontinued.\n\n- first `a<b` item\n  continued\n- second **bold**\n  - nested\n\n## Next\n\n1. one\n2. two\n";
        let h = to_html(md, 3);
        assert!(h.contains("<h3>Deviations</h3>"), "{h}");
        assert!(h.contains("<p>Intro text\ncontinued.</p>"), "{h}");
        assert!(
            h.contains("<li>first <code>a&lt;b</code> item\ncontinued</li>"),
            "{h}"
        );
        assert!(
            h.contains("<li>second <strong>bold</strong>\n<ul>\n<li>nested</li>\n</ul>\n</li>"),
            "{h}"
        );
        assert!(h.contains("<h4>Next</h4>"), "{h}");
        assert!(h.contains("<ol>\n<li>one</li>\n<li>two</li>\n</ol>"), "{h}");
    }

    #[test]
    fn heading_levels_shift_and_cap_at_six() {
        assert_eq!(to_html("# a", 1), "<h1>a</h1>\n");
        assert_eq!(to_html("## a", 3), "<h4>a</h4>\n");
        assert_eq!(to_html("##### a", 3), "<h6>a</h6>\n");
        assert_eq!(to_html("# a", 0), "<h1>a</h1>\n");
    }

    #[test]
    fn inline_markup_and_escaping() {
        assert_eq!(to_html("a <b> & c", 1), "<p>a &lt;b&gt; &amp; c</p>\n");
        assert_eq!(
            to_html("*em* and _em_ but snake_case_name", 1),
            "<p><em>em</em> and <em>em</em> but snake_case_name</p>\n"
        );
        assert_eq!(
            to_html("[docs](docs/x.md)", 1),
            "<p><a href=\"docs/x.md\">docs</a></p>\n"
        );
        assert_eq!(to_html("2 * 3", 1), "<p>2 * 3</p>\n");
    }

    #[test]
    fn raw_html_is_escaped_and_script_links_are_dropped() {
        let h = to_html("<script>alert(1)</script>\n\ntext <b>x</b>\n", 1);
        assert!(!h.contains("<script>") && !h.contains("<b>"), "{h}");
        assert!(h.contains("&lt;script&gt;alert(1)&lt;/script&gt;"), "{h}");
        assert!(h.contains("text &lt;b&gt;x&lt;/b&gt;"), "{h}");
        assert_eq!(
            to_html("[x](javascript:alert(1)) and [y]( JavaScript:z)", 1),
            "<p>x and y</p>\n"
        );
        assert_eq!(
            to_html("[x](data:text/html,hi)", 1),
            "<p>x</p>\n",
            "data: URLs are not links"
        );
    }

    #[test]
    fn tables_and_fences() {
        let md = "| a | b |\n|---|--:|\n| 1 | `2` |\n\n```toml\n<x>\n```\n";
        let h = to_html(md, 2);
        assert!(
            h.contains("<thead><tr><th>a</th><th style=\"text-align: right\">b</th></tr></thead>"),
            "{h}"
        );
        assert!(
            h.contains("<tr><td>1</td><td style=\"text-align: right\"><code>2</code></td></tr>"),
            "{h}"
        );
        assert!(
            h.contains("<pre><code class=\"language-toml\">&lt;x&gt;\n</code></pre>"),
            "{h}"
        );
    }

    #[test]
    fn the_deviations_document_renders_completely() {
        let md = include_str!("../../../../docs/deviations.md");
        let h = to_html(md, 3);
        // Every `## Section` becomes an <h4>, and no Markdown syntax is left over.
        let sections = md.lines().filter(|l| l.starts_with("## ")).count();
        assert!(sections >= 5, "{sections}");
        assert_eq!(h.matches("<h4>").count(), sections, "{h}");
        for leftover in ["**", "## ", "\n- ", "`"] {
            assert!(!h.contains(leftover), "{leftover:?} left in {h}");
        }
        assert!(h.contains("<strong>Anthropometric table.</strong>"), "{h}");
        assert!(h.contains("<code>VALIDATION.md</code>"), "{h}");
    }
}
