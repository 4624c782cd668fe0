#!/usr/bin/env bash
# A tour of the lab set-ups on built-in defaults: install, build, then run the three published skin sets
# through dynamic tension at 180 /s to failure and through the source's stress-relaxation
# protocol (about 2 /s to 10, 15, 20, 30 % strain with 60 s holds), write CSVs and plots to
# out/lab-tour/, print the comparison with the experiment (table 4, 180 /s, parallel), and
# run the dogbone tension test at 180 /s and the dynamic indentation with the explicit solver.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/lab-tour}

bash scripts/install-deps.sh
cmake --preset release > /dev/null
cmake --build --preset release
bin=build/release/apps/dermadyn
mkdir -p "$out"

for set in skin-average skin-upper skin-lower; do
  "$bin" point --material "$set" --path uniaxial --rate-per-s 180 --stretch 1.7 \
    --out "$out/tension-180-$set.csv" | tee "$out/tension-180-$set.txt"
  "$bin" point --material "$set" --path relaxation --rate-per-s 2 \
    --stretch 1.1,1.15,1.2,1.3 --hold-ms 60000 --out "$out/relaxation-$set.csv"
done
/usr/bin/python3 scripts/plot_point.py --out "$out" \
  --tension "$out"/tension-180-skin-{average,upper,lower}.csv \
  --relaxation "$out"/relaxation-skin-{average,upper,lower}.csv
# The dogbone tension test at 180 /s with the explicit solver (1 mm mesh).
"$bin" new dogbone > "$out/dogbone.yaml"
"$bin" run "$out/dogbone.yaml" --out "$out/dogbone"
/usr/bin/python3 scripts/plot_cases.py --out "$out/dogbone.png" --dogbone "$out/dogbone"
# The dynamic indentation validation (9 kg at 7 m/s on clamped skin, 2 mm mesh) against the
# experiment's failure corridor.
"$bin" new indentation > "$out/indentation.yaml"
"$bin" run "$out/indentation.yaml" --out "$out/indentation"
/usr/bin/python3 scripts/plot_indentation.py --out "$out/indentation-vs-experiment" \
  "$out/indentation"
