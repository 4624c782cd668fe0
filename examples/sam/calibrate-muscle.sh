#!/usr/bin/env bash
# Muscle calibration by inverse FE (source ch. 7): `dermadyn fit muscle` on the sam-relaxation
# case. 1) alpha scanned over [3, 12] with mu from the material-point target (0.06 MPa at 50 %,
# 183 /s) towards the 500 N peak force; 2) the shipped built-in `muscle`: alpha 7 (judgement,
# docs/notes/tissue-parameters.md) with its mu from the point target. Add --full for the 1 mm
# mesh (the default uses 2 mm elements: mu does not depend on the mesh, only the reported force).
# Writes out/sam/calibration/{scan,alpha7}.yaml and their .runs/runs.csv.
set -uo pipefail
cd "$(dirname "$0")/../.."
bin=build/release/apps/dermadyn
out=out/sam/calibration
mkdir -p "$out"
mesh=(mesh_size_mm=2 coarse_size_mm=3)
[[ "${1:-}" == "--full" ]] && mesh=()
"$bin" new sam-relaxation "${mesh[@]}" > "$out/relaxation.yaml"
# Exit status 1 (with a warning) when 500 N is not bracketed: reported, not fatal here.
"$bin" fit muscle --case "$out/relaxation.yaml" --alpha-min 3 --alpha-max 12 --max-runs 4 \
  --out "$out/scan.yaml"
"$bin" fit muscle --case "$out/relaxation.yaml" --alpha-min 7 --alpha-max 7.0000001 \
  --max-runs 2 --out "$out/alpha7.yaml"
cat "$out/scan.yaml.runs/runs.csv" "$out/alpha7.yaml.runs/runs.csv"
