//! Every comparison tolerance of the library, defined once and named by what it means.
//!
//! The scale: outlines are about 100 mm across and f64 carries 16 digits, so a coordinate is
//! exact to about 1e−14 mm and a length made of a few operations to about 1e−13 mm; angles of
//! a few operations are exact to about 1e−15 rad. The smallest manufacturing figure a spec may
//! give is a chord tolerance of 1e−5 mm (`part.export.chord_tolerance`). A tolerance here sits
//! between the two: far above the rounding it absorbs, far below anything that can be built or
//! measured, so that no result depends on its exact value.
//!
//! Units: lengths in mm, angles in radians; "relative" is a fraction of the values compared.
//! Each constant says its unit, why it has that size and who uses it. Physical and engineering
//! parameters (chord tolerance, minimum wall, clearances, sample counts, finite-difference
//! steps) are not tolerances and live with their stage.
//!
//! Where two meanings share a value they still have two names: changing one must not move the
//! other.

// ---- Lengths (mm) -------------------------------------------------------------------------

/// A length at or below this is zero up to the rounding of coordinates (mm): an edge or chord
/// this short carries no direction and is skipped. 1e−12 is 100× a coordinate's rounding.
/// Used by `geom::halfplane` (an edge of no length has no half-plane), `geom::offset` (segments
/// dropped before offsetting), `profile::rounding` (edges skipped before filleting),
/// `render::drawing` (the budget panel's bar scale when every term is zero) and `diff::svg` (the
/// floor of a number comparison's tolerance).
pub const ZERO_LENGTH: f64 = 1e-12;

/// Two points closer than this are one point (mm): repeated vertices are merged, an edge this
/// short is degenerate, an arc of this radius is a point. 1e−9 is 10⁴ above the rounding of a
/// solver's vertex and 10⁴ below the finest chord tolerance. Used by `profile::closure` and
/// `profile::envelope` (merging vertices), `profile::rounding` (repeats after filleting),
/// `check::convexity` (a zero-length edge), `geom::contour` (zero-length segments),
/// `geom::offset` (an arc offset to no radius) and `render::drawing` (a point at O; a model box,
/// a label's offset or a dimension's offset of no size, as the floor of a divisor).
pub const SAME_POINT: f64 = 1e-9;

/// A vertex this far on the wrong side of a line still touches it: on the line, not across it
/// (mm). This is the one rule for "touching": a cable line that passes within `TOUCH` of a
/// vertex touches it, a point within `TOUCH` outside a cable line is inside it, two parts that
/// overlap by less than `TOUCH` only touch. 1e−9 for the same reasons as `SAME_POINT`; a tie
/// made by construction (the envelope method puts Arc AB's first edge on the last E-side cable
/// line) leaves about 1e−14. Used by `check::contact` (a contact on a foreign part that ties with
/// one on the cable's own part is not a fault), `cable::wrap` (the tangent walk's collinear
/// vertices), `profile::closure` (points inside a cable line) and `robot::layout` (parts on a
/// shaft that touch but do not collide).
pub const TOUCH: f64 = 1e-9;

/// A cable line this close to A or C passes through it (mm): the closure keeps its cut edges
/// `closure::GAP` (0.01 mm) inside every such line. Its own value, larger than `TOUCH`, because
/// which lines count decides where the closure cuts. Used by `profile::closure`.
pub const PASSES_THROUGH: f64 = 1e-7;

/// Two computations of one cable length, by different roundings, differ by less than this
/// (mm): about 10⁴ times the rounding of a length. Used by `profile::paper` (a root that
/// certainly lies above the upper bound) and `search::screen` (the step check's error against
/// the full check's at a step angle, the bound the screening's proof rests on).
pub const SAME_LENGTH: f64 = 1e-9;

/// Largest difference between the method's running e_t and the rotation check's true error
/// at the step angles for the method's bookkeeping to describe the profile it made (mm). Not a
/// rounding level: the two are different computations of one figure (the exported polygon
/// against the solver's steps) and agree to ~1e−10 mm where the contacts stay on their arcs
/// (docs/method.md); a larger difference means a contact left its arc. Used by
/// `check::rotation`.
pub const METHOD_AGREEMENT: f64 = 1e-6;

/// A mesh triangle lower than this over its longest side is a sliver (mm): far below any feature
/// of the part, a few f32 steps at its size, where an STL's normal of it would be noise. Used by
/// `solid::tessellate` (which flips such triangles away where it can).
pub const SLIVER: f64 = 1e-4;

/// Slack around the set-screw hole's radius when telling its facets by their centroids (mm):
/// the centroids of the hole's wall lie on or inside its radius; 0.01 mm admits them up to the
/// placing of the mesh on the bed and stays far below the hole's radius. Used by
/// `solid::overhang`.
pub const ON_HOLE: f64 = 0.01;

// ---- Angles (radians) ---------------------------------------------------------------------

/// Two angles this close are equal (rad): the rounding of one conversion or one sum is
/// ~1e−15. A turn of at most this is no turn (an arc of no sweep, a bulge of a straight
/// segment, a closure turn that is straight, not concave); a span this close to 90° is 90°.
/// Used by `profile::rounding` (a fillet of no sweep), `profile::closure` (straight turns),
/// `solid::print` (a flank angle of 90°), `render::drawing` (the 90° routing) and
/// `diff::polyline` (a straight DXF segment).
pub const ANGLE_TIE: f64 = 1e-12;

/// A turn to the right by less than this counts as straight (rad; as the sine of the turn
/// where the code compares sines): the solver's convexity bound makes three Arc AB points
/// collinear up to rounding of ~1e−13, and splitting a segment leaves its pieces collinear up
/// to the same. Used by `check::convexity`, `profile::rounding` (the convexity it needs),
/// and `geom::biarc`.
pub const STRAIGHT_TURN: f64 = 1e-9;

/// What an angle computed through a few operations (atan2, sums, degrees → radians) is exact
/// to (rad): a wrap angle above −this is rounding, not a lift-off; a bound on such an angle is
/// raised by this; a joint angle this far outside the range is in it. Used by `cable::wraps`,
/// `profile::envelope` (the rough normal-angle bound) and `measured::log`.
pub const ANGLE_ROUNDING: f64 = 1e-9;

/// Joins of offset pieces turning by less than this are tangent: both ends meet at their
/// midpoint (rad). The gap this leaves is about distance × 1e−7: 1e−6 mm for an offset of
/// 10 mm. Used by `geom::offset`.
pub const TANGENT_JOIN: f64 = 1e-7;

/// Unit normals closer than this (as an angle or the sine between them) are parallel (rad):
/// the normals of one polygon's edges are computed from the same rounded vertices, so equal
/// directions agree to ~1e−15. Used by `geom::halfplane` (two boundary lines that do not meet,
/// two normals that are one).
pub const PARALLEL: f64 = 1e-13;

/// How far short of a half turn the normals of Arc AB's lines stay (rad), so that their
/// half-plane intersection is unbounded and its boundary a chain. Used by
/// `profile::envelope`.
pub const HALF_TURN_MARGIN: f64 = 1e-6;

/// The turns of a closed polygon add up to one full turn within this (rad): a sum of a few
/// thousand turns, each rounded to ~1e−16, and far below any real extra winding (2π).
/// Used by `check::convexity` and `solid::triangulate`.
pub const WINDING: f64 = 1e-6;

/// Newton and bisection on a support angle stop at a step this small (rad): a few ulp of π,
/// the last bits of f64. Used by `profile::envelope::support`.
pub const ROOT_ANGLE_STEP: f64 = 1e-15;

/// The bisection of a prescribed law's angle stops at a bracket this wide (rad): 1e−13 rad
/// moves a point 40 mm out by 4e−12 mm. Used by `profile::envelope::law`.
pub const ROOT_ANGLE_BRACKET: f64 = 1e-13;

// ---- Dimensionless and relative --------------------------------------------------------------

/// A divisor this small is zero (mm, mm² or a sine, whatever it divides by): only exact
/// degeneracy — parallel lines, concentric circles, a segment with no extent across — since
/// anything larger divides fine in f64 and near-degenerate results are judged by their users.
/// Used by `geom::offset`, `geom::intersect`, `part::plates`, `solid::screw` and
/// `render::drawing` (the angle between two key points of the outline, as seen from O).
pub const DIVISOR: f64 = 1e-15;

/// A line or circle that misses a circle of radius r by less than this × r² (in the squared
/// quantities of the intersection formula) touches it. Used by `geom::intersect`.
pub const NEAR_MISS: f64 = 1e-12;

/// Two parameters along one segment (0 at its start, 1 at its end) closer than this are one
/// point; a crossing this close to an end is at that end. Used by `export::step::wall`.
pub const PARAM_TIE: f64 = 1e-12;

/// Two unit directions with 1 − cos of their angle below this are the same direction
/// (angle below ~1.4e−6 rad). Used by `export::step::wall` (a wall line along the hole's axis).
pub const SAME_DIRECTION: f64 = 1e-12;

/// A slope this small is flat: Newton stops, the quadratic's root is already the best answer
/// (mm per mm). Used by `profile::eq`.
pub const FLAT_SLOPE: f64 = 1e-9;

/// Two values whose difference is below this fraction of their size are equal (relative): the
/// rounding of a few conversions is ~1e−15. Used by `robot::spec` (a passing's r1 and range
/// against its joint's) and `solid::screw` (the set-screw window's limit, shrunk by it).
pub const RELATIVE_TIE: f64 = 1e-9;

/// A range of values narrower than this fraction of its largest magnitude holds one value
/// (relative): the rounding of a few operations on the plotted figures is ~1e−15, and a chart
/// cannot show a spread of 1e−12 of its values. Used by `render::chart::axis` (an empty range
/// is widened about its value).
pub const EMPTY_RANGE: f64 = 1e-12;

/// A quotient of decimal inputs this close below a whole number counts as it when steps are
/// counted (floor or ceil; relative to one step): 9.999999999999998 steps are 10. Used by
/// `render::chart::axis` (ticks and the step ladder) and `measured::simulate` (samples).
pub const WHOLE_COUNT: f64 = 1e-9;

/// As `WHOLE_COUNT`, for the values of a search grid (relative to one step): kept at its own
/// value because it decides which sets a search evaluates. Used by `search::grid` and by the
/// search spec's size check, which must count what the grid makes.
pub const GRID_COUNT: f64 = 1e-6;

/// A step × 10^d this close to a whole number prints exactly with d decimals: the outputs
/// print at most 6 decimals. Used by `render::chart::axis` (tick labels).
pub const PRINTED_DIGITS: f64 = 1e-6;

// ---- Fits and searches: convergence ---------------------------------------------------------

/// A singular value of the fit's Jacobian (unit-norm columns) below this fraction of the
/// largest counts as zero (relative): that combination of deviations is not identifiable.
/// Used by `measured::fit`.
pub const FIT_RANK: f64 = 1e-6;

/// The fit has settled when a step improves the residual sum of squares by less than this
/// fraction (relative). Used by `measured::fit`.
pub const FIT_SETTLED: f64 = 1e-12;

/// The refinement's Nelder–Mead stops when its simplex is this small, as a fraction of each
/// parameter's range (relative). Used by `search::refine`.
pub const REFINE_SIMPLEX: f64 = 1e-9;

/// The refinement's Nelder–Mead stops when its values differ by less than this (mm of the
/// ranked error). Used by `search::refine`.
pub const REFINE_SPREAD: f64 = 1e-13;

/// A refinement round that gains less than this (mm of the ranked error) ends the refinement.
/// Used by `search::refine`.
pub const REFINE_GAIN: f64 = 1e-12;

/// The golden-section search for the rate trim stops at a bracket this wide (mm per rad).
/// Used by `tolerance::stats`.
pub const TRIM_BRACKET: f64 = 1e-13;
