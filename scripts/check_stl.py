"""STL check with trimesh and numpy-stl: a single closed, consistently wound volume.

Usage: check_stl.py FILE.stl
Prints the figures and exits non-zero when the mesh is not one watertight volume, when any
face is degenerate, or when trimesh and numpy-stl disagree on the volume.
"""
import sys

import numpy as np
import trimesh
from stl import mesh as npstl


def main(path):
    problems = []
    with open(path, "rb") as f:
        head = f.read(84)
    if head[:5] == b"solid":
        problems.append("header starts with 'solid' (looks like ASCII STL)")
    count = int.from_bytes(head[80:84], "little")
    # process=True merges duplicate vertices, which is how the faces find their neighbours.
    m = trimesh.load_mesh(path, process=True)
    n = npstl.Mesh.from_file(path)
    vol, cog, _ = n.get_mass_properties()
    areas = m.area_faces
    print(
        f"trimesh: faces={len(m.faces)} verts={len(m.vertices)} watertight={m.is_watertight} "
        f"winding_consistent={m.is_winding_consistent} is_volume={m.is_volume} "
        f"volume={m.volume:.4f} euler={m.euler_number} bodies={m.body_count} "
        f"min_face_area={areas.min():.3e}"
    )
    print(f"numpy-stl: triangles={len(n.vectors)} volume={vol:.4f} closed={n.is_closed(exact=True)}")
    if count != len(n.vectors):
        problems.append(f"header says {count} triangles, file has {len(n.vectors)}")
    if not m.is_volume:
        problems.append("trimesh: not a volume (watertight, consistently wound, outward)")
    if m.body_count != 1:
        problems.append(f"{m.body_count} bodies")
    if m.volume <= 0:
        problems.append("negative volume: normals point inward")
    if len(m.faces) != len(n.vectors):
        problems.append("trimesh dropped faces while merging (degenerate or duplicate faces)")
    if areas.min() <= 0.0:
        problems.append("degenerate faces")
    if abs(vol - m.volume) > 1e-6 * abs(m.volume):
        problems.append(f"volumes disagree: numpy-stl {vol} vs trimesh {m.volume}")
    for p in problems:
        print(f"  problem: {p}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
