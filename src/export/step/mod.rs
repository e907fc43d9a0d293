//! STEP (ISO 10303-21, AP214 "automotive design") of a part's solid, for CAD assemblies.
//!
//! Takes the solid's boundary (`crate::solid::brep::Brep`: a closed shell in mm, in the print
//! placement) and the design's name; gives one MANIFOLD_SOLID_BREP in an
//! ADVANCED_BREP_SHAPE_REPRESENTATION, in millimetres, under one PRODUCT named after the
//! design. A serialiser only: the faces are the B-rep's. Its surfaces are written as PLANE,
//! CYLINDRICAL_SURFACE (the hub's arcs, the bore, the set-screw hole) and
//! B_SPLINE_SURFACE_WITH_KNOTS of degree 3 × 1 (the profile layers' walls and flanks, ruled
//! between two rows of control points); curves as LINE, CIRCLE, B_SPLINE_CURVE_WITH_KNOTS of
//! degree 3 (the profile contours at each height, their control points shared with the surfaces
//! they bound) and of degree 1 (the set-screw hole's intersection polylines). The header's
//! description states the largest deviation of the B-splines from the part's contours.
//! Coordinates are written with 9 decimals (1e-9 mm), directions with 12.
//!
//! Written here rather than through truck-stepio: that crate writes shapes built with
//! truck-modeling (not those made by its set operations) and brings ~120k lines of
//! dependencies, while these faces need only the entities below.
//!
//! The bytes depend on the B-rep and the name alone: the header's time stamp is fixed at
//! 1970-01-01T00:00:00, entities are numbered in the order written (context, vertices, then per
//! face its edges as first used, its loops and its surface, a row's points where first used;
//! the shell, the solid).

use crate::geom::format::write_fixed;
use crate::solid::brep::{Brep, Curve, Shell, SplineRow, Surface};
use crate::solid::mesh::Point3;
use nalgebra::Vector3;
use std::collections::HashMap;
use std::fmt::Write as _;
use std::io::{self, Write};

/// Decimals of coordinates and lengths (mm): 1e-9 mm, far below the file's 1e-7 mm
/// uncertainty, so rounding keeps every vertex on its faces' planes.
const POINT_DECIMALS: usize = 9;

/// Decimals of unit directions: a line 100 mm long moves by < 1e-10 mm.
const DIRECTION_DECIMALS: usize = 12;

/// The fixed header time stamp.
pub const TIME_STAMP: &str = "1970-01-01T00:00:00";

/// Writes the solid `brep` as a STEP file whose product is called `name` to `w`. Fails
/// (invalid data) when a face has no direction (a degenerate face).
pub fn write(brep: &Brep, name: &str, mut w: impl Write) -> io::Result<()> {
    let invalid = |e: String| io::Error::new(io::ErrorKind::InvalidData, e);
    let degenerate = brep.shell.faces.iter().any(|f| match &f.surface {
        Surface::Plane { normal, .. } => !normal.iter().all(|c| c.is_finite()),
        Surface::Cylinder { radius, .. } => !(radius.is_finite() && *radius > 0.0),
        Surface::Ruled { rows } => rows.iter().any(|&r| {
            !brep.shell.rows[r]
                .points
                .iter()
                .all(|p| p.coords.iter().all(|c| c.is_finite()))
        }),
    });
    if degenerate {
        return Err(invalid(
            "a face of the solid is degenerate (no normal)".into(),
        ));
    }
    w.write_all(text(&brep.shell, name, brep.deviation).as_bytes())?;
    w.flush()
}

/// The whole STEP file of `shell`.
pub fn text(shell: &Shell, name: &str, deviation: f64) -> String {
    let name = escape(name);
    let mut out = Entities::default();
    out.s.push_str("ISO-10303-21;\nHEADER;\n");
    let fit = real(deviation, POINT_DECIMALS);
    let _ = writeln!(
        out.s,
        "FILE_DESCRIPTION(('pulleygen part: one closed solid, mm','profile curves: cubic B-splines within {fit} mm of the contours'),'2;1');\n\
         FILE_NAME('{name}.step','{TIME_STAMP}',(''),(''),'pulleygen','pulleygen','');\n\
         FILE_SCHEMA(('AUTOMOTIVE_DESIGN {{ 1 0 10303 214 1 1 1 1 }}'));\nENDSEC;\nDATA;"
    );
    let context = out.context();
    let solid = out.solid(shell, &name);
    let origin = out.placement(Point3::origin(), Vector3::z(), Vector3::x());
    let shape = out.add(format!(
        "ADVANCED_BREP_SHAPE_REPRESENTATION('{name}',(#{origin},#{solid}),#{context})"
    ));
    out.product(&name, shape);
    out.s.push_str("ENDSEC;\nEND-ISO-10303-21;\n");
    out.s
}

/// The DATA section being written: its text, the next entity number and the points of the
/// rows written so far.
#[derive(Default)]
struct Entities {
    s: String,
    count: usize,
    rows: HashMap<usize, Vec<usize>>,
}

impl Entities {
    /// Appends `#n=body;` and returns n.
    fn add(&mut self, body: String) -> usize {
        self.count += 1;
        let _ = writeln!(self.s, "#{}={body};", self.count);
        self.count
    }

    fn point(&mut self, p: Point3) -> usize {
        self.add(format!(
            "CARTESIAN_POINT('',({},{},{}))",
            real(p.x, POINT_DECIMALS),
            real(p.y, POINT_DECIMALS),
            real(p.z, POINT_DECIMALS)
        ))
    }

    fn direction(&mut self, v: Vector3<f64>) -> usize {
        self.add(format!(
            "DIRECTION('',({},{},{}))",
            real(v.x, DIRECTION_DECIMALS),
            real(v.y, DIRECTION_DECIMALS),
            real(v.z, DIRECTION_DECIMALS)
        ))
    }

    fn placement(&mut self, at: Point3, axis: Vector3<f64>, reference: Vector3<f64>) -> usize {
        let (p, z, x) = (
            self.point(at),
            self.direction(axis),
            self.direction(reference),
        );
        self.add(format!("AXIS2_PLACEMENT_3D('',#{p},#{z},#{x})"))
    }

    /// The geometric context in millimetres, radians and steradians, 1e-7 mm uncertainty.
    fn context(&mut self) -> usize {
        let mm = self.add("(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MILLI.,.METRE.))".into());
        let rad = self.add("(NAMED_UNIT(*) PLANE_ANGLE_UNIT() SI_UNIT($,.RADIAN.))".into());
        let sr = self.add("(NAMED_UNIT(*) SI_UNIT($,.STERADIAN.) SOLID_ANGLE_UNIT())".into());
        let unc = self.add(format!(
            "UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(1.E-07),#{mm},'distance_accuracy_value','confusion accuracy')"
        ));
        self.add(format!(
            "(GEOMETRIC_REPRESENTATION_CONTEXT(3) GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT((#{unc})) \
             GLOBAL_UNIT_ASSIGNED_CONTEXT((#{mm},#{rad},#{sr})) REPRESENTATION_CONTEXT('3D','pulleygen'))"
        ))
    }

    /// The product structure AP214 readers look for, pointing at `shape`.
    fn product(&mut self, name: &str, shape: usize) {
        let app = self.add(
            "APPLICATION_CONTEXT('core data for automotive mechanical design processes')".into(),
        );
        self.add(format!(
            "APPLICATION_PROTOCOL_DEFINITION('international standard','automotive_design',2000,#{app})"
        ));
        let pc = self.add(format!("PRODUCT_CONTEXT('',#{app},'mechanical')"));
        let product = self.add(format!("PRODUCT('{name}','{name}','',(#{pc}))"));
        self.add(format!(
            "PRODUCT_RELATED_PRODUCT_CATEGORY('part',$,(#{product}))"
        ));
        let formation = self.add(format!("PRODUCT_DEFINITION_FORMATION('','',#{product})"));
        let pdc = self.add(format!(
            "PRODUCT_DEFINITION_CONTEXT('part definition',#{app},'design')"
        ));
        let pd = self.add(format!(
            "PRODUCT_DEFINITION('design','',#{formation},#{pdc})"
        ));
        let pds = self.add(format!("PRODUCT_DEFINITION_SHAPE('','',#{pd})"));
        self.add(format!("SHAPE_DEFINITION_REPRESENTATION(#{pds},#{shape})"));
    }

    /// Vertices, edges, faces, the closed shell and the solid; returns the solid.
    fn solid(&mut self, shell: &Shell, name: &str) -> usize {
        let mut vertex_ids: HashMap<u32, (usize, usize)> = HashMap::new();
        for face in &shell.faces {
            for &(e, _) in face.loops.iter().flatten() {
                let edge = &shell.edges[e];
                for v in [edge.start, edge.end] {
                    if let std::collections::hash_map::Entry::Vacant(slot) = vertex_ids.entry(v) {
                        let p = self.point(shell.vertices[v as usize]);
                        let id = self.add(format!("VERTEX_POINT('',#{p})"));
                        slot.insert((p, id));
                    }
                }
            }
        }
        let mut edges: HashMap<usize, usize> = HashMap::new();
        let mut faces = Vec::with_capacity(shell.faces.len());
        for face in &shell.faces {
            let mut bounds = Vec::with_capacity(face.loops.len());
            for (k, ring) in face.loops.iter().enumerate() {
                let mut oriented = Vec::with_capacity(ring.len());
                for &(e, forward) in ring {
                    let id = match edges.get(&e) {
                        Some(&id) => id,
                        None => {
                            let id = self.edge(shell, &vertex_ids, e);
                            edges.insert(e, id);
                            id
                        }
                    };
                    let sense = if forward { ".T." } else { ".F." };
                    oriented.push(self.add(format!("ORIENTED_EDGE('',*,*,#{id},{sense})")));
                }
                let lp = self.add(format!("EDGE_LOOP('',({}))", refs(&oriented)));
                let kind = if k == 0 {
                    "FACE_OUTER_BOUND"
                } else {
                    "FACE_BOUND"
                };
                bounds.push(self.add(format!("{kind}('',#{lp},.T.)")));
            }
            let surface = self.surface(shell, &face.surface);
            let sense = if face.sense { ".T." } else { ".F." };
            faces.push(self.add(format!(
                "ADVANCED_FACE('',({}),#{surface},{sense})",
                refs(&bounds)
            )));
        }
        let shell = self.add(format!("CLOSED_SHELL('',({}))", refs(&faces)));
        self.add(format!("MANIFOLD_SOLID_BREP('{name}',#{shell})"))
    }

    /// The CARTESIAN_POINTs of row `r`, written on first use.
    fn row_points(&mut self, shell: &Shell, r: usize) -> Vec<usize> {
        if let Some(ids) = self.rows.get(&r) {
            return ids.clone();
        }
        let ids: Vec<usize> = shell.rows[r]
            .points
            .iter()
            .map(|&p| self.point(p))
            .collect();
        self.rows.insert(r, ids.clone());
        ids
    }

    fn surface(&mut self, shell: &Shell, surface: &Surface) -> usize {
        match surface {
            Surface::Ruled { rows } => {
                let a = self.row_points(shell, rows[0]);
                let b = self.row_points(shell, rows[1]);
                let grid: Vec<String> = a
                    .iter()
                    .zip(&b)
                    .map(|(p, q)| format!("(#{p},#{q})"))
                    .collect();
                let (mults, knots) = knot_lists(&shell.rows[rows[0]]);
                self.add(format!(
                    "B_SPLINE_SURFACE_WITH_KNOTS('',3,1,({}),.UNSPECIFIED.,.F.,.F.,.F.,({mults}),(2,2),({knots}),(0.,1.),.UNSPECIFIED.)",
                    grid.join(",")
                ))
            }
            Surface::Plane {
                origin,
                normal,
                reference,
            } => {
                let axis = self.placement(*origin, *normal, *reference);
                self.add(format!("PLANE('',#{axis})"))
            }
            Surface::Cylinder {
                origin,
                axis,
                reference,
                radius,
            } => {
                let at = self.placement(*origin, *axis, *reference);
                self.add(format!(
                    "CYLINDRICAL_SURFACE('',#{at},{})",
                    real(*radius, POINT_DECIMALS)
                ))
            }
        }
    }

    /// Edge `e` of `shell` (`ids`: each vertex's point and VERTEX_POINT).
    fn edge(&mut self, shell: &Shell, ids: &HashMap<u32, (usize, usize)>, e: usize) -> usize {
        let edge = &shell.edges[e];
        let (a, b) = (
            shell.vertices[edge.start as usize],
            shell.vertices[edge.end as usize],
        );
        let curve = match &edge.curve {
            Curve::Spline(r) => {
                let ps = self.row_points(shell, *r);
                let (mults, knots) = knot_lists(&shell.rows[*r]);
                self.add(format!(
                    "B_SPLINE_CURVE_WITH_KNOTS('',3,({}),.UNSPECIFIED.,.F.,.F.,({mults}),({knots}),.UNSPECIFIED.)",
                    refs(&ps)
                ))
            }
            Curve::Line => {
                let d = b - a;
                let p = ids[&edge.start].0;
                let dir = self.direction(d / d.norm());
                let vector = self.add(format!(
                    "VECTOR('',#{dir},{})",
                    real(d.norm(), POINT_DECIMALS)
                ));
                self.add(format!("LINE('',#{p},#{vector})"))
            }
            Curve::Circle {
                centre,
                axis,
                radius,
            } => {
                let at = self.placement(*centre, *axis, perpendicular(*axis));
                self.add(format!(
                    "CIRCLE('',#{at},{})",
                    real(*radius, POINT_DECIMALS)
                ))
            }
            Curve::Polyline(points) => {
                let ps: Vec<usize> = points.iter().map(|&p| self.point(p)).collect();
                let n = ps.len();
                let mults: Vec<String> = (0..n)
                    .map(|k| if k == 0 || k + 1 == n { "2" } else { "1" }.to_string())
                    .collect();
                // Knots at the cumulative chord lengths: the parameter runs with arc length.
                let mut length = 0.0;
                let knots: Vec<String> = (0..n)
                    .map(|k| {
                        if k > 0 {
                            length += (points[k] - points[k - 1]).norm();
                        }
                        real(length, POINT_DECIMALS)
                    })
                    .collect();
                self.add(format!(
                    "B_SPLINE_CURVE_WITH_KNOTS('',1,({}),.POLYLINE_FORM.,.F.,.F.,({}),({}),.UNSPECIFIED.)",
                    refs(&ps),
                    mults.join(","),
                    knots.join(",")
                ))
            }
        };
        self.add(format!(
            "EDGE_CURVE('',#{},#{},#{curve},.T.)",
            ids[&edge.start].1, ids[&edge.end].1
        ))
    }
}

/// A row's multiplicities and knots as STEP lists (`4,1,…,4` and the knot values).
fn knot_lists(row: &SplineRow) -> (String, String) {
    let mults: Vec<String> = row.knots.iter().map(|k| k.1.to_string()).collect();
    let knots: Vec<String> = row
        .knots
        .iter()
        .map(|k| real(k.0, POINT_DECIMALS))
        .collect();
    (mults.join(","), knots.join(","))
}

/// A unit direction normal to `axis` (the world axis least along it, crossed with it).
fn perpendicular(axis: Vector3<f64>) -> Vector3<f64> {
    let a = axis.map(f64::abs);
    let world = if a.x <= a.y && a.x <= a.z {
        Vector3::x()
    } else if a.y <= a.z {
        Vector3::y()
    } else {
        Vector3::z()
    };
    let p = axis.cross(&world);
    p / p.norm()
}

/// `#a,#b,…`
fn refs(ids: &[usize]) -> String {
    let mut s = String::with_capacity(8 * ids.len());
    for (k, id) in ids.iter().enumerate() {
        if k > 0 {
            s.push(',');
        }
        let _ = write!(s, "#{id}");
    }
    s
}

/// A STEP real with up to `decimals` decimals, trailing zeros dropped but not the point
/// ("2.", "-1.25"), −0 as 0.
fn real(v: f64, decimals: usize) -> String {
    let mut s = String::new();
    write_fixed(&mut s, v, decimals);
    let kept = s.trim_end_matches('0').len();
    s.truncate(kept);
    s
}

/// A STEP string's content: apostrophes doubled, non-ASCII and backslashes replaced.
fn escape(name: &str) -> String {
    name.chars()
        .map(|c| match c {
            '\'' => "''".to_string(),
            ' '..='~' if c != '\\' => c.to_string(),
            _ => "_".to_string(),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_have_a_decimal_point_and_no_negative_zero() {
        assert_eq!(real(0.0, 9), "0.");
        assert_eq!(real(-0.0, 9), "0.");
        assert_eq!(real(-1e-12, 9), "0.");
        assert_eq!(real(2.0, 9), "2.");
        assert_eq!(real(-1.25, 9), "-1.25");
        assert_eq!(real(1.0 / 3.0, 9), "0.333333333");
    }

    #[test]
    fn names_are_escaped() {
        assert_eq!(escape("it's"), "it''s");
        assert_eq!(escape("a\\b\u{e9}"), "a_b_");
    }
}
