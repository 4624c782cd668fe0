#!/usr/bin/env bash
# fit_intervals_coverage.sh [SEEDS] — issue 27's synthetic lab through
# the whole chain, SEEDS times (default 50): skin-average's 4-step relaxation (2 /s to 1.1,
# 1.15, 1.2, 1.3, 5 s holds) and 180 /s tension through the point driver, made into raw records
# by scripts/synthetic_lab.py (load cell in kN and two noisy gauge markers with dropouts; the
# relaxation at 5 kHz, filtered at 500 Hz; the tension at 100 kHz, filtered at 10 kHz), each
# seed its own noise; `dermadyn data reduce`; `dermadyn fit qlv`; then, per parameter, in how
# many seeds the reported 95 % interval holds skin-average's value, the mean of the fits, their
# SD over seeds and the median reported SE. Exit status 0 when every parameter is inside its
# interval in at least 90 % of the seeds (issue 27's target); prints the table either way.
# LAB_OPTIONS passes options to synthetic_lab.py for both records (e.g. "--rest-ms 10
# --section-sd-mm 0.02": a rest before the test, a caliper's error on the section); DERMADYN
# names the program (default build/release's). In CTest as bench.fit_intervals_coverage (label
# slow, 50 seeds); about 7.5 s a seed on 2 cores (docs/performance.md, "Fit intervals").
#   bash bench/fit_intervals_coverage.sh 50      # after cmake --build --preset release
set -euo pipefail
cd "$(dirname "$0")/.."
dermadyn=${DERMADYN:-$PWD/build/release/apps/dermadyn} scripts=$PWD/scripts seeds=${1:-50}
out=$PWD/out/bench-fit-intervals
rm -rf "$out" && mkdir -p "$out"
cd "$out"
"$dermadyn" point --path relaxation --rate-per-s 2 --stretch 1.1,1.15,1.2,1.3 --hold-ms 5000 \
  --steps 20000 --out truth_sr.csv > /dev/null
"$dermadyn" point --rate-per-s 180 --stretch 1.6 --steps 2000 --out truth_dt.csv > /dev/null
"$dermadyn" material show skin-average > truth.yaml
start=$(date +%s)
for s in $(seq 1 "$seeds"); do
  /usr/bin/python3 "$scripts/synthetic_lab.py" truth_sr.csv "lab/sr$s" --seed "$s" \
    --cutoff-hz 500 --name "sr-$s" ${LAB_OPTIONS:-} > /dev/null
  /usr/bin/python3 "$scripts/synthetic_lab.py" truth_dt.csv "lab/dt$s" --seed "$((s + 1000))" \
    --rate-hz 100000 --cutoff-hz 10000 --name "dt-$s" ${LAB_OPTIONS:-} > /dev/null
  "$dermadyn" data reduce "lab/sr$s/specimen.yaml" "lab/dt$s/specimen.yaml" --out "reduced$s" \
    > "reduce$s.log"
  "$dermadyn" fit qlv --relaxation "reduced$s/sr-$s.csv" --tension "reduced$s/dt-$s.csv" \
    --no-plots --out "fit$s.yaml" > "fit$s.log"
done
echo "$seeds seeds in $(($(date +%s) - start)) s"
/usr/bin/python3 - "$seeds" <<'PY'
import re, sys
seeds = int(sys.argv[1])
truth = open("truth.yaml").read()
mu = float(re.search(r"mu_MPa: \[([-0-9.e]+)\]", truth).group(1))
alpha = float(re.search(r"alpha: \[([-0-9.e]+)\]", truth).group(1))
g = [float(v) for v in re.search(r"\bg: \[([^]]*)\]", truth).group(1).split(",")]
true = {"mu_1_MPa": mu, "alpha_1": alpha, **{f"g_{i + 1}": v for i, v in enumerate(g)}}
inside = {k: 0 for k in true}
values = {k: [] for k in true}
errors = {k: [] for k in true}
joint = 0
pattern = re.compile(r"- \{name: (\w+), value: ([^,]+), standard_error: ([^,]+), "
                     r"lower: ([^,]+), upper: ([^}]+)\}")
for s in range(1, seeds + 1):
    rows = {m.group(1): [float(m.group(i).replace(".nan", "nan")) for i in (2, 3, 4, 5)]
            for m in pattern.finditer(open(f"fit{s}.yaml").read())}
    every = True
    for k, v in true.items():
        lo, hi = rows[k][2], rows[k][3]
        ok = lo <= v <= hi
        values[k].append(rows[k][0])
        errors[k].append(rows[k][1])
        inside[k] += ok
        every = every and ok
    joint += every
def sd(v):
    m = sum(v) / len(v)
    return (sum((x - m) ** 2 for x in v) / max(len(v) - 1, 1)) ** 0.5
print("| parameter | truth | seeds inside the 95 % interval | mean of the fits | SD over seeds "
      "| median reported SE | SD / SE |")
print("|---|---|---|---|---|---|---|")
for k, v in true.items():
    se = sorted(errors[k])[len(errors[k]) // 2]
    print(f"| {k} | {v:g} | {inside[k]} of {seeds} ({100 * inside[k] / seeds:.0f} %) "
          f"| {sum(values[k]) / seeds:.6g} | {sd(values[k]):.3g} | {se:.3g} "
          f"| {sd(values[k]) / se:.2g} |")
print(f"every parameter inside at once: {joint} of {seeds}")
bad = [k for k in true if inside[k] < 0.9 * seeds]
sys.exit("below 90 %: " + ", ".join(bad) if bad else 0)
PY
