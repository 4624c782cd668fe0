#!/usr/bin/env bash
# Muscle calibration by inverse FE (source ch. 7), the way the built-in `muscle` was made:
# `dermadyn fit muscle` on the default sam-relaxation case (the modelled sample: 66 % travel at
# 200 /s, 1 mm mesh) with two targets at once — 0.06 MPa true stress at 50 % compression and
# 183 /s (Balaraman et al. 2006, material point, met exactly) and the tube test's ~500 N peak —
# keeping the one-term muscle's alpha 7 and fitting a second Ogden term of exponent -20 (the
# source's sharp stiffening past 50 %; docs/theory.md section 12). Then the one-term scan for
# comparison (alpha over [3, 12]: the peak force hardly moves with alpha). About 5 min on 2
# cores; --quick uses the 2 mm mesh (the moduli then fit that mesh, not the built-in's).
# Writes out/sam/calibration/{stiffening,scan}.yaml and their .runs/runs.csv.
set -uo pipefail
cd "$(dirname "$0")/../.."
bin=build/release/apps/dermadyn
out=out/sam/calibration
mkdir -p "$out"
mesh=()
[[ "${1:-}" == "--quick" ]] && mesh=(mesh_size_mm=2 coarse_size_mm=3)
"$bin" new sam-relaxation field_interval_ms=0 "${mesh[@]}" > "$out/relaxation.yaml"
"$bin" fit muscle --case "$out/relaxation.yaml" --start tests/data/muscle_one_term.yaml \
  --stiffening-alpha -20 --share-min 0.005 --share-max 0.05 --threads 2 \
  --out "$out/stiffening.yaml"
# Exit status 1 (with a warning) when 500 N is not bracketed: reported, not fatal here.
"$bin" fit muscle --case "$out/relaxation.yaml" --start tests/data/muscle_one_term.yaml \
  --alpha-min 3 --alpha-max 12 --max-runs 4 --threads 2 --out "$out/scan.yaml"
cat "$out/stiffening.yaml.runs/runs.csv" "$out/scan.yaml.runs/runs.csv"
