//! The solid of a STEP file pulleygen wrote, back as a `Shell`.
//!
//! Takes the text of a file `export::step` writes; gives its MANIFOLD_SOLID_BREP as a
//! `solid::brep::Shell`: the faces in the CLOSED_SHELL's order, and the vertices, edges and
//! B-spline rows numbered as first met walking them (face by face its loops' edges, then its
//! surface), which is the writer's own order. Read on the path from the solid down: CLOSED_SHELL,
//! ADVANCED_FACE, FACE_OUTER_BOUND / FACE_BOUND, EDGE_LOOP, ORIENTED_EDGE, EDGE_CURVE,
//! VERTEX_POINT, CARTESIAN_POINT; curves LINE, CIRCLE, B_SPLINE_CURVE_WITH_KNOTS (degree 3: a
//! row, whose CARTESIAN_POINTs the surfaces share; degree 1: a polyline); surfaces PLANE,
//! CYLINDRICAL_SURFACE, B_SPLINE_SURFACE_WITH_KNOTS of degree 3 × 1 (ruled between two rows);
//! AXIS2_PLACEMENT_3D and DIRECTION. Everything else (product, context, units) is not looked at.
//! Any other entity on that path, a parameter of another type, a dangling reference or an
//! inconsistent B-spline is an error naming the record.

use super::part21::{Entity, Exchange, Parameter, Simple};
use crate::solid::brep::shell::reversed;
use crate::solid::brep::{Curve, Shell, ShellEdge, ShellFace, SplineRow, Surface, Use};
use crate::solid::mesh::Point3;
use nalgebra::Vector3;
use std::collections::HashMap;

/// The solid of `text` (a whole STEP file).
pub fn shell(text: &str) -> Result<Shell, String> {
    let file = Exchange::parse(text)?;
    let solids = file.named("MANIFOLD_SOLID_BREP");
    let &[solid] = solids.as_slice() else {
        return Err(format!(
            "expected one MANIFOLD_SOLID_BREP, found {}",
            solids.len()
        ));
    };
    let mut reader = Reader {
        file: &file,
        shell: Shell::default(),
        vertices: HashMap::new(),
        edges: HashMap::new(),
        rows: HashMap::new(),
    };
    let solid = reader.record(solid, &["MANIFOLD_SOLID_BREP"], None)?;
    let closed = reader.record(
        solid.reference(1, "the shell")?,
        &["CLOSED_SHELL"],
        Some(&solid),
    )?;
    let faces = closed.refs(1, "the faces")?;
    if faces.is_empty() {
        return Err(closed.error("has no faces"));
    }
    for id in faces {
        let face = reader.face(id, &closed)?;
        reader.shell.faces.push(face);
    }
    Ok(reader.shell)
}

/// A record as read: its number and its simple entity.
struct Instance {
    id: u64,
    entity: Simple,
}

impl Instance {
    /// "#id NAME: message".
    fn error(&self, message: &str) -> String {
        format!("#{} {}: {message}", self.id, self.entity.name)
    }

    fn arg(&self, k: usize, what: &str) -> Result<&Parameter, String> {
        self.entity.args.get(k).ok_or_else(|| {
            self.error(&format!(
                "has {} parameters, expected {what} as parameter {}",
                self.entity.args.len(),
                k + 1
            ))
        })
    }

    /// `message` about parameter k (`what`).
    fn wrong(&self, k: usize, what: &str, expected: &str, found: &Parameter) -> String {
        self.error(&format!(
            "parameter {} ({what}): expected {expected}, found {}",
            k + 1,
            describe(found)
        ))
    }

    fn reference(&self, k: usize, what: &str) -> Result<u64, String> {
        match self.arg(k, what)? {
            Parameter::Ref(id) => Ok(*id),
            v => Err(self.wrong(k, what, "a reference #n", v)),
        }
    }

    fn list(&self, k: usize, what: &str) -> Result<&[Parameter], String> {
        match self.arg(k, what)? {
            Parameter::List(items) => Ok(items),
            v => Err(self.wrong(k, what, "a list", v)),
        }
    }

    /// A list of references.
    fn refs(&self, k: usize, what: &str) -> Result<Vec<u64>, String> {
        self.list(k, what)?
            .iter()
            .map(|v| match v {
                Parameter::Ref(id) => Ok(*id),
                v => Err(self.wrong(k, what, "a list of references #n", v)),
            })
            .collect()
    }

    fn int(&self, k: usize, what: &str) -> Result<i64, String> {
        match self.arg(k, what)? {
            Parameter::Int(i) => Ok(*i),
            v => Err(self.wrong(k, what, "an integer", v)),
        }
    }

    fn real(&self, k: usize, what: &str) -> Result<f64, String> {
        let v = self.arg(k, what)?;
        number(v).ok_or_else(|| self.wrong(k, what, "a number", v))
    }

    /// A list of numbers (`count` of them when given).
    fn reals(&self, k: usize, what: &str, count: Option<usize>) -> Result<Vec<f64>, String> {
        let items = self.list(k, what)?;
        let values: Option<Vec<f64>> = items.iter().map(number).collect();
        match values {
            Some(v) if count.is_none_or(|n| v.len() == n) => Ok(v),
            _ => Err(self.wrong(k, what, &numbers(count), &Parameter::List(items.to_vec()))),
        }
    }

    fn boolean(&self, k: usize, what: &str) -> Result<bool, String> {
        match self.arg(k, what)? {
            Parameter::Enum(e) if e == "T" => Ok(true),
            Parameter::Enum(e) if e == "F" => Ok(false),
            v => Err(self.wrong(k, what, ".T. or .F.", v)),
        }
    }
}

fn numbers(count: Option<usize>) -> String {
    match count {
        Some(n) => format!("a list of {n} numbers"),
        None => "a list of numbers".into(),
    }
}

/// A real, or an integer where a real is expected.
fn number(v: &Parameter) -> Option<f64> {
    match v {
        Parameter::Real(x) => Some(*x),
        Parameter::Int(i) => Some(*i as f64),
        _ => None,
    }
}

/// A value in words, for messages.
fn describe(v: &Parameter) -> String {
    match v {
        Parameter::Null => "$".into(),
        Parameter::Derived => "*".into(),
        Parameter::Ref(id) => format!("#{id}"),
        Parameter::Int(i) => i.to_string(),
        Parameter::Real(x) => x.to_string(),
        Parameter::Str(s) => format!("'{s}'"),
        Parameter::Enum(e) => format!(".{e}."),
        Parameter::List(items) => format!("a list of {}", items.len()),
        Parameter::Typed(name, _) => format!("{name}(…)"),
    }
}

/// The walk from the solid down, and what it has made so far.
struct Reader<'a> {
    file: &'a Exchange<'a>,
    shell: Shell,
    /// VERTEX_POINT → vertex id.
    vertices: HashMap<u64, u32>,
    /// EDGE_CURVE → edge id.
    edges: HashMap<u64, usize>,
    /// A row's CARTESIAN_POINT numbers → row id.
    rows: HashMap<Vec<u64>, usize>,
}

impl Reader<'_> {
    /// Record `#id`, which must be one of `kinds` (`from`: the record that refers to it).
    fn record(&self, id: u64, kinds: &[&str], from: Option<&Instance>) -> Result<Instance, String> {
        let by = from.map_or(String::new(), |r| {
            format!(" (referred to by #{} {})", r.id, r.entity.name)
        });
        let entity = match self.file.entity(id) {
            None => return Err(format!("#{id}{by} is not in the DATA section")),
            Some(e) => e.map_err(|e| format!("#{id}: {e}"))?,
        };
        let expected = kinds.join(" or ");
        match entity {
            Entity::Simple(s) if kinds.contains(&s.name.as_str()) => Ok(Instance { id, entity: s }),
            Entity::Simple(s) => Err(format!("#{id}{by}: expected {expected}, found {}", s.name)),
            Entity::Complex(parts) => Err(format!(
                "#{id}{by}: expected {expected}, found a complex entity ({})",
                parts
                    .iter()
                    .map(|p| p.name.as_str())
                    .collect::<Vec<_>>()
                    .join(" ")
            )),
        }
    }

    fn face(&mut self, id: u64, closed: &Instance) -> Result<ShellFace, String> {
        let face = self.record(id, &["ADVANCED_FACE"], Some(closed))?;
        let mut loops = Vec::new();
        for bound in face.refs(1, "the bounds")? {
            let bound = self.record(bound, &["FACE_OUTER_BOUND", "FACE_BOUND"], Some(&face))?;
            let edges = self.edge_loop(bound.reference(1, "the loop")?, &bound)?;
            loops.push(if bound.boolean(2, "the orientation")? {
                edges
            } else {
                reversed(&edges)
            });
        }
        if loops.is_empty() {
            return Err(face.error("has no bounds"));
        }
        let surface = self.surface(face.reference(2, "the surface")?, &face)?;
        Ok(ShellFace {
            surface,
            sense: face.boolean(3, "the sense")?,
            loops,
        })
    }

    fn edge_loop(&mut self, id: u64, bound: &Instance) -> Result<Vec<Use>, String> {
        let lp = self.record(id, &["EDGE_LOOP"], Some(bound))?;
        let mut uses = Vec::new();
        for oriented in lp.refs(1, "the edges")? {
            let oriented = self.record(oriented, &["ORIENTED_EDGE"], Some(&lp))?;
            let edge = self.edge(oriented.reference(3, "the edge")?, &oriented)?;
            uses.push((edge, oriented.boolean(4, "the orientation")?));
        }
        if uses.is_empty() {
            return Err(lp.error("has no edges"));
        }
        Ok(uses)
    }

    /// The edge of EDGE_CURVE `#id`, read on first use.
    fn edge(&mut self, id: u64, from: &Instance) -> Result<usize, String> {
        if let Some(&e) = self.edges.get(&id) {
            return Ok(e);
        }
        let edge = self.record(id, &["EDGE_CURVE"], Some(from))?;
        let start = self.vertex(edge.reference(1, "the start vertex")?, &edge)?;
        let end = self.vertex(edge.reference(2, "the end vertex")?, &edge)?;
        let curve = self.curve(edge.reference(3, "the curve")?, &edge)?;
        if !edge.boolean(4, "the sense")? {
            return Err(edge.error("runs against its curve (.F.), which pulleygen never writes"));
        }
        self.shell.edges.push(ShellEdge { start, end, curve });
        let e = self.shell.edges.len() - 1;
        self.edges.insert(id, e);
        Ok(e)
    }

    fn vertex(&mut self, id: u64, edge: &Instance) -> Result<u32, String> {
        if let Some(&v) = self.vertices.get(&id) {
            return Ok(v);
        }
        let vertex = self.record(id, &["VERTEX_POINT"], Some(edge))?;
        let p = self.point(vertex.reference(1, "the point")?, &vertex)?;
        let v = self.shell.vertex(p);
        self.vertices.insert(id, v);
        Ok(v)
    }

    fn point(&self, id: u64, from: &Instance) -> Result<Point3, String> {
        let p = self.record(id, &["CARTESIAN_POINT"], Some(from))?;
        let c = p.reals(1, "the coordinates", Some(3))?;
        Ok(Point3::new(c[0], c[1], c[2]))
    }

    fn direction(&self, id: u64, from: &Instance) -> Result<Vector3<f64>, String> {
        let d = self.record(id, &["DIRECTION"], Some(from))?;
        let c = d.reals(1, "the direction ratios", Some(3))?;
        Ok(Vector3::new(c[0], c[1], c[2]))
    }

    /// An AXIS2_PLACEMENT_3D: its location, axis and reference direction.
    fn placement(
        &self,
        id: u64,
        from: &Instance,
    ) -> Result<(Point3, Vector3<f64>, Vector3<f64>), String> {
        let a = self.record(id, &["AXIS2_PLACEMENT_3D"], Some(from))?;
        Ok((
            self.point(a.reference(1, "the location")?, &a)?,
            self.direction(a.reference(2, "the axis")?, &a)?,
            self.direction(a.reference(3, "the reference direction")?, &a)?,
        ))
    }

    fn curve(&mut self, id: u64, edge: &Instance) -> Result<Curve, String> {
        let kinds = ["LINE", "CIRCLE", "B_SPLINE_CURVE_WITH_KNOTS"];
        let c = self.record(id, &kinds, Some(edge))?;
        match c.entity.name.as_str() {
            "LINE" => Ok(Curve::Line),
            "CIRCLE" => {
                let (centre, axis, _) = self.placement(c.reference(1, "the position")?, &c)?;
                Ok(Curve::Circle {
                    centre,
                    axis,
                    radius: c.real(2, "the radius")?,
                })
            }
            _ => match c.int(1, "the degree")? {
                3 => {
                    let points = c.refs(2, "the control points")?;
                    let knots = knots(&c, 6, 7, points.len())?;
                    Ok(Curve::Spline(self.row(points, knots, &c)?))
                }
                1 => {
                    let points = c.refs(2, "the control points")?;
                    if points.len() < 2 {
                        return Err(c.error("a polyline of fewer than 2 points"));
                    }
                    let points: Result<Vec<Point3>, String> =
                        points.iter().map(|&p| self.point(p, &c)).collect();
                    Ok(Curve::Polyline(points?))
                }
                d => Err(c.error(&format!(
                    "degree {d}: expected 3 (a profile curve) or 1 (a polyline)"
                ))),
            },
        }
    }

    /// The row of the CARTESIAN_POINTs `points` with `knots`, read on first use.
    fn row(
        &mut self,
        points: Vec<u64>,
        knots: Vec<(f64, usize)>,
        from: &Instance,
    ) -> Result<usize, String> {
        if let Some(&r) = self.rows.get(&points) {
            if self.shell.rows[r].knots != knots {
                return Err(from.error("the knots differ from those of the curve on its row"));
            }
            return Ok(r);
        }
        let ps: Result<Vec<Point3>, String> = points.iter().map(|&p| self.point(p, from)).collect();
        let r = self.shell.row(SplineRow { knots, points: ps? });
        self.rows.insert(points, r);
        Ok(r)
    }

    fn surface(&mut self, id: u64, face: &Instance) -> Result<Surface, String> {
        let kinds = [
            "PLANE",
            "CYLINDRICAL_SURFACE",
            "B_SPLINE_SURFACE_WITH_KNOTS",
        ];
        let s = self.record(id, &kinds, Some(face))?;
        match s.entity.name.as_str() {
            "PLANE" => {
                let (origin, normal, reference) =
                    self.placement(s.reference(1, "the position")?, &s)?;
                Ok(Surface::Plane {
                    origin,
                    normal,
                    reference,
                })
            }
            "CYLINDRICAL_SURFACE" => {
                let (origin, axis, reference) =
                    self.placement(s.reference(1, "the position")?, &s)?;
                Ok(Surface::Cylinder {
                    origin,
                    axis,
                    reference,
                    radius: s.real(2, "the radius")?,
                })
            }
            _ => self.ruled(&s),
        }
    }

    /// A B_SPLINE_SURFACE_WITH_KNOTS of degree 3 × 1: two rows, v = 0 and v = 1.
    fn ruled(&mut self, s: &Instance) -> Result<Surface, String> {
        let degrees = (s.int(1, "the u degree")?, s.int(2, "the v degree")?);
        if degrees != (3, 1) {
            return Err(s.error(&format!(
                "degrees {} × {}: expected 3 × 1 (a ruled face)",
                degrees.0, degrees.1
            )));
        }
        let grid = s.list(3, "the control points")?;
        let mut columns = [Vec::new(), Vec::new()];
        for pair in grid {
            let refs = match pair {
                Parameter::List(p) if p.len() == 2 => p,
                v => return Err(s.wrong(3, "the control points", "pairs (#p,#q)", v)),
            };
            for (column, v) in columns.iter_mut().zip(refs) {
                match v {
                    Parameter::Ref(id) => column.push(*id),
                    v => return Err(s.wrong(3, "the control points", "references #n", v)),
                }
            }
        }
        let knots_u = knots(s, 8, 10, grid.len())?;
        let [a, b] = columns;
        Ok(Surface::Ruled {
            rows: [self.row(a, knots_u.clone(), s)?, self.row(b, knots_u, s)?],
        })
    }
}

/// The distinct knots and multiplicities of a cubic B-spline of `count` control points: the
/// multiplicities at parameter `mults`, the knots at `values`; strictly increasing, and
/// multiplicities that sum to `count` + 4, 4 at both ends.
fn knots(
    r: &Instance,
    mults: usize,
    values: usize,
    count: usize,
) -> Result<Vec<(f64, usize)>, String> {
    let m: Vec<usize> = match r.arg(mults, "the multiplicities")? {
        Parameter::List(items) => items
            .iter()
            .map(|v| match v {
                Parameter::Int(i) if (1..=4).contains(i) => Ok(*i as usize),
                v => Err(r.wrong(mults, "the multiplicities", "integers 1 to 4", v)),
            })
            .collect::<Result<_, _>>()?,
        v => return Err(r.wrong(mults, "the multiplicities", "a list", v)),
    };
    let k = r.reals(values, "the knots", Some(m.len()))?;
    if k.windows(2).any(|w| w[0] >= w[1]) {
        return Err(r.error("the knots are not strictly increasing"));
    }
    if m.first() != Some(&4) || m.last() != Some(&4) {
        return Err(r.error("expected clamped ends (multiplicity 4 at both)"));
    }
    let total: usize = m.iter().sum();
    if count < 4 || total != count + 4 {
        return Err(r.error(&format!(
            "{count} control points with multiplicities summing to {total}: expected {} (degree 3)",
            count + 4
        )));
    }
    Ok(k.into_iter().zip(m).collect())
}
