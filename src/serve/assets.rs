//! The page and its script and style sheet, compiled into the binary (no CDN, no fonts: the
//! page works offline).

/// The page.
pub const INDEX_HTML: &str = include_str!("web/index.html");
/// The page's script (hand-written, no framework).
pub const APP_JS: &str = include_str!("web/app.js");
/// The YAML field binding the script uses (one table of numeric keys).
pub const FIELDS_JS: &str = include_str!("web/fields.js");
/// The drawings (profile view, error curves).
pub const DRAW_JS: &str = include_str!("web/draw.js");
/// The page's style sheet.
pub const STYLE_CSS: &str = include_str!("web/style.css");
