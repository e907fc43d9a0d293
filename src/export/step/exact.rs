//! The part's boundary with exact surfaces where its geometry is exact.
//!
//! Takes a `Part` and the `Mesh` of its solid (`crate::solid::solid`, in the placement of
//! `part.params.print`); gives a closed `Shell`. The hub and the bore come from the part's own
//! contours (`wall`): the GT2 hub's arcs and the round bore are CYLINDRICAL_SURFACE faces, a
//! D-flat is a PLANE, their rims are CIRCLE arcs, and the set-screw hole is a cylinder cut along
//! its intersections with the bore and the hub. The bottom cap between the hub and the bore is a
//! plane bounded by those arcs. The rest (the flanges' and the groove bottom's walls along the
//! solver's profile, the groove flanks, the faces between them) is the mesh's, its coplanar
//! triangles merged into planar faces (`brep`), within the chord tolerance of the profile.
//!
//! The two are joined where the mesh's faces meet the hub and the bore: every mesh face whose
//! vertices all lie on the hub layer's footprint or in the bore is left out, and a loop of a kept
//! face that runs round the hub's top (the hub/flange step) or the bore's top (the top cap) is
//! replaced by the exact contour at that height, run the same way.

use super::brep::{Brep, newell};
use super::shell::{Shell, Surface, Use, plane_of, reversed};
use super::wall::{Frame, Hole, Wall, WallSpec, hole_faces};
use crate::geom::eps;
use crate::geom::{Point2, cross};
use crate::part::Part;
use crate::solid::mesh::Point3;
use crate::solid::{Mesh, Stack};

/// The boundary of `part`'s solid `mesh` with its exact faces.
pub fn shell(part: &Part, mesh: &Mesh) -> Result<Shell, String> {
    let stack = Stack::of(part).map_err(|e| e.to_string())?;
    let frame = Frame(stack.placement);
    // The hub is the first layer; the bore runs to the top of the last (a pair part has six).
    let height = stack.layers.last().map_or(0.0, |l| l.top);
    let hub_top = stack.layers[0].top;
    let tolerance = part.params.chord_tolerance;
    let hole = part.set_screw.as_ref().map(Hole::of);
    let brep = Brep::of(mesh);
    let zone = Zone {
        hub: part.hub_contour.flatten(tolerance).points,
        bore: part.bore.radius,
        hub_top,
        stack,
    };
    let mut shell = Shell::with_vertices(brep.vertices.clone());
    let bore_contour = part.bore.contour();
    let hub_contour = part.hub_contour.untagged();
    let hub = Wall::build(
        &mut shell,
        &WallSpec {
            contour: &hub_contour,
            z: (0.0, hub_top),
            outward: true,
            hole,
            tolerance,
        },
        frame,
    )?;
    let bore = Wall::build(
        &mut shell,
        &WallSpec {
            contour: &bore_contour,
            z: (0.0, height),
            outward: false,
            hole,
            tolerance,
        },
        frame,
    )?;
    if let Some(h) = &hole {
        hole_faces(&mut shell, h, &bore, &hub, frame)?;
    }
    shell.add_face(
        Surface::Plane {
            origin: frame.point(Point2::origin(), 0.0),
            normal: frame.dir(0.0, 0.0, -1.0),
            reference: frame.dir(1.0, 0.0, 0.0),
        },
        true,
        vec![reversed(&hub.bottom), bore.bottom.clone()],
    );
    let up = frame.dir(0.0, 0.0, 1.0);
    for face in &brep.faces {
        let on: Vec<bool> = face
            .loops
            .iter()
            .map(|ring| zone.loop_holds(&brep.vertices, ring))
            .collect::<Result<_, _>>()?;
        if on.iter().all(|&x| x) {
            // Wholly on the hub or in the bore: one of the faces made exactly above.
            continue;
        }
        let mut loops: Vec<Vec<Use>> = Vec::with_capacity(face.loops.len());
        for (ring, &on) in face.loops.iter().zip(&on) {
            if !on {
                loops.push(shell.ring(ring));
                continue;
            }
            let z = zone.body(brep.vertices[ring[0] as usize]).z;
            let exact = if (z - hub_top).abs() < eps::ON_FEATURE {
                &hub.top
            } else if (z - height).abs() < eps::ON_FEATURE {
                &bore.top
            } else {
                return Err(
                    "a face of the mesh meets the hub or the bore where no exact edge is".into(),
                );
            };
            let ccw = newell(&brep.vertices, ring).dot(&up) > 0.0;
            loops.push(if ccw { exact.clone() } else { reversed(exact) });
        }
        let outer = on.iter().position(|&x| !x).unwrap_or(0);
        let plane = plane_of(&brep.vertices, &face.loops[outer], face.normal);
        shell.add_face(plane, true, loops);
    }
    Ok(shell)
}

/// Where the exact faces replace the mesh's: the hub layer's footprint and the bore.
struct Zone {
    hub: Vec<Point2>,
    bore: f64,
    hub_top: f64,
    stack: Stack,
}

impl Zone {
    /// A placed point back in the body frame.
    fn body(&self, p: Point3) -> Point3 {
        let placement = &self.stack.placement;
        match placement.orientation {
            crate::model::Orientation::Design => p,
            crate::model::Orientation::Print => Point3::new(
                p.x + placement.centre.x,
                placement.centre.y - p.y,
                placement.height - p.z,
            ),
        }
    }

    /// Whether every vertex of `ring` lies in the zone (an error when some do and some do not).
    fn loop_holds(&self, vertices: &[Point3], ring: &[u32]) -> Result<bool, String> {
        let count = ring
            .iter()
            .filter(|&&v| self.holds(vertices[v as usize]))
            .count();
        match count {
            0 => Ok(false),
            c if c == ring.len() => Ok(true),
            _ => Err("a face of the mesh runs both on and off the hub and the bore".into()),
        }
    }

    /// Whether placed point `p` lies in the bore or, within the hub's height, on or inside the
    /// hub's contour.
    fn holds(&self, p: Point3) -> bool {
        let b = self.body(p);
        let q = Point2::new(b.x, b.y);
        if q.coords.norm() <= self.bore + eps::ON_FEATURE {
            return true;
        }
        b.z <= self.hub_top + eps::ON_FEATURE
            && (winding(&self.hub, q) != 0 || distance(&self.hub, q) <= eps::ON_FEATURE)
    }
}

/// Winding number of the closed polygon about `q`.
fn winding(poly: &[Point2], q: Point2) -> i32 {
    let n = poly.len();
    let mut w = 0;
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let side = cross(b - a, q - a);
        if a.y <= q.y && b.y > q.y && side > 0.0 {
            w += 1;
        } else if a.y > q.y && b.y <= q.y && side < 0.0 {
            w -= 1;
        }
    }
    w
}

/// Distance from `q` to the closed polygon's edges.
fn distance(poly: &[Point2], q: Point2) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            let ab = b - a;
            let u = ((q - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
            (a + ab * u - q).norm()
        })
        .fold(f64::INFINITY, f64::min)
}
