//! STEP (ISO 10303-21, AP214 "automotive design") of a part's solid, for CAD assemblies.
//!
//! Takes a `part::Mesh` (the solid the STL writes: closed, outward counter-clockwise
//! triangles, in mm, in the print placement) and the design's name; gives one
//! MANIFOLD_SOLID_BREP in an ADVANCED_BREP_SHAPE_REPRESENTATION, in millimetres, under one
//! PRODUCT named after the design.
//!
//! What is exact and what is faceted: every face is a PLANE bounded by straight edges (LINE),
//! the mesh's coplanar triangles merged into one polygon face (`brep`). So the faces that are
//! planar in the part are exact and whole: each cap and step ring between two layers (one face
//! with its inner loop), each straight piece of an extruded wall, the flat of a D-bore, the
//! set-screw window's planar sides. The curved surfaces are faceted within the chord tolerance,
//! as in the STL: the walls along the profile's arcs and curves (one planar quad per chord),
//! the groove flanks (the hull zip's planar triangles), the round bore and the set-screw hole
//! (inscribed prisms). The solid is the STL's solid, vertex for vertex, so their volumes agree
//! to rounding. Coordinates are written with 9 decimals (1e-9 mm), directions with 12.
//!
//! Written here rather than through truck-stepio: that crate writes shapes built with
//! truck-modeling (not those made by its set operations) and brings ~120k lines of
//! dependencies, while planar faces with straight edges need only the entities below.
//!
//! The bytes depend on the mesh and the name alone: the header's time stamp is fixed at
//! 1970-01-01T00:00:00, entities are numbered in the order written (context, points and
//! vertices, edges, faces, shell, solid), edges in the order the faces first use them.

mod brep;

pub use brep::{Brep, Face, PLANE_TOLERANCE, newell};

use crate::geom::format::write_fixed;
use crate::part::Mesh;
use crate::part::mesh::Point3;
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

/// Writes `mesh` as a STEP file whose product is called `name` to `w`.
/// Fails (invalid data) when a face has no direction (a degenerate face).
pub fn write(mesh: &Mesh, name: &str, mut w: impl Write) -> io::Result<()> {
    let brep = Brep::of(mesh);
    if brep
        .faces
        .iter()
        .any(|f| !f.normal.iter().all(|c| c.is_finite()))
    {
        return Err(io::Error::new(
            io::ErrorKind::InvalidData,
            "a face of the solid is degenerate (no normal)",
        ));
    }
    w.write_all(text(&brep, name).as_bytes())?;
    w.flush()
}

/// The whole STEP file of `brep`.
pub fn text(brep: &Brep, name: &str) -> String {
    let name = escape(name);
    let mut out = Entities::default();
    out.s.push_str("ISO-10303-21;\nHEADER;\n");
    let _ = writeln!(
        out.s,
        "FILE_DESCRIPTION(('pulleygen part: one closed solid, mm'),'2;1');\n\
         FILE_NAME('{name}.step','{TIME_STAMP}',(''),(''),'pulleygen','pulleygen','');\n\
         FILE_SCHEMA(('AUTOMOTIVE_DESIGN {{ 1 0 10303 214 1 1 1 1 }}'));\nENDSEC;\nDATA;"
    );
    let context = out.context();
    let solid = out.solid(brep, &name);
    let origin = out.placement(Point3::origin(), Vector3::z(), Vector3::x());
    let shape = out.add(format!(
        "ADVANCED_BREP_SHAPE_REPRESENTATION('{name}',(#{origin},#{solid}),#{context})"
    ));
    out.product(&name, shape);
    out.s.push_str("ENDSEC;\nEND-ISO-10303-21;\n");
    out.s
}

/// The DATA section being written: its text and the next entity number.
#[derive(Default)]
struct Entities {
    s: String,
    count: usize,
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
    fn solid(&mut self, brep: &Brep, name: &str) -> usize {
        let mut vertex_ids: HashMap<u32, (usize, usize)> = HashMap::new();
        for face in &brep.faces {
            for ring in &face.loops {
                for &v in ring {
                    if let std::collections::hash_map::Entry::Vacant(slot) = vertex_ids.entry(v) {
                        let p = self.point(brep.vertices[v as usize]);
                        let id = self.add(format!("VERTEX_POINT('',#{p})"));
                        slot.insert((p, id));
                    }
                }
            }
        }
        let mut edges: HashMap<(u32, u32), usize> = HashMap::new();
        let mut faces = Vec::with_capacity(brep.faces.len());
        for face in &brep.faces {
            let mut bounds = Vec::with_capacity(face.loops.len());
            for (k, ring) in face.loops.iter().enumerate() {
                let mut oriented = Vec::with_capacity(ring.len());
                for i in 0..ring.len() {
                    let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
                    let forward = a < b;
                    let key = if forward { (a, b) } else { (b, a) };
                    let edge = match edges.get(&key) {
                        Some(&e) => e,
                        None => {
                            let e = self.edge(brep, &vertex_ids, key);
                            edges.insert(key, e);
                            e
                        }
                    };
                    let sense = if forward { ".T." } else { ".F." };
                    oriented.push(self.add(format!("ORIENTED_EDGE('',*,*,#{edge},{sense})")));
                }
                let lp = self.add(format!("EDGE_LOOP('',({}))", refs(&oriented)));
                let kind = if k == 0 {
                    "FACE_OUTER_BOUND"
                } else {
                    "FACE_BOUND"
                };
                bounds.push(self.add(format!("{kind}('',#{lp},.T.)")));
            }
            let at = brep.vertices[face.loops[0][0] as usize];
            let first = brep.vertices[face.loops[0][1] as usize] - at;
            let x = first - face.normal * first.dot(&face.normal);
            let axis = self.placement(at, face.normal, x / x.norm());
            let plane = self.add(format!("PLANE('',#{axis})"));
            faces.push(self.add(format!(
                "ADVANCED_FACE('',({}),#{plane},.T.)",
                refs(&bounds)
            )));
        }
        let shell = self.add(format!("CLOSED_SHELL('',({}))", refs(&faces)));
        self.add(format!("MANIFOLD_SOLID_BREP('{name}',#{shell})"))
    }

    /// The straight edge from vertex `a` to vertex `b` (`ids`: each vertex's point and
    /// VERTEX_POINT).
    fn edge(
        &mut self,
        brep: &Brep,
        ids: &HashMap<u32, (usize, usize)>,
        (a, b): (u32, u32),
    ) -> usize {
        let d = brep.vertices[b as usize] - brep.vertices[a as usize];
        let p = ids[&a].0;
        let dir = self.direction(d / d.norm());
        let vector = self.add(format!(
            "VECTOR('',#{dir},{})",
            real(d.norm(), POINT_DECIMALS)
        ));
        let line = self.add(format!("LINE('',#{p},#{vector})"));
        self.add(format!(
            "EDGE_CURVE('',#{},#{},#{line},.T.)",
            ids[&a].1, ids[&b].1
        ))
    }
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
