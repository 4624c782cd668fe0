#!/usr/bin/env bash
# run_cli.sh CHECK DERMADYN OUT — what `dermadyn run` does with its output folder and its
# outputs when things go wrong (issue 30):
#   full_disk  a write the system refuses (a file-size limit standing in for a full disk) is an
#              error naming the file, exit 1, never "wrote"; `new > /dev/full` likewise
#   lock       a second run on a folder a run is writing is refused (exit 2), the first goes on
#   rerun      a rerun clears what the last run left: no old frames, tables or summary
#   signal     SIGTERM ends the run after its cycle with summary.json ("end": "interrupted",
#              results_valid false) and every table so far, exit 143
set -euo pipefail
check=$1 dermadyn=$2 out=$3/run_$1
rm -rf "$out" && mkdir -p "$out"
cd "$out"

# A single element pulled slowly: ~470,000 cycles, several seconds, rows every 1 ms.
slow() {
  "$dermadyn" new single-element rate_per_s=1 end_stretch=1.7 end_at_first_erosion=false \
    history_interval_ms=1 field_interval_ms=0 > slow.yaml
}
# Waits (up to 60 s) until FILE has at least N lines.
wait_lines() {
  for _ in $(seq 600); do
    [ -f "$1" ] && [ "$(wc -l < "$1")" -ge "$2" ] && return 0
    sleep 0.1
  done
  echo "timed out waiting for $2 lines in $1" >&2
  return 1
}

case $check in
full_disk)
  "$dermadyn" new single-element > se.yaml
  set +e
  (ulimit -f 2; trap "" XFSZ; "$dermadyn" run se.yaml --out full --threads 1) > full.out 2> full.err
  rc=$?
  "$dermadyn" new dogbone > /dev/full 2> stdout.err
  rc_stdout=$?
  set -e
  cat full.out full.err
  test "$rc" -eq 1
  grep -q "full/history.csv: cannot write (File too large)" full.err
  ! grep -q "wrote" full.out
  test "$rc_stdout" -eq 1
  grep -q "standard output: cannot write" stdout.err
  ;;
lock)
  slow
  "$dermadyn" run slow.yaml --out shared --threads 1 > first.out 2>&1 &
  first=$!
  wait_lines shared/history.csv 3
  set +e
  "$dermadyn" run slow.yaml --out shared --threads 1 > second.out 2>&1
  rc=$?
  set -e
  cat second.out
  test "$rc" -eq 2
  grep -q "expected an output folder no other run is writing" second.out
  kill -0 "$first" # the first run goes on
  kill -TERM "$first"
  wait "$first" || true
  grep -q '"end": "interrupted"' shared/summary.json
  ;;
rerun)
  "$dermadyn" new indentation mesh_size_mm=4 end_time_ms=0.5 field_interval_ms=0.25 > di.yaml
  "$dermadyn" run di.yaml --out again --threads 1
  test -f again/contour.csv && test -f again/fields.pvd && test -d again/fields
  touch again/notes.txt # the user's own file stays
  "$dermadyn" new single-element field_interval_ms=0 > se.yaml
  "$dermadyn" run se.yaml --out again --threads 1
  test ! -e again/contour.csv && test ! -e again/fields.pvd && test ! -e again/fields
  test -f again/notes.txt
  grep -q '"setup": "single-element"' again/summary.json
  test "$(head -1 again/history.csv | cut -d, -f1)" = time_ms
  ;;
signal)
  slow
  "$dermadyn" run slow.yaml --out stopped --threads 1 > run.out 2> run.err &
  pid=$!
  wait_lines stopped/history.csv 4
  kill -TERM "$pid"
  set +e
  wait "$pid"
  rc=$?
  set -e
  cat run.out run.err
  test "$rc" -eq 143
  grep -q '"end": "interrupted"' stopped/summary.json
  grep -q '"results_valid": false' stopped/summary.json
  grep -q "interrupted at t = .* by signal 15" run.err
  # The history ends with the row of the cycle the run stopped at, whole.
  rows=$(($(wc -l < stopped/history.csv) - 1))
  test "$rows" -ge 3
  tail -1 stopped/history.csv | awk -F, -v n="$(head -1 stopped/history.csv | awk -F, '{print NF}')" \
    '{ exit (NF == n ? 0 : 1) }'
  ;;
*)
  echo "unknown check $check" >&2
  exit 2
  ;;
esac
echo "run_cli $check: ok"
