"""Strict DXF check with ezdxf for pulleygen's laser-cutting plates.

Usage: check_dxf.py FILE.dxf
Loads with the strict reader (not the recovering one), runs the audit and requires no errors
and no fixes, R2000 or later, $INSUNITS = 4 (mm), layers CUT and ENGRAVE only, every cut a
closed LWPOLYLINE or a CIRCLE, no zero-length segment, no duplicate contour and no two cut
contours that touch or cross. Exits non-zero on any problem.
"""
import collections
import itertools
import sys

import ezdxf
import numpy as np
from ezdxf import bbox, path as ezpath

CUT_TYPES = {"LWPOLYLINE", "CIRCLE"}
ENGRAVE_TYPES = {"LINE", "TEXT"}


def flattened(e):
    """Vertices of a closed cut contour, flattened to 1 µm."""
    p = ezpath.make_path(e)
    pts = np.array([(v.x, v.y) for v in p.flattening(distance=0.001)])
    if len(pts) > 1 and np.allclose(pts[0], pts[-1]):
        pts = pts[:-1]
    return pts


def segments_cross(a, b):
    """Whether any edge of closed polygon a meets any edge of closed polygon b."""
    p, r = a, np.roll(a, -1, axis=0) - a
    q, s = b, np.roll(b, -1, axis=0) - b
    for i in range(0, len(p), 256):
        pi, ri = p[i : i + 256, None, :], r[i : i + 256, None, :]
        den = ri[..., 0] * s[None, :, 1] - ri[..., 1] * s[None, :, 0]
        qp = q[None, :, :] - pi
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (qp[..., 0] * s[None, :, 1] - qp[..., 1] * s[None, :, 0]) / den
            u = (qp[..., 0] * ri[..., 1] - qp[..., 1] * ri[..., 0]) / den
        hit = (den != 0) & (t >= 0) & (t <= 1) & (u >= 0) & (u <= 1)
        if hit.any():
            return True
    return False


def main(path):
    problems = []
    try:
        doc = ezdxf.readfile(path)  # strict: raises DXFStructureError on broken files
    except Exception as exc:  # noqa: BLE001 - any failure to read is the finding
        print(f"{path}: cannot be read strictly: {exc}")
        return 1
    aud = doc.audit()
    units = doc.header.get("$INSUNITS")
    print(
        f"{path}: dxfversion={doc.dxfversion} INSUNITS={units} "
        f"MEASUREMENT={doc.header.get('$MEASUREMENT')} audit errors={len(aud.errors)} "
        f"fixes={len(aud.fixes)}"
    )
    for e in list(aud.errors) + list(aud.fixes):
        problems.append(f"audit: {e.message}")
    if doc.dxfversion < "AC1015":
        problems.append(f"version {doc.dxfversion} is older than R2000 (AC1015)")
    if units != 4:
        problems.append(f"$INSUNITS = {units}, not 4 (mm)")
    for name in ("CUT", "ENGRAVE"):
        if name not in doc.layers:
            problems.append(f"no layer {name}")
    msp = doc.modelspace()
    counts = collections.Counter((e.dxftype(), e.dxf.layer) for e in msp)
    print(f"  entities: {dict(sorted(counts.items()))}")
    contours = []
    for e in msp:
        kind, layer = e.dxftype(), e.dxf.layer
        if layer == "CUT" and kind not in CUT_TYPES:
            problems.append(f"{kind} on CUT")
        elif layer == "ENGRAVE" and kind not in ENGRAVE_TYPES:
            problems.append(f"{kind} on ENGRAVE")
        elif layer not in ("CUT", "ENGRAVE"):
            problems.append(f"{kind} on layer {layer}")
        if layer != "CUT":
            continue
        if kind == "LWPOLYLINE":
            if not e.closed:
                problems.append("open LWPOLYLINE on CUT")
            pts = np.array([(x, y) for x, y, *_ in e.get_points("xy")])
            steps = np.linalg.norm(np.roll(pts, -1, axis=0) - pts, axis=1)
            if (steps < 1e-6).any():
                problems.append(f"LWPOLYLINE with {(steps < 1e-6).sum()} zero-length segments")
        elif kind == "CIRCLE" and e.dxf.radius <= 0:
            problems.append("CIRCLE with no radius")
        contours.append(flattened(e))
    keys = [tuple(np.round(np.sort(c, axis=0), 6).ravel()) for c in contours]
    if len(set(keys)) != len(keys):
        problems.append("duplicate cut contours")
    boxes = [(c.min(axis=0), c.max(axis=0)) for c in contours]
    crossings = 0
    for i, j in itertools.combinations(range(len(contours)), 2):
        (alo, ahi), (blo, bhi) = boxes[i], boxes[j]
        if (alo > bhi).any() or (blo > ahi).any():
            continue
        if segments_cross(contours[i], contours[j]):
            crossings += 1
    if crossings:
        problems.append(f"{crossings} pairs of cut contours touch or cross")
    outer = sum(
        1
        for i, (lo, hi) in enumerate(boxes)
        if not any(
            j != i and (boxes[j][0] <= lo).all() and (boxes[j][1] >= hi).all()
            for j in range(len(boxes))
        )
    )
    ext = bbox.extents(msp)
    print(
        f"  cut contours: {len(contours)} ({outer} plates), crossings: {crossings}, "
        f"bbox: ({ext.extmin.x:.3f}, {ext.extmin.y:.3f}) .. ({ext.extmax.x:.3f}, {ext.extmax.y:.3f})"
    )
    for p in problems:
        print(f"  problem: {p}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
