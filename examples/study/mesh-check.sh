#!/usr/bin/env bash
# The impact study's mesh check (issue 7): the built-in baseline threshold search, and the same
# search on finer meshes (in the plane and through the depth, every other study key kept), then
# each one's thresholds against the finest mesh's, which must lie within the 5 m/s velocity
# step (scripts/compare_thresholds.py). On 2 cores: built-in about 4 min, 1 mm about 12 min,
# 0.75 mm about 50 min.
#
#   bash examples/study/mesh-check.sh [OUT_DIR [SIZE_MM ...]]   (default: out/study-mesh 1 0.75)
#   (after scripts/quickstart.sh has built; sizes finest last)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-out/study-mesh}
shift || true
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(1 0.75)
bin=build/release/apps/dermadyn
mkdir -p "$out"

search() { # NAME [key=value ...]: a threshold search into $out/NAME, kept if already complete
  local name=$1
  shift
  "$bin" new study "$@" > "$out/$name.yaml"
  printf '%s: ' "$name"
  "$bin" study "$out/$name.yaml" --out "$out/$name" 2> "$out/$name.log"
  "$bin" report "$out/$name" > /dev/null
}
search built-in
studies=(built-in="$out/built-in")
for size in "${sizes[@]}"; do
  search "mesh-$size" mesh_size_mm="$size" thickness_size_mm="$size"
  studies+=("$size-mm=$out/mesh-$size")
done
finest=${sizes[${#sizes[@]}-1]}
unset 'studies[${#studies[@]}-1]'
/usr/bin/python3 scripts/compare_thresholds.py --step 5 --reference "$finest-mm=$out/mesh-$finest" \
  "${studies[@]}" | tee "$out/mesh-check.md"
