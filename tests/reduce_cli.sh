#!/usr/bin/env bash
# reduce_cli.sh DERMADYN OUT SCRIPTS — a synthetic lab through `dermadyn data reduce`: a model
# curve (the point driver, skin-average at 1 /s to failure) made into a raw 5 kHz record in s,
# kN and two noisy gauge markers with dropouts (scripts/synthetic_lab.py), reduced, and its
# metrics held against those of the curve it came from: UTS within 1 %, stretch at UTS and
# failure stretch within 0.01, E2 within 5 %; every dropout said. Then three specimens of
# skin-average tagged parallel and three of skin-lower tagged perpendicular: the anisotropy
# check finds every metric of one group above the other's, U = 9 of 9, exact p = 0.1 (the
# least two-sided p of three against three).
set -euo pipefail
dermadyn=$1 out=$2/reduce scripts=$3
rm -rf "$out" && mkdir -p "$out"
cd "$out"
"$dermadyn" point --rate-per-s 1 --stretch 1.9 --steps 400 --out truth.csv > /dev/null
/usr/bin/python3 "$scripts/synthetic_lab.py" truth.csv lab --seed 3
"$dermadyn" data reduce lab/specimen.yaml --out reduced | tee reduce.log
[ "$(grep -c 'marker b dropout of' reduce.log)" -ge 1 ] || { echo "no dropout said"; exit 1; }
"$dermadyn" data metrics truth.csv --out truth.json > /dev/null
/usr/bin/python3 - <<'PY'
import json, sys
truth = json.load(open("truth.json"))
reduced = json.load(open("reduced/metrics.json"))["specimens"][0]["metrics"]
checks = [("uts_MPa", 0.01, True), ("stretch_at_uts", 0.01, False),
          ("failure_stretch", 0.01, False), ("e2_MPa", 0.05, True)]
bad = []
for key, tol, relative in checks:
    a, b = truth[key], reduced[key]
    err = abs(b - a) / abs(a) if relative else abs(b - a)
    print("%-16s truth %.5g reduced %.5g (%s %.3g)" % (key, a, b, "rel" if relative else "abs", err))
    if err > tol:
        bad.append(key)
sys.exit("outside tolerance: " + ", ".join(bad) if bad else 0)
PY

"$dermadyn" point --material skin-lower --rate-per-s 1 --stretch 2.2 --steps 400 --out low.csv > /dev/null
for i in 1 2 3; do
  /usr/bin/python3 "$scripts/synthetic_lab.py" truth.csv "par$i" --seed "$i" --name "par-$i" > /dev/null
  /usr/bin/python3 "$scripts/synthetic_lab.py" low.csv "perp$i" --seed "$((i + 3))" \
    --name "perp-$i" --orientation perpendicular > /dev/null
done
"$dermadyn" data reduce par?/specimen.yaml perp?/specimen.yaml --out six | tee six.log
grep -Eq "^  uts_MPa +parallel n 3 median .*perpendicular n 3 median .*: p = 0.1 [(]exact[)]" six.log ||
  { echo "the anisotropy check did not find p = 0.1 for the UTS"; exit 1; }
