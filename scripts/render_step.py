#!/usr/bin/env python3
"""Renders a STEP file to PNG, each face coloured by its surface type, for docs/outputs.md.

Usage: scripts/render_step.py PART.step OUT.png [elevation_deg azimuth_deg]

Reads the file with OpenCascade (cadquery-ocp), tessellates every face (BRepMesh, 0.01 mm
deflection) and draws the triangles with matplotlib (back faces culled, flat shading): planes
grey, cylinders orange, any other surface blue. The left view is the whole part, the right one
the hub and its set-screw hole close up. The legend counts the faces of each type.
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from mpl_toolkits.mplot3d.art3d import Poly3DCollection
from OCP.BRep import BRep_Tool
from OCP.BRepAdaptor import BRepAdaptor_Surface
from OCP.BRepMesh import BRepMesh_IncrementalMesh
from OCP.GeomAbs import GeomAbs_Cylinder, GeomAbs_Plane
from OCP.IFSelect import IFSelect_RetDone
from OCP.STEPControl import STEPControl_Reader
from OCP.TopAbs import TopAbs_FACE, TopAbs_REVERSED
from OCP.TopExp import TopExp_Explorer
from OCP.TopLoc import TopLoc_Location
from OCP.TopoDS import TopoDS

import mesh_view

COLOURS = {"plane": (0.78, 0.78, 0.80), "cylinder": (0.95, 0.55, 0.15), "other": (0.25, 0.45, 0.85)}


def faces_by_type(path):
    """Triangles (n×3×3) and their surface type names, tessellated from the STEP's faces."""
    reader = STEPControl_Reader()
    if reader.ReadFile(path) != IFSelect_RetDone:
        sys.exit(f"cannot read {path}")
    reader.TransferRoots()
    shape = reader.OneShape()
    BRepMesh_IncrementalMesh(shape, 0.01, False, 0.2, True)
    tris, kinds, counts = [], [], {k: 0 for k in COLOURS}
    explorer = TopExp_Explorer(shape, TopAbs_FACE)
    while explorer.More():
        face = TopoDS.Face(explorer.Current())
        explorer.Next()
        kind = BRepAdaptor_Surface(face).GetType()
        name = "plane" if kind == GeomAbs_Plane else "cylinder" if kind == GeomAbs_Cylinder else "other"
        counts[name] += 1
        location = TopLoc_Location()
        triangulation = BRep_Tool.Triangulation_s(face, location)
        if triangulation is None:
            continue
        transform = location.Transformation()
        nodes = []
        for i in range(1, triangulation.NbNodes() + 1):
            p = triangulation.Node(i).Transformed(transform)
            nodes.append((p.X(), p.Y(), p.Z()))
        nodes = np.array(nodes)
        reverse = face.Orientation() == TopAbs_REVERSED
        for i in range(1, triangulation.NbTriangles() + 1):
            a, b, c = triangulation.Triangle(i).Get()
            if reverse:
                b, c = c, b
            tris.append(nodes[[a - 1, b - 1, c - 1]])
            kinds.append(name)
    return np.array(tris), kinds, counts


def draw(ax, tris, kinds, elev, azim, box):
    normals = mesh_view.unit_normals(tris)
    lo, hi = box
    inside = np.all((tris.min(axis=1) >= lo - 1e-9) & (tris.max(axis=1) <= hi + 1e-9), axis=1)
    keep = mesh_view.facing(normals, elev, azim) & inside
    shade = 0.45 + 0.55 * np.clip(normals[keep] @ mesh_view.LIGHT, 0, 1)
    base = np.array([COLOURS[k] for k, kept in zip(kinds, keep) if kept])
    colours = np.column_stack([base * shade[:, None], np.ones(len(shade))])
    ax.add_collection3d(Poly3DCollection(tris[keep], facecolors=colours, edgecolors=colours, linewidths=0.2))
    mesh_view.frame(ax, lo, hi, elev, azim)


def main():
    src, out = sys.argv[1], sys.argv[2]
    elev, azim = (float(sys.argv[3]), float(sys.argv[4])) if len(sys.argv) > 4 else (35.0, -60.0)
    tris, kinds, counts = faces_by_type(src)
    pts = tris.reshape(-1, 3)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    # The hub: the cylinders' footprint about the bore axis (the part's narrowest layer).
    cyl = np.array([t for t, k in zip(tris, kinds) if k == "cylinder"]).reshape(-1, 3)
    hub_lo, hub_hi = cyl.min(axis=0), cyl.max(axis=0)
    hub_lo[2] = max(hub_lo[2], hi[2] - (hub_hi[0] - hub_lo[0]))
    fig = plt.figure(figsize=(12, 6), dpi=110)
    whole = fig.add_subplot(1, 2, 1, projection="3d")
    draw(whole, tris, kinds, elev, azim, (lo, hi))
    whole.set_title("the whole part")
    hub = fig.add_subplot(1, 2, 2, projection="3d")
    draw(hub, tris, kinds, 12.0, 75.0, (hub_lo - 0.5, hub_hi + 0.5))
    hub.set_title("the hub: GT2 arcs, bore and set-screw hole")
    handles = [
        plt.Rectangle((0, 0), 1, 1, color=COLOURS[k], label=f"{k}: {counts[k]} faces") for k in COLOURS
    ]
    fig.legend(handles=handles, loc="lower center", ncol=3)
    fig.tight_layout(rect=(0, 0.06, 1, 0.96))
    fig.savefig(out)


if __name__ == "__main__":
    main()
