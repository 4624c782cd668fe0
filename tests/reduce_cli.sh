#!/usr/bin/env bash
# reduce_cli.sh DERMADYN OUT SCRIPTS — a synthetic lab through `dermadyn data reduce`: a model
# curve (the point driver, skin-average at 1 /s to failure) made into a raw 5 kHz record in s,
# kN and two noisy gauge markers with dropouts (scripts/synthetic_lab.py), reduced, and its
# metrics held against those of the curve it came from: UTS within 1 %, stretch at UTS and
# failure stretch within 0.01, E2 within 5 %; every dropout said.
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
reduced = json.load(open("reduced/metrics.json"))[0]["metrics"]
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
