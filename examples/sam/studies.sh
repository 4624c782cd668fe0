#!/usr/bin/env bash
# The source's model studies on the 11 m/s pectoral validation impact: model radius 20, 40, 60,
# 80 mm and skin-impactor friction 0.1 vs 1.9. Edge stretch, peak force and skin displacement
# per run in out/sam/studies.md (+ .png).
#   bash examples/sam/studies.sh           full meshes
#   bash examples/sam/studies.sh --quick   2 mm meshes
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=build/release/apps/dermadyn
out=out/sam/studies
mesh=()
if [[ "${1:-}" == "--quick" ]]; then
  mesh=(mesh_size_mm=2 coarse_size_mm=6)
fi
mkdir -p "$out"
runs=()
for case in "radius-20 model_radius_mm=20" "radius-40 model_radius_mm=40" \
  "radius-60 model_radius_mm=60" "radius-80 model_radius_mm=80" \
  "friction-1.9 friction=1.9"; do
  set -- $case
  name=$1
  shift
  "$bin" new sam-impact field_interval_ms=0 velocity_m_s=11 "$@" "${mesh[@]}" > "$out/$name.yaml"
  "$bin" run "$out/$name.yaml" --out "$out/$name"
  runs+=("$out/$name")
done
/usr/bin/python3 scripts/plot_sam.py --out out/sam/studies "${runs[@]}"
cat out/sam/studies.md
