//! DXF: $INSUNITS, contours (LWPOLYLINE with bulges sampled, CIRCLE) matched per layer by
//! centroid with their largest distance, and TEXT values per layer.

use super::polyline::{PointContour, bulge_points, compare_sets};
use super::{Diff, DiffError, read};
use dxf::entities::EntityType;
use std::path::Path;

struct ParsedDxf {
    insunits: String,
    contours: Vec<PointContour>,
    texts: Vec<String>,
}

fn parse(path: &Path) -> Result<ParsedDxf, DiffError> {
    let bytes = read(path)?;
    let drawing = dxf::Drawing::load(&mut std::io::Cursor::new(bytes))
        .map_err(|e| DiffError::Parse(path.to_path_buf(), "DXF", e.to_string()))?;
    let mut contours = Vec::new();
    let mut texts = Vec::new();
    for e in drawing.entities() {
        let layer = &e.common.layer;
        match &e.specific {
            EntityType::LwPolyline(p) => {
                let v = &p.vertices;
                let mut points = Vec::new();
                let n = v.len();
                for i in 0..n {
                    let closing = i + 1 == n;
                    if closing && !p.is_closed() {
                        points.push([v[i].x, v[i].y]);
                        break;
                    }
                    let next = &v[(i + 1) % n];
                    points.extend(bulge_points([v[i].x, v[i].y], [next.x, next.y], v[i].bulge));
                }
                let kind = if p.is_closed() {
                    "closed lwpolyline"
                } else {
                    "OPEN lwpolyline"
                };
                contours.push(PointContour {
                    label: format!("{layer} {kind}"),
                    points,
                });
            }
            EntityType::Circle(c) => {
                let points = (0..360)
                    .map(|i| {
                        let t = (i as f64).to_radians();
                        [
                            c.center.x + c.radius * t.cos(),
                            c.center.y + c.radius * t.sin(),
                        ]
                    })
                    .collect();
                contours.push(PointContour {
                    label: format!("{layer} circle"),
                    points,
                });
            }
            EntityType::Line(l) => contours.push(PointContour {
                label: format!("{layer} line"),
                points: vec![[l.p1.x, l.p1.y], [l.p2.x, l.p2.y]],
            }),
            EntityType::Text(t) => texts.push(format!("{layer}: {}", t.value)),
            EntityType::MText(t) => texts.push(format!("{layer}: {}", t.text)),
            other => texts.push(
                format!("{layer}: entity {other:?}")
                    .chars()
                    .take(80)
                    .collect(),
            ),
        }
    }
    texts.sort();
    Ok(ParsedDxf {
        insunits: format!("{:?}", drawing.header.default_drawing_units),
        contours,
        texts,
    })
}

pub fn compare(a: &Path, b: &Path, tol: f64) -> Result<Diff, DiffError> {
    let (pa, pb) = (parse(a)?, parse(b)?);
    let mut diff = Diff::default();
    if pa.insunits != pb.insunits {
        diff.note(format!("$INSUNITS: {} vs {}", pa.insunits, pb.insunits));
    }
    if pa.contours.len() != pb.contours.len() {
        diff.note(format!(
            "{} vs {} contours",
            pa.contours.len(),
            pb.contours.len()
        ));
    }
    compare_sets(&pa.contours, &pb.contours, tol, &mut diff);
    if pa.texts != pb.texts {
        diff.note(format!("texts differ: {:?} vs {:?}", pa.texts, pb.texts));
    }
    Ok(diff)
}
