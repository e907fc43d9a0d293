//! SVG: the geometry of every path, polyline, polygon, line and circle in document order
//! (path vertices and curve end/control points), and the text content.

use super::{Diff, DiffError, read};
use crate::geom::eps;
use std::path::Path;
use svg::node::element::path::{Command, Data, Position};
use svg::parser::Event;

struct ParsedSvg {
    shapes: Vec<(String, Vec<[f64; 2]>)>,
    texts: Vec<String>,
}

fn attr(attrs: &svg::node::Attributes, key: &str) -> Option<String> {
    attrs.get(key).map(|v| v.to_string())
}

fn num(attrs: &svg::node::Attributes, key: &str) -> f64 {
    attr(attrs, key)
        .and_then(|v| v.trim_end_matches("mm").parse().ok())
        .unwrap_or(0.0)
}

/// Points of path data: end points of every command, control points of curves.
fn path_points(d: &str) -> Result<Vec<[f64; 2]>, String> {
    let data = Data::parse(d).map_err(|e| e.to_string())?;
    let mut pts = Vec::new();
    let (mut cur, mut start) = ([0.0f64, 0.0], [0.0f64, 0.0]);
    for cmd in data.iter() {
        let (pos, params, stride, xy): (&Position, &[f32], usize, &[usize]) = match cmd {
            Command::Move(p, a) => (p, a, 2, &[0]),
            Command::Line(p, a) | Command::SmoothQuadraticCurve(p, a) => (p, a, 2, &[0]),
            Command::HorizontalLine(p, a) => (p, a, 1, &[]),
            Command::VerticalLine(p, a) => (p, a, 1, &[]),
            Command::CubicCurve(p, a) => (p, a, 6, &[0, 2, 4]),
            Command::SmoothCubicCurve(p, a) | Command::QuadraticCurve(p, a) => (p, a, 4, &[0, 2]),
            Command::EllipticalArc(p, a) => (p, a, 7, &[5]),
            Command::Close => {
                cur = start;
                continue;
            }
        };
        let rel = matches!(pos, Position::Relative);
        for (k, chunk) in params.chunks(stride).enumerate() {
            if chunk.len() < stride {
                return Err("incomplete path command".into());
            }
            let base = cur;
            let at = |i: usize| {
                let (x, y) = (chunk[i] as f64, chunk[i + 1] as f64);
                if rel {
                    [base[0] + x, base[1] + y]
                } else {
                    [x, y]
                }
            };
            match cmd {
                Command::HorizontalLine(..) => {
                    cur = [
                        if rel {
                            base[0] + chunk[0] as f64
                        } else {
                            chunk[0] as f64
                        },
                        base[1],
                    ];
                }
                Command::VerticalLine(..) => {
                    cur = [
                        base[0],
                        if rel {
                            base[1] + chunk[0] as f64
                        } else {
                            chunk[0] as f64
                        },
                    ];
                }
                _ => {
                    for &i in &xy[..xy.len() - 1] {
                        pts.push(at(i));
                    }
                    cur = at(xy[xy.len() - 1]);
                }
            }
            pts.push(cur);
            if k == 0 && matches!(cmd, Command::Move(..)) {
                start = cur;
            }
        }
    }
    Ok(pts)
}

fn points_attr(s: &str) -> Vec<[f64; 2]> {
    let nums: Vec<f64> = s
        .split(|c: char| c == ',' || c.is_whitespace())
        .filter_map(|t| t.parse().ok())
        .collect();
    nums.chunks_exact(2).map(|c| [c[0], c[1]]).collect()
}

fn parse(path: &Path) -> Result<ParsedSvg, DiffError> {
    let bytes = read(path)?;
    let text = String::from_utf8(bytes)
        .map_err(|e| DiffError::Parse(path.to_path_buf(), "SVG", e.to_string()))?;
    let err = |m: String| DiffError::Parse(path.to_path_buf(), "SVG", m);
    let mut parsed = ParsedSvg {
        shapes: Vec::new(),
        texts: Vec::new(),
    };
    for event in svg::read(&text).map_err(|e| err(e.to_string()))? {
        match event {
            Event::Error(e) => return Err(err(e.to_string())),
            Event::Text(t) if !t.trim().is_empty() => parsed.texts.push(t.trim().to_string()),
            Event::Tag(name, _, attrs) => {
                let pts = match name {
                    "path" => path_points(&attr(&attrs, "d").unwrap_or_default()).map_err(err)?,
                    "polyline" | "polygon" => {
                        points_attr(&attr(&attrs, "points").unwrap_or_default())
                    }
                    "line" => vec![
                        [num(&attrs, "x1"), num(&attrs, "y1")],
                        [num(&attrs, "x2"), num(&attrs, "y2")],
                    ],
                    "circle" => vec![
                        [num(&attrs, "cx"), num(&attrs, "cy")],
                        [num(&attrs, "r"), 0.0],
                    ],
                    "rect" => vec![
                        [num(&attrs, "x"), num(&attrs, "y")],
                        [num(&attrs, "width"), num(&attrs, "height")],
                    ],
                    _ => continue,
                };
                parsed.shapes.push((name.to_string(), pts));
            }
            _ => {}
        }
    }
    Ok(parsed)
}

pub fn compare(a: &Path, b: &Path, tol: f64) -> Result<Diff, DiffError> {
    let (pa, pb) = (parse(a)?, parse(b)?);
    let mut diff = Diff::default();
    if pa.shapes.len() != pb.shapes.len() {
        diff.note(format!("{} vs {} shapes", pa.shapes.len(), pb.shapes.len()));
    }
    for (i, ((ta, xa), (tb, xb))) in pa.shapes.iter().zip(&pb.shapes).enumerate() {
        if ta != tb || xa.len() != xb.len() {
            diff.note(format!(
                "shape {i}: {ta} with {} points vs {tb} with {}",
                xa.len(),
                xb.len()
            ));
            continue;
        }
        let d = xa
            .iter()
            .zip(xb)
            .map(|(p, q)| (p[0] - q[0]).hypot(p[1] - q[1]))
            .fold(0.0, f64::max);
        diff.distance(d);
        if super::beyond(d, tol) {
            diff.note(format!("shape {i} ({ta}): points differ by up to {d:.6}"));
        }
    }
    let changed: Vec<String> = pa
        .texts
        .iter()
        .zip(&pb.texts)
        .filter(|(x, y)| !same_text(x, y, tol))
        .map(|(x, y)| format!("{x:?} vs {y:?}"))
        .take(10)
        .collect();
    if pa.texts.len() != pb.texts.len() || !changed.is_empty() {
        diff.note(format!(
            "texts differ ({} vs {}): {}",
            pa.texts.len(),
            pb.texts.len(),
            changed.join("; ")
        ));
    }
    Ok(diff)
}

/// Texts agree when their words do, numbers (with a unit or punctuation around them) within
/// `tol`, so that printed figures may differ in their last rounded digit across platforms.
fn same_text(a: &str, b: &str, tol: f64) -> bool {
    let number = |w: &str| {
        let core =
            w.trim_matches(|c: char| !(c.is_ascii_digit() || c == '-' || c == '+' || c == '.'));
        core.parse::<f64>().ok()
    };
    let (wa, wb): (Vec<&str>, Vec<&str>) = (
        a.split_whitespace().collect(),
        b.split_whitespace().collect(),
    );
    wa.len() == wb.len()
        && wa
            .iter()
            .zip(&wb)
            .all(|(x, y)| match (number(x), number(y)) {
                (Some(u), Some(v)) => (u - v).abs() <= tol.max(eps::ZERO_LENGTH),
                _ => x == y,
            })
}

#[cfg(test)]
mod text_tests {
    #[test]
    fn texts_compare_numbers_with_tolerance() {
        assert!(super::same_text("≤ 8.5e-11 mm", "≤ 8.4e-11 mm", 1e-3));
        assert!(super::same_text("e = 0.1135 mm", "e = 0.1136 mm", 1e-3));
        assert!(!super::same_text("e = 0.1135 mm", "e = 0.2135 mm", 1e-3));
        assert!(!super::same_text("arc AB", "arc BC", 1e-3));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn path_points_absolute_relative_and_close() {
        let p = path_points("M 1 2 L 3 4 l 1 1 H 10 v 2 Z").expect("parses");
        assert_eq!(
            p,
            vec![[1.0, 2.0], [3.0, 4.0], [4.0, 5.0], [10.0, 5.0], [10.0, 7.0]]
        );
    }
}
