#!/usr/bin/env bash
# The impact study's speed figures (issue 7) on this machine, each run into a fresh folder:
# the baseline configuration's threshold search (6 masses; target under 5 min on 2 cores), its
# full matrix (180 cases; under 20 min) and, with --all, the six configurations' matrices
# (1080 cases; under 2 h). Prints dermadyn study's own line (cases, failures, wall seconds).
#
#   bash examples/study/speed.sh [--all] [OUT_DIR]     (after scripts/quickstart.sh has built)
set -euo pipefail
cd "$(dirname "$0")/../.."
all=false
if [ "${1:-}" = --all ]; then all=true; shift; fi
out=${1:-out/study-speed}
bin=build/release/apps/dermadyn
rm -rf "$out" && mkdir -p "$out"

run() { # NAME [key=value ...]
  local name=$1
  shift
  "$bin" new study "$@" > "$out/$name.yaml"
  printf '%s: ' "$name"
  "$bin" study "$out/$name.yaml" --out "$out/$name" 2> "$out/$name.log"
}
run baseline-threshold
run baseline-matrix mode=matrix
if $all; then
  run six-matrices configurations=all mode=matrix
fi
