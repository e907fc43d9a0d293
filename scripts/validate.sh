#!/usr/bin/env bash
# Runs real-world validators on pulleygen's outputs. Usage: scripts/validate.sh FILE|DIR...
# (folders are searched for *.stl, *.dxf and *.svg). Exits 1 when any check fails, 2 when a
# validator is missing (scripts/install-validators.sh installs them).
#   STL: admesh (its report parsed: it always exits 0), prusa-slicer --info (manifold = yes, no
#        open or reversed edges), a prusa-slicer slice to G-code with support material off
#        (--no-support-material, checked in the G-code's settings), trimesh/numpy-stl (check_stl.py).
#   DXF: strict ezdxf read + audit with no errors and no fixes, R2000+, $INSUNITS = 4, closed
#        cut contours that neither touch nor repeat (check_dxf.py); `ezdxf draw` to FILE.png.
#   SVG: xmllint, rsvg-convert to FILE.png at 254 dpi (10 px per mm).
set -u
here=$(cd "$(dirname "$0")" && pwd)

for tool in admesh prusa-slicer python3 xmllint rsvg-convert; do
  command -v "$tool" >/dev/null || { echo "validate: $tool not found: run scripts/install-validators.sh" >&2; exit 2; }
done
python3 -c "import ezdxf, trimesh, scipy, stl" 2>/dev/null ||
  { echo "validate: python modules missing: run scripts/install-validators.sh" >&2; exit 2; }

files=()
for arg in "$@"; do
  if [[ -d $arg ]]; then
    while IFS= read -r f; do files+=("$f"); done < <(find "$arg" -type f \( -name '*.stl' -o -name '*.dxf' -o -name '*.svg' \) | sort)
  elif [[ -f $arg ]]; then
    files+=("$arg")
  else
    echo "validate: no such file or folder: $arg" >&2
    exit 2
  fi
done
((${#files[@]})) || { echo "validate: no STL, DXF or SVG files in: $*" >&2; exit 2; }

failed=()
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() { echo "  FAIL: $*"; failed+=("$current: $*"); }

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

for current in "${files[@]}"; do
  echo "=== $current"
  case "$current" in
    *.stl) check_stl "$current" ;;
    *.dxf) check_dxf "$current" ;;
    *.svg) check_svg "$current" ;;
  esac
done

echo "=== ${#files[@]} files checked"
if ((${#failed[@]})); then
  printf 'FAIL: %s\n' "${failed[@]}"
  exit 1
fi
echo "PASS"
