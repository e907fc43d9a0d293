"""STEP check with OpenCascade (cadquery-ocp): one valid closed solid with the STL's volume.

Usage: check_step.py [--volume V] [--report report.json] FILE.step [FILE.stl]
Reads the file with STEPControl_Reader and checks: the read succeeds, the shape holds exactly
one solid (and one shell), BRepCheck_Analyzer finds it valid, its shell is closed
(BRep_Tool.IsClosed_s) with no free edges (ShapeAnalysis_FreeBounds), and its volume
(BRepGProp.VolumeProperties_s) is positive and within 0.01 % of the STL's next to it (the same
name with .stl, or the second argument; its volume from trimesh). Prints the figures and exits
non-zero on any failure.

It also counts the faces by surface type (plane / cylinder / B-spline / other) and the edges by
curve type (line / circle / B-spline / other), and checks that the bore is exact: at least one
face is a cylinder about a vertical axis, facing that axis (a hole), and running the solid's
whole height.

The volume is OpenCascade's adaptive integration (VolumeProperties_s with Eps = 1e-9): the
default fixed Gauss rule under-counts B-spline faces with many knot spans (by 0.05 % on
configs/optimal.yaml). With --volume V it must also be within 0.01 % of V (an independent
figure). With report.json beside the file (or --report FILE), the profile walls' distance from
the solver's contour is measured: each point of the report's `outline` (the pitch the cable's
centre runs on), placed as the part is (`part.print`), is projected on every vertical B-spline
wall face at its mid-height (GeomAPI_ProjectPointOnSurf, points whose foot lies inside the face);
a wall that is an offset of that outline (the groove bottom at the cable radius, the flanges at
the flange height; its distances within 0.05 mm of their median) has its deviation the largest
|distance − median|, which must be at most 0.005 mm (the chord tolerance). Pair parts' partner
walls and separator are offsets of another outline, so they are not measured here.
"""
import os
import sys

import trimesh
from OCP.BRep import BRep_Tool
from OCP.BRepAdaptor import BRepAdaptor_Curve, BRepAdaptor_Surface
from OCP.BRepBndLib import BRepBndLib
from OCP.Bnd import Bnd_Box
import json

from OCP.GeomAbs import GeomAbs_BSplineCurve, GeomAbs_BSplineSurface, GeomAbs_Circle, GeomAbs_Cylinder, GeomAbs_Line, GeomAbs_Plane
from OCP.GeomAPI import GeomAPI_ProjectPointOnSurf
from OCP.gp import gp_Pnt
from OCP.TopAbs import TopAbs_REVERSED
from OCP.BRepCheck import BRepCheck_Analyzer
from OCP.BRepGProp import BRepGProp
from OCP.GProp import GProp_GProps
from OCP.IFSelect import IFSelect_RetDone
from OCP.ShapeAnalysis import ShapeAnalysis_FreeBounds
from OCP.STEPControl import STEPControl_Reader
from OCP.TopAbs import TopAbs_EDGE, TopAbs_FORWARD, TopAbs_FACE, TopAbs_SHELL, TopAbs_SOLID
from OCP.TopExp import TopExp_Explorer
from OCP.TopoDS import TopoDS


def count(shape, kind):
    explorer = TopExp_Explorer(shape, kind)
    n = 0
    while explorer.More():
        n += 1
        explorer.Next()
    return n


def unique(shape, kind):
    """Distinct sub-shapes of one kind (an edge shared by two faces counts once)."""
    found = set()
    explorer = TopExp_Explorer(shape, kind)
    while explorer.More():
        found.add(hash(explorer.Current().Oriented(TopAbs_FORWARD)))
        explorer.Next()
    return len(found)


def first(shape, kind):
    explorer = TopExp_Explorer(shape, kind)
    return explorer.Current() if explorer.More() else None


def free_edges(shape):
    """Edges of the shape bounding one face only (ShapeAnalysis_FreeBounds, closed wires)."""
    bounds = ShapeAnalysis_FreeBounds(shape)
    return count(bounds.GetClosedWires(), TopAbs_EDGE) + count(bounds.GetOpenWires(), TopAbs_EDGE)


def each(shape, kind):
    """Distinct sub-shapes of one kind, in the explorer's order."""
    seen, out = set(), []
    explorer = TopExp_Explorer(shape, kind)
    while explorer.More():
        current = explorer.Current()
        key = hash(current.Oriented(TopAbs_FORWARD))
        if key not in seen:
            seen.add(key)
            out.append(current)
        explorer.Next()
    return out


def z_extent(shape):
    box = Bnd_Box()
    box.SetGap(0.0)
    BRepBndLib.Add_s(shape, box, False)
    return box.GetZMin(), box.GetZMax()


def surface_census(shape):
    """Faces by surface type, and the radii of the bore's faces: vertical cylinders that face
    their axis (a hole) and run the solid's whole height."""
    kinds = {"plane": 0, "cylinder": 0, "bspline": 0, "other": 0}
    bore = []
    z0, z1 = z_extent(shape)
    for face in each(shape, TopAbs_FACE):
        face = TopoDS.Face(face)
        surface = BRepAdaptor_Surface(face)
        kind = surface.GetType()
        if kind == GeomAbs_Plane:
            kinds["plane"] += 1
        elif kind == GeomAbs_Cylinder:
            kinds["cylinder"] += 1
            cylinder = surface.Cylinder()
            axis = cylinder.Axis().Direction()
            fz0, fz1 = z_extent(face)
            vertical = abs(abs(axis.Z()) - 1.0) < 1e-9
            # A forward face on a cylinder faces away from its axis; reversed, towards it.
            hole = face.Orientation() == TopAbs_REVERSED
            whole = abs(fz0 - z0) < 1e-6 and abs(fz1 - z1) < 1e-6
            if vertical and hole and whole:
                bore.append(cylinder.Radius())
        elif kind == GeomAbs_BSplineSurface:
            kinds["bspline"] += 1
        else:
            kinds["other"] += 1
    return kinds, bore


# Largest offset of a profile wall from the outline looked for (mm): beyond any flange height.
NEAR = 10.0


def wall_deviations(shape, report):
    """Per profile wall (the vertical B-spline faces over one height range) that is an offset of
    the report's outline: (offset, deviation, points measured). A point's distance to a wall is
    the least over its faces (feet inside a face only)."""
    with open(report) as f:
        r = json.load(f)
    place = r["part"]["print"]
    ax, ay = place["axis_at"]
    # A pulley report's outline is its points; a spool report's, an object holding them.
    outline = r["outline"]["points"] if isinstance(r["outline"], dict) else r["outline"]
    if place["orientation"] == "print":
        points = [(x + ax, ay - y) for x, y in outline]
    else:
        points = [(x, y) for x, y in outline]
    walls = {}
    for face in each(shape, TopAbs_FACE):
        face = TopoDS.Face(face)
        adaptor = BRepAdaptor_Surface(face)
        if adaptor.GetType() != GeomAbs_BSplineSurface:
            continue
        u0, u1 = adaptor.FirstUParameter(), adaptor.LastUParameter()
        um = 0.5 * (u0 + u1)
        a, b = adaptor.Value(um, 0.0), adaptor.Value(um, 1.0)
        if abs(a.X() - b.X()) > 1e-9 or abs(a.Y() - b.Y()) > 1e-9:
            continue
        key = (round(min(a.Z(), b.Z()), 6), round(max(a.Z(), b.Z()), 6))
        walls.setdefault(key, []).append((face, u0, u1, 0.5 * (a.Z() + b.Z())))
    out = []
    for faces in walls.values():
        nearest = [float("inf")] * len(points)
        for face, u0, u1, z in faces:
            surface = BRep_Tool.Surface_s(face)
            box = Bnd_Box()
            BRepBndLib.Add_s(face, box, False)
            lo, hi = box.CornerMin(), box.CornerMax()
            for k, (x, y) in enumerate(points):
                # Only points within NEAR of the face (the others' feet are far or outside it).
                if not (lo.X() - NEAR < x < hi.X() + NEAR and lo.Y() - NEAR < y < hi.Y() + NEAR):
                    continue
                projector = GeomAPI_ProjectPointOnSurf(gp_Pnt(x, y, z), surface)
                if projector.NbPoints() == 0:
                    continue
                u, _ = projector.LowerDistanceParameters()
                if u0 + 1e-9 < u < u1 - 1e-9:
                    nearest[k] = min(nearest[k], projector.LowerDistance())
        distances = sorted(d for d in nearest if d < NEAR)
        if len(distances) < 3:
            continue
        median = distances[len(distances) // 2]
        spread = max(abs(d - median) for d in distances)
        if spread <= 0.05:
            out.append((median, spread, len(distances)))
    return out


def curve_census(shape):
    """Edges by curve type, and the largest edge tolerance the reader gave (mm)."""
    kinds = {"line": 0, "circle": 0, "bspline": 0, "other": 0}
    names = {GeomAbs_Line: "line", GeomAbs_Circle: "circle", GeomAbs_BSplineCurve: "bspline"}
    tolerance = 0.0
    for edge in each(shape, TopAbs_EDGE):
        edge = TopoDS.Edge(edge)
        kind = BRepAdaptor_Curve(edge).GetType()
        kinds[names.get(kind, "other")] += 1
        tolerance = max(tolerance, BRep_Tool.Tolerance_s(edge))
    return kinds, tolerance


def main(path, stl, report=None, expected=None):
    problems = []
    reader = STEPControl_Reader()
    if reader.ReadFile(path) != IFSelect_RetDone:
        print("  problem: STEPControl_Reader could not read the file")
        return 1
    roots = reader.TransferRoots()
    shape = reader.OneShape()
    solids, shells = count(shape, TopAbs_SOLID), count(shape, TopAbs_SHELL)
    faces, edges = unique(shape, TopAbs_FACE), unique(shape, TopAbs_EDGE)
    valid = BRepCheck_Analyzer(shape).IsValid()
    shell = first(shape, TopAbs_SHELL)
    closed = shell is not None and BRep_Tool.IsClosed_s(TopoDS.Shell(shell))
    free = free_edges(shape)
    props = GProp_GProps()
    BRepGProp.VolumeProperties_s(shape, props, 1e-9)
    volume = props.Mass()
    mesh = trimesh.load_mesh(stl, process=True)
    diff = (volume - mesh.volume) / mesh.volume
    print(
        f"OCP: roots={roots} solids={solids} shells={shells} faces={faces} edges={edges} "
        f"valid={valid} closed={closed} free_edges={free} volume={volume:.4f} "
        f"stl_volume={mesh.volume:.4f} diff={100 * diff:+.1e} %"
    )
    surfaces, bore = surface_census(shape)
    curves, tolerance = curve_census(shape)
    radii = ",".join(sorted({f"{r:.4f}" for r in bore})) or "none"
    print(
        "OCP faces by surface: "
        + " ".join(f"{k}={v}" for k, v in surfaces.items())
        + "; edges by curve: "
        + " ".join(f"{k}={v}" for k, v in curves.items())
        + f"; bore cylinder faces={len(bore)} radius={radii}; largest edge tolerance={tolerance:.1e} mm"
    )
    if report is not None and os.path.exists(report):
        walls = wall_deviations(shape, report)
        worst = max((w[1] for w in walls), default=0.0)
        offsets = ",".join(sorted({f"{w[0]:.4f}" for w in walls}))
        print(
            f"OCP profile walls from the outline: {len(walls)} walls measured "
            f"({sum(w[2] for w in walls)} points, offsets {offsets or 'none'} mm), "
            f"largest deviation {worst:.2e} mm"
        )
        if not walls:
            problems.append("no profile wall is an offset of the report's outline")
        if worst > 0.005:
            problems.append(f"a profile wall lies {worst:.2e} mm from its offset of the outline (more than 0.005 mm)")
    if expected is not None:
        rel = (volume - expected) / expected
        print(f"OCP volume against the independent figure {expected:.4f}: {100 * rel:+.1e} %")
        if abs(rel) > 1e-4:
            problems.append(f"volume {volume:.4f} differs from {expected:.4f} by more than 0.01 %")
    if not bore:
        problems.append("no exact bore: no vertical cylinder facing its axis over the whole height")
    if solids != 1 or shells != 1:
        problems.append(f"{solids} solids, {shells} shells (one of each expected)")
    if not valid:
        problems.append("BRepCheck_Analyzer: not valid")
    if not closed or free:
        problems.append(f"shell not closed ({free} free edges)")
    if volume <= 0:
        problems.append("volume not positive: faces point inward")
    if abs(diff) > 1e-4:
        problems.append(f"volume {volume:.4f} differs from the STL's {mesh.volume:.4f} by more than 0.01 %")
    for p in problems:
        print(f"  problem: {p}")
    return 1 if problems else 0


if __name__ == "__main__":
    args = sys.argv[1:]
    expected = None
    report = None
    if "--volume" in args:
        k = args.index("--volume")
        expected = float(args[k + 1])
        del args[k : k + 2]
    if "--report" in args:
        k = args.index("--report")
        report = args[k + 1]
        del args[k : k + 2]
    step = args[0]
    stl = args[1] if len(args) > 1 else os.path.splitext(step)[0] + ".stl"
    if report is None:
        report = os.path.join(os.path.dirname(step), "report.json")
    sys.exit(main(step, stl, report, expected))
