"""STEP check with OpenCascade (cadquery-ocp): one valid closed solid with the STL's volume.

Usage: check_step.py FILE.step [FILE.stl]
Reads the file with STEPControl_Reader and checks: the read succeeds, the shape holds exactly
one solid (and one shell), BRepCheck_Analyzer finds it valid, its shell is closed
(BRep_Tool.IsClosed_s) with no free edges (ShapeAnalysis_FreeBounds), and its volume
(BRepGProp.VolumeProperties_s) is positive and within 0.5 % of the STL's next to it (the same
name with .stl, or the second argument; its volume from trimesh). Prints the figures and exits
non-zero on any failure.
"""
import os
import sys

import trimesh
from OCP.BRep import BRep_Tool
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


def main(path, stl):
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
    BRepGProp.VolumeProperties_s(shape, props)
    volume = props.Mass()
    mesh = trimesh.load_mesh(stl, process=True)
    diff = (volume - mesh.volume) / mesh.volume
    print(
        f"OCP: roots={roots} solids={solids} shells={shells} faces={faces} edges={edges} "
        f"valid={valid} closed={closed} free_edges={free} volume={volume:.4f} "
        f"stl_volume={mesh.volume:.4f} diff={100 * diff:+.1e} %"
    )
    if solids != 1 or shells != 1:
        problems.append(f"{solids} solids, {shells} shells (one of each expected)")
    if not valid:
        problems.append("BRepCheck_Analyzer: not valid")
    if not closed or free:
        problems.append(f"shell not closed ({free} free edges)")
    if volume <= 0:
        problems.append("volume not positive: faces point inward")
    if abs(diff) > 0.005:
        problems.append(f"volume {volume:.4f} differs from the STL's {mesh.volume:.4f} by more than 0.5 %")
    for p in problems:
        print(f"  problem: {p}")
    return 1 if problems else 0


if __name__ == "__main__":
    step = sys.argv[1]
    stl = sys.argv[2] if len(sys.argv) > 2 else os.path.splitext(step)[0] + ".stl"
    sys.exit(main(step, stl))
