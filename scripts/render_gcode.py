#!/usr/bin/env python3
"""A slicer preview of a 3MF (or STL) for docs/outputs.md: PrusaSlicer's toolpaths of a few layers.

Usage: scripts/render_gcode.py PART.3mf OUT.png [z_mm ...]

Slices the file with `prusa-slicer --no-support-material --export-gcode` (its default print
profile), reads the extruding G1 moves of every layer (`;Z:` marks a layer, `;TYPE:` the
feature) and plots the layers nearest the heights asked for (by default: the first layer, the
groove bottom's middle, the flange under the hub, the hub's middle), one panel each, in mm, each
feature in its own colour (the skirt left out); each panel is zoomed to its own layer. The title gives the layer count and the supports setting read back
from the G-code.
"""
import os
import re
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.collections import LineCollection

COLOURS = {
    "External perimeter": "#e07b00",
    "Perimeter": "#f2c200",
    "Overhang perimeter": "#0050c8",
    "Internal infill": "#b03030",
    "Solid infill": "#a040a0",
    "Top solid infill": "#ff4060",
    "Bridge infill": "#4090ff",
    "Gap fill": "#ffffff",
    "Skirt/Brim": "#00a060",
}

MOVE = re.compile(r"^G1\b(.*)")
AXIS = re.compile(r"([XYZEF])(-?\d+\.?\d*)")


def slice_to_gcode(src, gcode):
    subprocess.run(
        ["prusa-slicer", "--loglevel", "1", "--no-support-material", "--export-gcode", "-o", gcode, src],
        check=True,
        capture_output=True,
    )


def layers(gcode):
    """{z: [(feature, (x0, y0), (x1, y1)), ...]} for every extruding move, and the settings read."""
    out, z, feature, x, y, e = {}, None, None, 0.0, 0.0, 0.0
    relative_e, settings = False, {}
    with open(gcode) as f:
        for line in f:
            if line.startswith(";Z:"):
                z = float(line[3:])
                out.setdefault(z, [])
            elif line.startswith(";TYPE:"):
                feature = line[6:].strip()
            elif line.startswith("M83"):
                relative_e = True
            elif line.startswith("; support_material = ") or line.startswith("; layer_height = "):
                key, value = line[2:].split(" = ", 1)
                settings[key] = value.strip()
            m = MOVE.match(line)
            if not m:
                continue
            axes = dict((k, float(v)) for k, v in AXIS.findall(m.group(1).split(";")[0]))
            nx, ny = axes.get("X", x), axes.get("Y", y)
            extruding = "E" in axes and (axes["E"] > 0 if relative_e else axes["E"] > e)
            if "E" in axes and not relative_e:
                e = axes["E"]
            if extruding and z is not None and (nx, ny) != (x, y):
                out[z].append((feature, (x, y), (nx, ny)))
            x, y = nx, ny
    return out, settings


def main():
    src, out = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as tmp:
        gcode = os.path.join(tmp, "part.gcode")
        slice_to_gcode(src, gcode)
        by_z, settings = layers(gcode)
    zs = sorted(by_z)
    top = zs[-1]
    wanted = [float(a) for a in sys.argv[3:]] or [zs[0], 0.38 * top, 0.66 * top, 0.85 * top]
    picked = [min(zs, key=lambda z: abs(z - w)) for w in wanted]
    fig, axes = plt.subplots(1, len(picked), figsize=(4.2 * len(picked), 4.6), dpi=110)
    seen = set()
    for ax, z in zip(axes, picked):
        moves = [m for m in by_z[z] if m[0] != "Skirt/Brim"] or by_z[z]
        xs = [p[0] for m in moves for p in m[1:]]
        ys = [p[1] for m in moves for p in m[1:]]
        lo, hi = (min(xs), min(ys)), (max(xs), max(ys))
        pad = 0.05 * max(hi[0] - lo[0], hi[1] - lo[1]) + 0.5
        for feature in sorted({m[0] for m in moves}, key=str):
            segs = [(a, b) for f, a, b in moves if f == feature]
            colour = COLOURS.get(feature, "#808080")
            ax.add_collection(LineCollection(segs, colors=colour, linewidths=0.6, label=feature))
            seen.add(feature)
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(lo[1] - pad, hi[1] + pad)
        ax.set_aspect("equal")
        ax.set_facecolor("#202020")
        ax.set_title(f"layer at z = {z:.2f} mm")
        ax.set_xlabel("x (mm, bed)")
    axes[0].set_ylabel("y (mm, bed)")
    handles = [plt.Line2D([], [], color=COLOURS.get(f, "#808080"), lw=2, label=f) for f in sorted(seen)]
    fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 5), fontsize=8)
    support = "off" if settings.get("support_material") == "0" else f"support_material = {settings.get('support_material')}"
    fig.suptitle(
        f"{os.path.basename(src)} sliced by PrusaSlicer: {len(zs)} layers, supports {support}"
    )
    fig.tight_layout(rect=(0, 0.08, 1, 0.95))
    fig.savefig(out)


if __name__ == "__main__":
    main()
