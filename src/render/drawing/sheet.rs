//! The page of the drawing: the A3 template (`templates/sheet.svg`, with its frame, styles,
//! arrow markers and title block) with its `{{…}}` fields filled in and the panels' markup put
//! in its `{{CONTENT}}` place.
//!
//! Takes the title block's texts and the panels as markup; gives the whole document. Layout:
//! `page` (the fields this drawing fills), then `fill` and `escape`.

/// The sheet template: frame, styles, arrow markers and title block with `{{…}}` fields.
const TEMPLATE: &str = include_str!("../../../templates/sheet.svg");

/// The document: the template's title block for the design `name` at `scale` with its
/// validation `status`, and `content` (markup) on the sheet.
pub(super) fn page(name: &str, scale: &str, status: &str, content: &str) -> String {
    let subtitle = "noncircular pulley for motion decoupling, profile and check";
    page_of(name, subtitle, scale, status, content)
}

/// `page` with the title block's `subtitle`.
pub(super) fn page_of(
    name: &str,
    subtitle: &str,
    scale: &str,
    status: &str,
    content: &str,
) -> String {
    fill(
        TEMPLATE,
        &[
            ("TITLE", &format!("{name}: noncircular pulley")),
            ("NAME", name),
            ("SUBTITLE", subtitle),
            ("SCALE", scale),
            ("STATUS", status),
            ("VERSION", env!("CARGO_PKG_VERSION")),
        ],
        content,
    )
}

/// Replaces the `{{KEY}}` fields (values XML-escaped) and `{{CONTENT}}` (markup).
fn fill(template: &str, fields: &[(&str, &str)], content: &str) -> String {
    let mut out = template.to_string();
    for (key, value) in fields {
        out = out.replace(&format!("{{{{{key}}}}}"), &escape(value));
    }
    out.replace("{{CONTENT}}", content)
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_are_escaped_and_content_is_not() {
        let out = fill("<t>{{A}}</t>{{CONTENT}}", &[("A", "a<b & \"c\"")], "<g/>");
        assert_eq!(out, "<t>a&lt;b &amp; &quot;c&quot;</t><g/>");
    }
}
