#!/usr/bin/env bash
# Every output of every config, made by one binary into one folder, so that two trees can be
# compared byte for byte (a refactor must not change a bit):
#
#   scripts/same-outputs.sh make BIN DIR [--search]   # DIR/{build,check,bad,robot,measured,search}
#   scripts/same-outputs.sh same DIR_A DIR_B           # lists the files that differ; exit 1 if any
#
# `make` runs: build of every pulley config (every format), check --json and check (text) of
# every pulley config, tolerance --json, the bad corpora's messages and exit codes, the robots,
# a simulated bench run and its measured comparison, and with --search every search spec of
# configs/ (the 38 of configs/range/ included: about 20 minutes on two cores).
set -euo pipefail

make_outputs() {
  local bin=$1 dir=$2 search=${3:-}
  rm -rf "$dir" && mkdir -p "$dir"/{build,check,bad,robot,measured,search}
  local cfg name
  for cfg in configs/*.yaml; do
    case "$cfg" in *search*|*/robot-*) continue ;; esac
    name=$(basename "$cfg" .yaml)
    "$bin" build "$cfg" -o "$dir/build" >"$dir/build/$name.stdout" 2>&1 || echo "exit $?" >>"$dir/build/$name.stdout"
    "$bin" check "$cfg" --json >"$dir/check/$name.json" 2>&1 || true
    "$bin" check "$cfg" >"$dir/check/$name.txt" 2>&1 || echo "exit $?" >>"$dir/check/$name.txt"
    "$bin" tolerance "$cfg" --json >"$dir/check/$name.tolerance.json" 2>&1 || true
  done
  for cfg in tests/bad/*.yaml tests/bad-guides/*.yaml; do
    name=$(echo "$cfg" | tr '/' '_')
    "$bin" check "$cfg" >"$dir/bad/$name.txt" 2>&1 || echo "exit $?" >>"$dir/bad/$name.txt"
  done
  for cfg in tests/bad-search/*.yaml; do
    name=$(echo "$cfg" | tr '/' '_')
    "$bin" optimize "$cfg" -o "$dir/bad/out" >"$dir/bad/$name.txt" 2>&1 || echo "exit $?" >>"$dir/bad/$name.txt"
  done
  for cfg in tests/bad-robot/*.yaml; do
    name=$(echo "$cfg" | tr '/' '_')
    "$bin" robot "$cfg" -o "$dir/bad/out" >"$dir/bad/$name.txt" 2>&1 || echo "exit $?" >>"$dir/bad/$name.txt"
  done
  rm -rf "$dir/bad/out"
  for cfg in configs/robot-*.yaml; do
    "$bin" robot "$cfg" -o "$dir/robot" >"$dir/robot/$(basename "$cfg" .yaml).stdout" 2>&1
  done
  "$bin" simulate-run configs/optimal.yaml --perturb 'pin_f=+0.2,-0.1;phase=0.3;backlash=0.4' \
    --noise 0.005 --seed 7 -o "$dir/measured/run.csv" >"$dir/measured/simulate.stdout" 2>&1
  "$bin" measured configs/optimal.yaml "$dir/measured/run.csv" -o "$dir/measured" \
    --fit pin_f,phase,backlash,length_offset >"$dir/measured/measured.stdout" 2>&1
  if [ "$search" = --search ]; then
    for cfg in configs/*search*.yaml configs/range/*.yaml; do
      name=$(echo "$cfg" | tr '/' '_')
      "$bin" optimize "$cfg" -o "$dir/search" >"$dir/search/$name.stdout" 2>&1 || echo "exit $?" >>"$dir/search/$name.stdout"
    done
  fi
}

case "${1:-}" in
  make)
    # Made in one fixed folder, so that messages naming their paths are the same from any tree.
    work=target/same-outputs/work
    make_outputs "$(realpath "$2")" "$work" "${4:-}"
    rm -rf "$3" && mkdir -p "$(dirname "$3")" && mv "$work" "$3" ;;
  same)
    diff -rq "$2" "$3" && { echo "same: every file byte-identical"; exit 0; }
    exit 1 ;;
  *) echo "usage: $0 make BIN DIR [--search] | same DIR_A DIR_B" >&2; exit 2 ;;
esac
