#!/usr/bin/env bash
# The main job on built-in defaults: install, build, run the built-in baseline impact study
# (source ch. 8: pectoral region, 8.636 mm rigid sphere, skin-average, masses 1-40 g) in
# threshold mode — per mass, the velocity at which the skin opens, to 1 m/s — and write its
# report (out/quickstart/report.md with thresholds, injury response and plots). About 2 min
# on 2 cores after the build. Running it again reuses the finished cases
# (out/quickstart/results.sqlite).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/quickstart}

bash scripts/install-deps.sh
cmake --preset release > /dev/null
cmake --build --preset release
bin=build/release/apps/dermadyn
mkdir -p "$out"
"$bin" new study > "$out/study.yaml"
"$bin" study "$out/study.yaml" --out "$out"
"$bin" report "$out"
sed -n '/^## Failure thresholds/,/^!\[/p' "$out/report.md"
