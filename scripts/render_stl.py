#!/usr/bin/env python3
"""Renders an STL to PNG with matplotlib (shaded facets, no OpenGL needed), for docs/outputs.md.

Usage: scripts/render_stl.py PART.stl OUT.png [elevation_deg azimuth_deg]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from mpl_toolkits.mplot3d.art3d import Poly3DCollection
from stl import mesh

import mesh_view


def main():
    src, out = sys.argv[1], sys.argv[2]
    elev, azim = (float(sys.argv[3]), float(sys.argv[4])) if len(sys.argv) > 4 else (28.0, -60.0)
    m = mesh.Mesh.from_file(src)
    tris = m.vectors
    normals = mesh_view.unit_normals(tris)
    front = mesh_view.facing(normals, elev, azim)
    tris, normals = tris[front], normals[front]
    shade = 0.35 + 0.65 * np.clip(normals @ mesh_view.LIGHT, 0, 1)
    colours = np.column_stack([0.85 * shade, 0.45 * shade, 0.15 * shade, np.ones_like(shade)])
    fig = plt.figure(figsize=(8, 6), dpi=120)
    ax = fig.add_subplot(projection="3d")
    ax.add_collection3d(Poly3DCollection(tris, facecolors=colours, edgecolors=colours, linewidths=0.3))
    lo, hi = m.vectors.reshape(-1, 3).min(axis=0), m.vectors.reshape(-1, 3).max(axis=0)
    mesh_view.frame(ax, lo, hi, elev, azim, "z (mm), bed at 0")
    fig.tight_layout()
    fig.savefig(out)


if __name__ == "__main__":
    main()
