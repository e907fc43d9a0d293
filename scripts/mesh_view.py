"""What scripts/render_stl.py and scripts/render_step.py share: facet normals, back-face culling
and a 3-D axes framed on a box at equal scale (matplotlib has no depth buffer, so the faces
turned away from the eye are dropped rather than drawn behind)."""
import numpy as np

LIGHT = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])


def unit_normals(tris):
    """The unit normal of each triangle (n × 3 × 3 array), by the right-hand rule."""
    normals = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    return normals / (np.linalg.norm(normals, axis=1, keepdims=True) + 1e-12)


def facing(normals, elev, azim):
    """True for the triangles that face an eye at elevation `elev` and azimuth `azim` (degrees)."""
    e, a = np.radians(elev), np.radians(azim)
    eye = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    return normals @ eye > 0


def frame(ax, lo, hi, elev, azim, zlabel="z (mm)"):
    """Frames `ax` on the box [lo, hi] as a cube (equal scale), seen from (elev, azim)."""
    centre, half = (lo + hi) / 2, (hi - lo).max() / 2
    for set_lim, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
        set_lim(c - half, c + half)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=elev, azim=azim)
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_zlabel(zlabel)
