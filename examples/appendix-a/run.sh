#!/usr/bin/env bash
# Appendix A of the source, reproduced: single-element verification of the three skin sets
# against the material-point driver, and the dogbone mesh study at 3, 2, 1 and 0.5 mm (180 /s).
# Prints the failure stretch per case and writes out/appendix-a/appendix-a.png.
# Usage: bash examples/appendix-a/run.sh   (after scripts/quickstart.sh has built dermadyn)
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=build/release/apps/dermadyn
out=out/appendix-a
mkdir -p "$out"
for set in average upper lower; do
  "$bin" run "examples/appendix-a/single-element-$set.yaml" --out "$out/single-element-$set"
  "$bin" point --material "skin-$set" --rate-per-s 180 --stretch 1.7 --out "$out/point-$set.csv"
done
for h in 3 2 1 0.5; do
  "$bin" run "examples/appendix-a/dogbone-${h}mm.yaml" --out "$out/dogbone-${h}mm"
done
/usr/bin/python3 scripts/plot_cases.py --out "$out/appendix-a.png" \
  --point "$out"/point-{average,upper,lower}.csv \
  --single "$out"/single-element-{average,upper,lower} \
  --dogbone "$out"/dogbone-{3,2,1,0.5}mm
