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

# A record that starts at rest, with the section measured by a caliper of SD 0.02 mm: the
# gauge length is the markers' mean over the rest, and the curve's file declares both errors
# the whole record shares (what `dermadyn fit` propagates into its intervals).
/usr/bin/python3 "$scripts/synthetic_lab.py" truth.csv rest --seed 9 --rest-ms 100 \
  --section-sd-mm 0.02 --name rest > /dev/null
"$dermadyn" data reduce rest/specimen.yaml --out restred | tee rest.log
grep -q "rest: the markers at rest: the gauge length" rest.log || { echo "no rest said"; exit 1; }
/usr/bin/python3 - <<'PY'
import json, math, re, sys
head = open("restred/rest.csv").read().split("time_ms,")[0]
declared = {k: float(v) for k, v in re.findall(r"^# (\w+_sd): (\S+)$", head, re.M)}
entry = json.load(open("restred/metrics.json"))["specimens"][0]
section = math.hypot(0.02 / entry["width_mm"], 0.02 / entry["thickness_mm"])
print("declared", declared, "rest samples", entry["rest_samples"])
ok = (abs(declared["stress_scale_sd"] - section) < 1e-5 and 400 <= entry["rest_samples"] <= 500
      and 0 < declared["stretch_scale_sd"] < 0.25 * 0.005 * math.sqrt(2) / 20
      and declared["extension_scale_sd"] == 0 and abs(entry["initial_gauge_mm"] - 20) < 0.002)
sys.exit(0 if ok else "the rest's gauge length or the declared errors are not as expected")
PY
