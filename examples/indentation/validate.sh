#!/usr/bin/env bash
# Dynamic indentation validation (source ch. 4 and 6): skin sets x the three clamp variants,
# 7 m/s, 9 kg, at the 2 mm baseline mesh (or the meshes of MESHES, e.g. MESHES="2 1"). Writes
# out/indentation/validation.md (the table) and validation.png (force per thickness vs centre
# displacement with the experiment's failure point and 1-SD box). The skin parameters come from
# tension and compression only: the DI is validation data, never fitted.
# Usage: bash examples/indentation/validate.sh [SET_OR_FILE.yaml ...]
#   (default: skin-average skin-upper skin-lower; after scripts/quickstart.sh has built dermadyn)
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=build/release/apps/dermadyn
out=out/indentation/validation
mkdir -p "$out"
sets=("$@")
[ ${#sets[@]} -gt 0 ] || sets=(skin-average skin-upper skin-lower)
runs=()
for set in "${sets[@]}"; do
  material="$set"
  [[ "$set" == *.yaml ]] && material="$(realpath "$set")"
  for mesh in ${MESHES:-2}; do
    for variant in taut-fixed taut-sandwiched curved-sandwiched; do
      name="$(basename "$set" .yaml)-$variant"
      [ "$mesh" = 2 ] || name="$name-${mesh}mm"
      "$bin" new indentation material="$material" variant="$variant" mesh_size_mm="$mesh" \
        field_interval_ms=0 > "$out/$name.yaml"
      "$bin" run "$out/$name.yaml" --out "$out/$name"
      runs+=("$out/$name")
    done
  done
done
/usr/bin/python3 scripts/plot_indentation.py --out out/indentation/validation "${runs[@]}"
cat out/indentation/validation.md
