#!/usr/bin/env bash
# Material-point studies a skin-modelling lab runs first, on the built-in sets:
#  - rate dependence: uniaxial tension at the source's 1, 75 and 180 /s (ch. 3 table 4 rates);
#  - Poisson ratio sensitivity of the compression-term set (0.495, 0.435, 0.3, 0.1), with the
#    stretch where Drucker stability is lost printed by the driver;
#  - the reference linear-viscoelastic skin against the QLV skin at 180 /s.
# Usage: bash examples/point-studies.sh [OUT_DIR]   (after scripts/quickstart.sh has built)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/point-studies}
bin=build/release/apps/dermadyn
mkdir -p "$out"
for rate in 1 75 180; do
  "$bin" point --material skin-average --rate-per-s "$rate" --out "$out/rate-$rate.csv"
done
for nu in 0.495 0.435 0.3 0.1; do
  "$bin" point --material skin-average-c --poisson "$nu" --stretch 1.5 --out "$out/nu-$nu.csv" || true
done
"$bin" point --material examples/materials/skin-average-lve.yaml --stretch 1.6 --out "$out/lve.csv"
/usr/bin/python3 scripts/plot_point.py --out "$out" \
  --tension "$out"/rate-{1,75,180}.csv "$out/lve.csv"
