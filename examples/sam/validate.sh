#!/usr/bin/env bash
# Skin-adipose-muscle sub-system (source ch. 7): the relaxation test, the muscle Poisson-ratio
# check, and the two validation impacts (40 g, 40 mm diameter flat cylinder: 11 m/s on the
# pectoral region, 5 m/s on the abdomen), with force-time plots and a table.
#   bash examples/sam/validate.sh            full meshes (about an hour on 2 cores)
#   bash examples/sam/validate.sh --quick    2 mm meshes (a few minutes)
# The abdomen (base free) moves with the impactor, which may never stop: that run ends at 8 ms.
# Writes out/sam/validation.{md,png} and out/sam/poisson.{md,png}.
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=build/release/apps/dermadyn
out=out/sam
mesh=()
relax_mesh=()
if [[ "${1:-}" == "--quick" ]]; then
  mesh=(mesh_size_mm=2 coarse_size_mm=6)
  relax_mesh=(mesh_size_mm=2 coarse_size_mm=3)
fi
mkdir -p "$out"
run() { # name setup key=value...
  local name=$1 setup=$2
  shift 2
  "$bin" new "$setup" field_interval_ms=0 "$@" > "$out/$name.yaml"
  "$bin" run "$out/$name.yaml" --out "$out/$name"
}
run relaxation sam-relaxation "${relax_mesh[@]}"
run relaxation-nu0.49 sam-relaxation muscle_poisson_ratio=0.49 hold_ms=0 "${relax_mesh[@]}"
run relaxation-nu0.49999 sam-relaxation muscle_poisson_ratio=0.49999 hold_ms=0 "${relax_mesh[@]}"
run pm-11 sam-impact region=pectoralis-major velocity_m_s=11 "${mesh[@]}"
run ra-5 sam-impact region=rectus-abdominis velocity_m_s=5 model_radius_mm=60 end_time_ms=8 \
  "${mesh[@]}"
run pm-11-nu0.49 sam-impact region=pectoralis-major velocity_m_s=11 muscle_poisson_ratio=0.49 \
  "${mesh[@]}"
/usr/bin/python3 scripts/plot_sam.py --out "$out/validation" "$out/relaxation" "$out/pm-11" \
  "$out/ra-5"
/usr/bin/python3 scripts/plot_sam.py --out "$out/poisson" "$out/relaxation-nu0.49" \
  "$out/relaxation-nu0.49999" "$out/pm-11-nu0.49" "$out/pm-11"
cat "$out/validation.md" "$out/poisson.md"
