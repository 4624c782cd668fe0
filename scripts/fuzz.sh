#!/usr/bin/env bash
# fuzz.sh [SECONDS] [TARGET...] — runs the libFuzzer harnesses of fuzz/ (one per reader: case,
# material, study, table, store, lsdyna, specimen) for SECONDS each (default 30), seeded from the examples
# and the test data (lsdyna: the exported decks of the test cases), with ASan + UBSan +
# LeakSanitizer; an input slower than 1 s or over 2 GB is a finding. The harnesses are built
# by the `sanitize` preset (clang; the same build runs the ASan+UBSan test set). FUZZ_JOBS
# targets run at once (default: the machine's cores), each on one core. Prints each target's
# executions and exits 1 on any finding (the input is kept under out/fuzz/findings/TARGET/).
#   bash scripts/fuzz.sh 30               # the CI run (scripts/test.sh)
#   bash scripts/fuzz.sh 3600 case        # a long run of one target
#   FUZZ_RUNS=1000000 bash scripts/fuzz.sh  # a given number of executions per target instead
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(case material study table store lsdyna specimen)

bash scripts/install-deps.sh > /dev/null
cmake --preset sanitize > /dev/null
cmake --build --preset sanitize --target "${targets[@]/#/fuzz_}" > /dev/null

out=out/fuzz
mkdir -p "$out"
seeds() { # seeds TARGET DIR: the files a reader of that kind is given in the examples and tests
  mkdir -p "$2"
  case $1 in
  case) cp examples/appendix-a/*.yaml tests/data/case_*.yaml "$2"/ ;;
  material) cp examples/materials/*.yaml tests/data/bad_*.yaml tests/data/lve.yaml \
      tests/data/ogden_prony.yaml tests/data/muscle_one_term.yaml "$2"/ ;;
  study) cp tests/data/bad_study_*.yaml "$2"/ ;;
  specimen) # the record by its absolute path: the harness reads its input from a temporary file
    sed "s|^record: .*|record: $PWD/tests/data/specimen_record.csv|" \
      tests/data/specimen_crosshead.yaml > "$2/specimen_crosshead.yaml" ;;
  table) find tests/data -name '*.csv' -size -20k -exec cp {} "$2"/ \; ;;
  lsdyna)
    local d=build/release/apps/dermadyn
    if [ -x "$d" ]; then
      "$d" export lsdyna tests/data/case_se.yaml --out "$2" > /dev/null
      "$d" export lsdyna tests/data/case_se.yaml --out "$2/long" --long > /dev/null
      mv "$2/long/case_se.k" "$2/case_se_long.k"
    fi
    ;;
  store)
    # A real store: a two-case study on the coarsest mesh, if the release build is there.
    local d=build/release/apps/dermadyn
    if [ -x "$d" ] && [ ! -s "$2/results.sqlite" ]; then
      "$d" new study mode=matrix masses_g=40 velocity_min_m_s=20 velocity_max_m_s=40 \
        velocity_step_m_s=20 mesh_size_mm=3 thickness_size_mm=0 coarse_size_mm=6 \
        element_formulation=one-point > "$out/seed-study.yaml"
      "$d" study "$out/seed-study.yaml" --out "$out/seed-study" --workers 1 > /dev/null 2>&1
      cp "$out/seed-study/results.sqlite" "$2/results.sqlite"
    fi
    ;;
  esac
}

# fuzz_one TARGET: one target's run; its line (and, on a finding, the log's end) to
# out/fuzz/TARGET.result.
fuzz_one() {
  local t=$1 corpus=$out/corpus/$1 findings=$out/findings/$1 log=$out/$1.log result start
  mkdir -p "$corpus" "$findings"
  local limit=(-max_total_time="$seconds")
  [ -z "${FUZZ_RUNS:-}" ] || limit=(-runs="$FUZZ_RUNS")
  start=$(date +%s)
  if build/sanitize/fuzz/fuzz_"$t" "$corpus" "$out/seeds/$t" "${limit[@]}" -timeout=1 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$findings/" > "$log" 2>&1; then
    result=ok
  else
    result=FINDING
  fi
  local runs speed
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  speed=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  {
    echo "fuzz $t: $result, $runs executions in $(($(date +%s) - start)) s ($speed/s)," \
      "corpus $(find "$corpus" -type f | wc -l) inputs"
    [ "$result" = ok ] || tail -40 "$log"
  } > "$out/$t.result"
}

for t in "${targets[@]}"; do
  seeds "$t" "$out/seeds/$t"
done
at_once=${FUZZ_JOBS:-$(nproc)}
running=0
for t in "${targets[@]}"; do
  fuzz_one "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$at_once" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait || true
status=0
for t in "${targets[@]}"; do
  cat "$out/$t.result"
  grep -q "^fuzz $t: ok," "$out/$t.result" || status=1
done
exit $status
