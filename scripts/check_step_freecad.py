"""FreeCAD's reading of pulleygen's STEP files, run by `freecadcmd` (scripts/validate.sh).

Usage: STEP_FILES=A.step[:B.step...] freecadcmd scripts/check_step_freecad.py

freecadcmd runs a script without passing it arguments, so the files come in STEP_FILES. Each must
read as one solid that FreeCAD finds valid (Shape.isValid) and closed. The volume printed is
FreeCAD's Shape.Volume: OpenCascade's volume integral at its default Gauss order, which on the
B-spline walls is coarser (up to 0.1 %) than check_step.py's adaptive one (eps 1e-9), the figure
that is compared with the STL's. Prints "freecad: PASS" or "freecad: FAIL" last.
"""
import os

import Part

ok = True
for path in os.environ["STEP_FILES"].split(":"):
    shape = Part.Shape()
    shape.read(path)
    solids = shape.Solids
    closed = bool(solids) and all(s.isClosed() for s in solids)
    valid = shape.isValid()
    print(
        f"FreeCAD: solids={len(solids)} faces={len(shape.Faces)} valid={valid} closed={closed} "
        f"volume={shape.Volume:.4f} (default integration order)"
    )
    ok = ok and len(solids) == 1 and valid and closed
print("freecad:", "PASS" if ok else "FAIL")
