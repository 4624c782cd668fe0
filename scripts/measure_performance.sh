#!/usr/bin/env bash
# measure_performance.sh [--quick | --study] [OUT_DIR] — re-measures docs/performance.md's headline table
# on this machine, so it cannot go stale: issue 25's figures, each with its target, in one run,
# printed as a markdown table headed by the date, commit and machine (and written to
# OUT_DIR/performance.md). --quick takes the benchmarks only (about 2 min); the full run adds
# the main job (the baseline threshold search, as scripts/quickstart.sh runs it), the tube
# test at its defaults, 180 two-cycle cases as one study (what setting a case up costs) and the
# pectoral 40 g cylinder impact at 1 mm (about 20 min on 2 cores);
# --study adds the six configurations' matrices, 1,080 cases, as one `dermadyn study`, with the
# longest a worker waited at its end (about 1.5 h on 2 cores).
# Run it on an otherwise idle machine: shared cores move these figures by 15-25 %.
#
#   bash scripts/measure_performance.sh --quick      (after cmake --build --preset release)
#   bash scripts/measure_performance.sh              (the full table; docs/performance.md)
#   bash scripts/measure_performance.sh --study      (the full table and the six matrices)
set -euo pipefail
cd "$(dirname "$0")/.."
quick=false
six=false
if [ "${1:-}" = --quick ]; then quick=true; shift; fi
if [ "${1:-}" = --study ]; then six=true; shift; fi
out=${1:-out/performance}
bin=build/release/apps/dermadyn
bench=build/release/bench
rm -rf "$out" && mkdir -p "$out"
py=/usr/bin/python3

# The solver bench's element-cycles per second for one argument set (Google Benchmark CSV).
solver_rate() { # ARGS (e.g. 40/cycles:100/threads:1/packed:1/selective:0)
  "$bench/dermadyn_bench_solver" --benchmark_filter="n:$1" --benchmark_format=csv 2>/dev/null |
    $py -c 'import csv,sys; r=list(csv.DictReader(l for l in sys.stdin if l[0] in "n\"")); print(float(r[-1]["element_cycles_per_s"]))'
}
# Wall seconds of a dermadyn command (its own summary or study line is kept in OUT_DIR).
wall() { # NAME COMMAND...
  local name=$1
  shift
  local t0 t1
  t0=$(date +%s.%N)
  "$@" > "$out/$name.log" 2>&1
  t1=$(date +%s.%N)
  $py -c "print(f'{$t1 - $t0:.1f}')"
}

one_1=$(solver_rate "40/cycles:100/threads:1/packed:1/selective:0")
one_2=$(solver_rate "40/cycles:100/threads:2/packed:1/selective:0")
sel_1=$(solver_rate "40/cycles:20/threads:1/packed:1/selective:1")
lane=$("$bench/dermadyn_bench" --benchmark_filter='LaneUpdate/skin_average/16384' \
  --benchmark_format=csv 2>/dev/null | $py -c 'import csv,sys; r=list(csv.DictReader(l for l in sys.stdin if l[0] in "n\"")); print(1e9 / float(r[-1]["items_per_second"]))')

rows=()
row() { rows+=("| $1 | $2 | $3 |"); }
fmt() { $py -c "print(f'{$1:$2}')"; }
row "one-point skin elements, 1 thread (51,200-element bench)" \
  "$(fmt "$one_1 / 1e6" .2f) M element-cycles/s" ">= 5 M per thread"
row "one-point skin elements, 2 threads" \
  "$(fmt "$one_2 / 1e6" .2f) M ($(fmt "$one_2 / $one_1" .2f)x)" ">= 1.85x"
row "selectively reduced element, 1 thread" \
  "$(fmt "1e6 / $sel_1" .2f) us per element-cycle" "<= 0.6 us"
row "packed skin law per point (skin-average, 16,384 points)" "$(fmt "$lane" .1f) ns" "-"

if ! $quick; then
  "$bin" new study > "$out/study.yaml"
  row "main job: the baseline threshold search (after the build)" \
    "$(wall search "$bin" study "$out/study.yaml" --out "$out/search") s" "<= 150 s"
  "$bin" new sam-relaxation field_interval_ms=0 > "$out/tube.yaml"
  row "tube test at the default (0.66 travel)" \
    "$(wall tube "$bin" run "$out/tube.yaml" --out "$out/tube") s" "<= 60 s"
  # The cost of a case outside its cycles: 180 cases of two cycles each (end_time_ms 0.001).
  "$bin" new study mode=matrix | sed 's/^  field_interval_ms: 0 .*/&\n  end_time_ms: 0.001/' \
    > "$out/setup.yaml"
  setup_s=$(wall setup "$bin" study "$out/setup.yaml" --out "$out/setup")
  row "setting up cases: 180 two-cycle baseline cases as one study" \
    "$setup_s s ($(fmt "1000 * $setup_s / 180" .0f) ms a case, wall)" "-"
  "$bin" new sam-impact impactor_mass_g=40 velocity_m_s=11 mesh_size_mm=1 \
    field_interval_ms=0 > "$out/cylinder.yaml"
  row "pectoral 40 g cylinder validation impact at 1 mm" \
    "$(wall cylinder "$bin" run "$out/cylinder.yaml" --out "$out/cylinder") s" "<= 20 s"
  sed 's/^subcycle_max: 1 /subcycle_max: 4 /' "$out/cylinder.yaml" > "$out/cylinder-subcycled.yaml"
  row "the same with subcycle_max 4" "$(wall cylinder-subcycled "$bin" run \
    "$out/cylinder-subcycled.yaml" --out "$out/cylinder-subcycled") s" "<= 20 s"
fi
if $six; then
  "$bin" new study configurations=all mode=matrix > "$out/six.yaml"
  six_s=$(wall six "$bin" study "$out/six.yaml" --out "$out/six")
  row "six configurations x 180 cases as one study" "$(fmt "$six_s / 60" .1f) min" "<= 45 min"
  row "the longest a worker waited at the study's end" \
    "$(grep -o 'the end: .*' "$out/six.log" | sed 's/the end: //')" \
    "<= 5 % of the run"
fi

{
  echo "$(date -u +%Y-%m-%d), commit $(git rev-parse --short HEAD)$(git diff --quiet || echo '+changes'), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
  echo
  echo "| figure | measured | target (issue 25) |"
  echo "|---|---|---|"
  printf '%s\n' "${rows[@]}"
} | tee "$out/performance.md"
