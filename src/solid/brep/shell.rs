//! The boundary of the solid: vertices, edges carrying their curve, faces carrying their
//! surface, and the rows of B-spline control points curves and surfaces share.
//!
//! Takes faces one by one (`Shell::add_face`) with loops of oriented edges; gives what the STEP
//! writer walks. A loop runs counter-clockwise about the solid's outward normal when it is a
//! face's first (outer) loop and clockwise when it is a hole; `sense` says whether the
//! surface's own normal is the outward one. A straight edge between two vertex ids is made once
//! and shared (`line`). A `SplineRow` is a cubic B-spline's knots and control points in space:
//! an edge along it (`Curve::Spline`) and the ruled surfaces between two rows with the same
//! knots (`Surface::Ruled`) refer to it, so its points are written once.

use crate::solid::mesh::Point3;
use nalgebra::Vector3;
use std::collections::HashMap;

/// The curve an edge runs along, from its start vertex to its end vertex.
#[derive(Clone, Debug, PartialEq)]
pub enum Curve {
    /// The straight segment between the two vertices.
    Line,
    /// An arc of the circle about `centre` in the plane normal to `axis`, counter-clockwise
    /// about `axis` from start to end (a whole turn when the two vertices are one).
    Circle {
        /// Centre (mm).
        centre: Point3,
        /// Unit normal of the circle's plane.
        axis: Vector3<f64>,
        /// Radius (mm).
        radius: f64,
    },
    /// The polyline through these points (first and last at the vertices), written as a
    /// degree-1 B-spline.
    Polyline(Vec<Point3>),
    /// The cubic B-spline of row `Shell::rows[i]`, from its first point to its last.
    Spline(usize),
}

/// A clamped cubic B-spline in space: distinct knots with multiplicities, control points.
#[derive(Clone, Debug, PartialEq)]
pub struct SplineRow {
    /// Distinct knots and their multiplicities (4 at both ends, 1 inside).
    pub knots: Vec<(f64, usize)>,
    /// Control points (mm); the first and last are the curve's ends.
    pub points: Vec<Point3>,
}

/// The surface a face lies on.
#[derive(Clone, Debug, PartialEq)]
pub enum Surface {
    /// The plane through `origin` with unit normal `normal`; `reference` is a unit direction in it.
    Plane {
        /// A point of the plane.
        origin: Point3,
        /// Unit normal.
        normal: Vector3<f64>,
        /// A unit direction in the plane (the placement's x axis).
        reference: Vector3<f64>,
    },
    /// The cylinder of `radius` about the line through `origin` along `axis`; its normal points
    /// away from the axis.
    Cylinder {
        /// A point of the axis.
        origin: Point3,
        /// Unit direction of the axis.
        axis: Vector3<f64>,
        /// A unit direction normal to the axis (the placement's x axis).
        reference: Vector3<f64>,
        /// Radius (mm).
        radius: f64,
    },
    /// The B-spline surface of degree 3 along the rows and 1 across, from row `rows[0]` (v = 0)
    /// to `rows[1]` (v = 1), both with the same knots; its normal is ∂u × ∂v.
    Ruled {
        /// The two rows (ids into `Shell::rows`).
        rows: [usize; 2],
    },
}

/// One edge: its vertices (ids into `Shell::vertices`) and its curve.
#[derive(Clone, Debug, PartialEq)]
pub struct ShellEdge {
    /// Start vertex.
    pub start: u32,
    /// End vertex.
    pub end: u32,
    /// The curve from start to end.
    pub curve: Curve,
}

/// An edge as a loop uses it: its id and whether the loop runs from its start to its end.
pub type Use = (usize, bool);

/// One face: its surface, whether that surface's normal points out of the solid, its loops.
#[derive(Clone, Debug, PartialEq)]
pub struct ShellFace {
    /// The surface.
    pub surface: Surface,
    /// True when the surface's normal is the solid's outward normal.
    pub sense: bool,
    /// Closed loops of oriented edges, the outer one first.
    pub loops: Vec<Vec<Use>>,
}

/// A closed boundary of vertices, edges and faces.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Shell {
    /// Vertex positions (mm).
    pub vertices: Vec<Point3>,
    /// The edges.
    pub edges: Vec<ShellEdge>,
    /// The faces.
    pub faces: Vec<ShellFace>,
    /// The B-spline rows of curves and surfaces.
    pub rows: Vec<SplineRow>,
    /// Straight edges by their (smaller, larger) vertex ids.
    lines: HashMap<(u32, u32), usize>,
}

impl Shell {
    /// A new vertex at `p`.
    pub fn vertex(&mut self, p: Point3) -> u32 {
        self.vertices.push(p);
        (self.vertices.len() - 1) as u32
    }

    /// A new edge from `start` to `end` along `curve`, used forward.
    pub fn edge(&mut self, start: u32, end: u32, curve: Curve) -> Use {
        self.edges.push(ShellEdge { start, end, curve });
        (self.edges.len() - 1, true)
    }

    /// The straight edge from `a` to `b`, made on first use and shared after.
    pub fn line(&mut self, a: u32, b: u32) -> Use {
        let forward = a < b;
        let key = if forward { (a, b) } else { (b, a) };
        let id = match self.lines.get(&key) {
            Some(&id) => id,
            None => {
                let id = self.edge(key.0, key.1, Curve::Line).0;
                self.lines.insert(key, id);
                id
            }
        };
        (id, forward)
    }

    /// A new row.
    pub fn row(&mut self, row: SplineRow) -> usize {
        self.rows.push(row);
        self.rows.len() - 1
    }

    /// Adds a face.
    pub fn add_face(&mut self, surface: Surface, sense: bool, loops: Vec<Vec<Use>>) {
        self.faces.push(ShellFace {
            surface,
            sense,
            loops,
        });
    }
}

/// A loop run the other way.
pub fn reversed(uses: &[Use]) -> Vec<Use> {
    uses.iter().rev().map(|&(e, f)| (e, !f)).collect()
}
