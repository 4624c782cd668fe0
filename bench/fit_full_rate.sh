#!/usr/bin/env bash
# fit_full_rate.sh — times `dermadyn fit qlv` on full-rate records (issue 27: a 1.2 M-row
# relaxation record plus a 5 kHz tension record in under 60 s on 2 cores) and shows what the
# thinning of the search costs: the fit at --thin-percent 1, 0.3, 0.1 (the default), 0.03 and
# 0.01, each with its wall time, the points the search replayed, the N-RMSE over all points and
# the parameters. The records: skin-average through the point driver, a 4-step relaxation at
# 2 /s to 1.1, 1.15, 1.2, 1.3 with 60 s holds, interpolated onto 5 kHz (1,200,751 rows), and
# 180 /s tension to 1.6 at 5 kHz. Not in CI: the relaxation CSV is ~60 MB.
#   bash bench/fit_full_rate.sh            # after cmake --build --preset release
set -euo pipefail
cd "$(dirname "$0")/.."
dermadyn=$PWD/build/release/apps/dermadyn
dir=out/bench-fit-full-rate
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir"
"$dermadyn" point --path relaxation --rate-per-s 2 --stretch 1.1,1.15,1.2,1.3 --hold-ms 60000 \
  --steps 300000 --out fine.csv > /dev/null
# The point driver's steps onto a 5 kHz grid (linear interpolation of its fine steps).
awk -F, 'NR == 1 { print "time_ms,stretch,true_stress_MPa"; next }
  NR == 2 { print "0,1,0"; n = 1; T = 0.2; pt = $1; pl = $2; ps = $3; next }
  { while (T <= $1) { w = (T - pt) / ($1 - pt)
      printf "%.10g,%.10g,%.10g\n", T, pl + w * ($2 - pl), ps + w * ($3 - ps); n++; T = n * 0.2 }
    pt = $1; pl = $2; ps = $3 }' fine.csv > relaxation_5khz.csv
rm fine.csv
"$dermadyn" point --rate-per-s 180 --stretch 1.6 --steps 17 --out tension_5khz.csv > /dev/null
echo "records: relaxation $(($(wc -l < relaxation_5khz.csv) - 1)) rows, tension $(($(wc -l < tension_5khz.csv) - 1)) rows"
for p in 1 0.3 0.1 0.03 0.01; do
  start=$(date +%s.%N)
  "$dermadyn" fit qlv --relaxation relaxation_5khz.csv --tension tension_5khz.csv \
    --thin-percent "$p" --no-plots --out "thin-$p.yaml" > "thin-$p.log"
  wall=$(echo "$(date +%s.%N) - $start" | bc)
  printf 'thin %-5s %6.1f s  %s\n      mu %s alpha %s\n      g %s\n' "$p" "$wall" \
    "$(grep -o 'relaxation_5khz.csv: N-RMSE .*' "thin-$p.log")" \
    "$(grep -o 'mu_MPa: \[[^]]*\]' "thin-$p.yaml" | sed 's/^mu_MPa: //')" \
    "$(grep -o ' alpha: \[[^]]*\]' "thin-$p.yaml" | sed 's/^ alpha: //')" \
    "$(grep -o ' g: \[[^]]*\]' "thin-$p.yaml" | sed 's/^ g: //')"
done
