#!/usr/bin/env bash
# Installs the external validators scripts/validate.sh runs: admesh, prusa-slicer, xmllint,
# rsvg-convert and FreeCAD's freecadcmd (Debian packages) and ezdxf, matplotlib, trimesh (with
# scipy and networkx, which its topology checks import), numpy-stl and cadquery-ocp (OpenCascade's
# Python bindings, module OCP) (PyPI). Installs only what is missing.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
sudo=""
[[ $(id -u) -eq 0 ]] || sudo="sudo"

missing_apt=()
command -v admesh >/dev/null || missing_apt+=(admesh)
command -v prusa-slicer >/dev/null || missing_apt+=(prusa-slicer)
command -v xmllint >/dev/null || missing_apt+=(libxml2-utils)
command -v rsvg-convert >/dev/null || missing_apt+=(librsvg2-bin)
if ((${#missing_apt[@]})); then
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq "${missing_apt[@]}" >/dev/null
fi

# FreeCAD without its GUI or recommends: freecadcmd and the Part module (about a minute here).
if ! command -v freecadcmd >/dev/null; then
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends freecad-python3 >/dev/null
fi

missing_pip=()
for pair in ezdxf:ezdxf matplotlib:matplotlib trimesh:trimesh scipy:scipy networkx:networkx stl:numpy-stl OCP:cadquery-ocp; do
  python3 -c "import ${pair%%:*}" 2>/dev/null || missing_pip+=("${pair##*:}")
done
if ((${#missing_pip[@]})); then
  python3 -m pip install -q "${missing_pip[@]}"
fi
echo "validators: FreeCAD $(dpkg-query -W -f='${Version}' freecad-python3 2>/dev/null), admesh $(admesh --version 2>&1 | head -1 | awk '{print $NF}'), $(prusa-slicer --help 2>/dev/null | grep -m1 -o "PrusaSlicer-[0-9.a-z+-]*"), ezdxf $(python3 -c 'import ezdxf; print(ezdxf.__version__)'), trimesh $(python3 -c 'import trimesh; print(trimesh.__version__)'), OCP $(python3 -c 'import OCP; print(OCP.__version__)')"
