#!/usr/bin/env bash
# Runs real-world validators on pulleygen's outputs. Usage: scripts/validate.sh FILE|DIR...
# (folders are searched for *.stl, *.dxf, *.svg, *.3mf and *.step). Exits 1 when any check fails,
# 2 when a validator is missing (scripts/install-validators.sh installs them).
#   STL: admesh (its report parsed: it always exits 0), prusa-slicer --info (manifold = yes, no
#        open or reversed edges), a prusa-slicer slice to G-code with support material off
#        (--no-support-material, checked in the G-code's settings), trimesh/numpy-stl (check_stl.py).
#   DXF: strict ezdxf read + audit with no errors and no fixes, R2000+, $INSUNITS = 4, closed
#        cut contours that neither touch nor repeat (check_dxf.py); `ezdxf draw` to FILE.png.
#   SVG: xmllint, rsvg-convert to FILE.png at 254 dpi (10 px per mm).
#   cut SVG (*-cut.svg): as SVG, then its size: width/height in mm equal to the viewBox (1 unit =
#        1 mm) and the 254 dpi PNG's pixel size equal to 10 × the mm size (±1 px).
#   3MF: the package's model in millimetres with a named object (python zipfile), prusa-slicer
#        --info (manifold = yes, one part, no repairs) and a slice to G-code.
#   STEP: OpenCascade (cadquery-ocp, check_step.py): STEPControl_Reader reads one solid,
#        BRepCheck_Analyzer valid, shell closed with no free edges, volume within 0.01 % of the
#        STL's beside it (trimesh), profile walls within 0.005 mm of their offsets of the
#        report.json outline beside it (points projected on the B-spline faces).
set -u
here=$(cd "$(dirname "$0")" && pwd)

for tool in admesh prusa-slicer python3 xmllint rsvg-convert freecadcmd; do
  command -v "$tool" >/dev/null || { echo "validate: $tool not found: run scripts/install-validators.sh" >&2; exit 2; }
done
python3 -c "import ezdxf, trimesh, scipy, stl, OCP" 2>/dev/null ||
  { echo "validate: python modules missing: run scripts/install-validators.sh" >&2; exit 2; }

files=()
for arg in "$@"; do
  if [[ -d $arg ]]; then
    while IFS= read -r f; do files+=("$f"); done < <(find "$arg" -type f \( -name '*.stl' -o -name '*.dxf' -o -name '*.svg' -o -name '*.3mf' -o -name '*.step' \) | sort)
  elif [[ -f $arg ]]; then
    files+=("$arg")
  else
    echo "validate: no such file or folder: $arg" >&2
    exit 2
  fi
done
((${#files[@]})) || { echo "validate: no STL, DXF, SVG, 3MF or STEP files in: $*" >&2; exit 2; }

failed=()
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() { echo "  FAIL: $*"; }

check_stl() {
  local f=$1 out
  out=$(admesh "$f" 2>&1)
  local facets parts disc repairs
  facets=$(awk -F: '/^Number of facets/ {split($2, a, " "); print a[1]}' <<<"$out")
  parts=$(awk '/^Number of parts/ {print $5}' <<<"$out")
  disc=$(awk '/^Total disconnected facets/ {print $5}' <<<"$out")
  repairs=$(grep -E '^(Degenerate facets|Edges fixed|Facets removed|Facets added|Facets reversed|Backwards edges|Normals fixed)' <<<"$out" |
    awk -F: '{split($2, a, " "); s += a[1]} END {print s + 0}')
  echo "  admesh: facets=$facets parts=$parts disconnected=$disc repairs=$repairs"
  [[ -n $facets && $disc == 0 && $repairs == 0 && $parts == 1 ]] || fail "admesh: disconnected=$disc repairs=$repairs parts=$parts"

  out=$(prusa-slicer --loglevel 1 --info "$f" 2>&1)
  echo "  prusa-slicer --info: $(grep -E '^(manifold|open_edges|facets_reversed|backwards_edges|number_of_parts|volume)' <<<"$out" | tr -s ' ' | tr '\n' ' ')"
  grep -q '^manifold = yes' <<<"$out" || fail "prusa-slicer: not manifold"
  ! grep -qE '^(open_edges|facets_reversed|backwards_edges|degenerate_facets)' <<<"$out" || fail "prusa-slicer: repairs needed"

  local gcode="$work/$(basename "${f%.stl}").gcode"
  if prusa-slicer --loglevel 1 --no-support-material --export-gcode -o "$gcode" "$f" >"$work/slice.log" 2>&1 && [[ -s $gcode ]]; then
    grep -q '^; support_material = 0' "$gcode" || fail "prusa-slicer: the slice has support material on"
    echo "  prusa-slicer slice (supports off): $(grep -c '^;LAYER_CHANGE' "$gcode") layers, $(grep -c '^G1' "$gcode") G1 moves, $(grep -c '^;TYPE:Overhang perimeter' "$gcode") overhang-perimeter runs"
  else
    fail "prusa-slicer: slicing failed ($(tail -1 "$work/slice.log"))"
  fi

  python3 "$here/check_stl.py" "$f" | sed 's/^/  /'
  ((PIPESTATUS[0] == 0)) || fail "trimesh/numpy-stl"
}

check_dxf() {
  local f=$1
  python3 "$here/check_dxf.py" "$f" | sed 's/^/  /'
  ((PIPESTATUS[0] == 0)) || fail "ezdxf checks"
  if ezdxf draw -f -o "$f.png" "$f" >"$work/draw.log" 2>&1 && [[ -s $f.png ]]; then
    echo "  ezdxf draw: $f.png"
  else
    fail "ezdxf draw ($(tail -1 "$work/draw.log"))"
  fi
}

check_svg() {
  local f=$1
  xmllint --noout "$f" 2>&1 | sed 's/^/  /'
  ((PIPESTATUS[0] == 0)) || fail "xmllint"
  if rsvg-convert --dpi-x 254 --dpi-y 254 -o "$f.png" "$f" 2>"$work/rsvg.log" && [[ -s $f.png ]]; then
    echo "  rsvg-convert: $f.png"
  else
    fail "rsvg-convert ($(tail -1 "$work/rsvg.log"))"
  fi
}

check_cut_svg() {
  local f=$1 out
  out=$(python3 - "$f" "$f.png" <<'PY'
import re, struct, sys
svg, png = open(sys.argv[1], encoding="utf-8").read(), open(sys.argv[2], "rb").read(24)
root = re.search(r"<svg\b[^>]*>", svg).group(0)
attr = lambda k: re.search(k + r'="([^"]*)"', root).group(1)
w, h = (float(attr(k).removesuffix("mm")) for k in ("width", "height"))
vb = [float(v) for v in attr("viewBox").split()]
px = struct.unpack(">II", png[16:24])
ok = attr("width").endswith("mm") and vb == [0, 0, w, h] and all(abs(p - 10 * m) <= 1 for p, m in zip(px, (w, h)))
print(f"{'ok' if ok else 'BAD'}: {w} x {h} mm, viewBox {vb}, {px[0]} x {px[1]} px at 254 dpi")
sys.exit(0 if ok else 1)
PY
)
  local rc=$?
  echo "  cut size: $out"
  ((rc == 0)) || fail "cut SVG is not 1:1 in mm"
}

check_3mf() {
  local f=$1 out
  out=$(python3 - "$f" <<'PY'
import re, sys, zipfile
z = zipfile.ZipFile(sys.argv[1])
names = z.namelist()
model = z.read("3D/3dmodel.model").decode("utf-8")
unit = re.search(r'<model\b[^>]*\bunit="([^"]*)"', model)
name = re.search(r'<object\b[^>]*\bname="([^"]*)"', model)
ok = "[Content_Types].xml" in names and "_rels/.rels" in names and unit and unit.group(1) == "millimeter" and name
print(f"{'ok' if ok else 'BAD'}: parts {names}, unit {unit and unit.group(1)}, object {name and name.group(1)}")
sys.exit(0 if ok else 1)
PY
)
  local rc=$?
  echo "  package: $out"
  ((rc == 0)) || fail "3MF package"
  out=$(prusa-slicer --loglevel 1 --info "$f" 2>&1)
  echo "  prusa-slicer --info: $(grep -E '^(manifold|open_edges|facets_reversed|backwards_edges|number_of_parts|volume)' <<<"$out" | tr -s ' ' | tr '\n' ' ')"
  grep -q '^manifold = yes' <<<"$out" || fail "prusa-slicer: not manifold"
  grep -qE '^number_of_parts = +1$' <<<"$out" || fail "prusa-slicer: not one part"
  ! grep -qE '^(open_edges|facets_reversed|backwards_edges|degenerate_facets)' <<<"$out" || fail "prusa-slicer: repairs needed"
  local gcode="$work/$(basename "${f%.3mf}")-3mf.gcode"
  if prusa-slicer --loglevel 1 --export-gcode -o "$gcode" "$f" >"$work/slice.log" 2>&1 && [[ -s $gcode ]]; then
    echo "  prusa-slicer slice: $(grep -c '^;LAYER_CHANGE' "$gcode") layers, $(grep -c '^G1' "$gcode") G1 moves"
  else
    fail "prusa-slicer: slicing failed ($(tail -1 "$work/slice.log"))"
  fi
}

check_step() {
  local f=$1 stl="${1%.step}.stl"
  [[ -f $stl ]] || { fail "no STL beside it ($stl) to compare the volume with"; return; }
  python3 "$here/check_step.py" "$f" "$stl" | sed 's/^/  /'
  ((PIPESTATUS[0] == 0)) || fail "OpenCascade checks"
  local out
  out=$(STEP_FILES="$f" freecadcmd "$here/check_step_freecad.py" 2>&1)
  grep '^FreeCAD: ' <<<"$out" | sed 's/^/  /'
  grep -q '^freecad: PASS$' <<<"$out" || fail "FreeCAD reads no valid closed solid ($(tail -1 <<<"$out"))"
}

# One file's checks; `fail` lines go to its log like the rest (run in a subshell of its own).
check_one() {
  current=$1
  echo "=== $current"
  case "$current" in
    *.stl) check_stl "$current" ;;
    *.dxf) check_dxf "$current" ;;
    *-cut.svg) check_svg "$current"; check_cut_svg "$current" ;;
    *.svg) check_svg "$current" ;;
    *.3mf) check_3mf "$current" ;;
    *.step) check_step "$current" ;;
  esac
}

# The files are checked VALIDATE_JOBS at a time (default: one per core), each in a scratch
# folder of its own; their reports are printed in the files' order.
top=$work
jobs_max=${VALIDATE_JOBS:-$(nproc)}
for i in "${!files[@]}"; do
  while (($(jobs -rp | wc -l) >= jobs_max)); do wait -n; done
  (work="$top/$i" && mkdir -p "$work" && check_one "${files[$i]}") >"$top/$i.log" 2>&1 &
done
wait
for i in "${!files[@]}"; do
  cat "$top/$i.log"
  while IFS= read -r line; do
    failed+=("${files[$i]}: ${line#  FAIL: }")
  done < <(grep '^  FAIL: ' "$top/$i.log")
done

echo "=== ${#files[@]} files checked"
if ((${#failed[@]})); then
  printf 'FAIL: %s\n' "${failed[@]}"
  exit 1
fi
echo "PASS"
