#!/usr/bin/env bash
# study_cli.sh CHECK DERMADYN OUT — end-to-end checks of `dermadyn study` and `dermadyn report`
# on a small study (1 configuration, 2 masses x 3 velocities, coarse mesh):
#   workers    1 and 2 workers give the same cases.csv (no timing in it), and the run says how
#              long a worker waited at the end
#   mpi        mpirun -np 2 gives the same cases.csv as 1 worker
#   threshold  the bisection's bracket and the matrix bracket overlap, per mass; the secant's
#              bracket fails at its top and not at its bottom, within the tolerance
#   resume     a study killed after some cases and run again loses and repeats none, and ends
#              with the results of an uninterrupted run
#   report     report.md and the five plots are written
set -euo pipefail
check=$1 dermadyn=$2 out=$3/study_$1
py=/usr/bin/python3
rm -rf "$out" && mkdir -p "$out"
cd "$out"

# The one-point element on a 3 mm mesh (3 mm through the depth too): these checks test the
# scheduling, store and workers, not the element, and it keeps them short under ASan.
small() { # small MODE [KEY=VALUE...] > file
  local mode=$1
  shift
  "$dermadyn" new study mode="$mode" "$@" masses_g=1,40 velocity_min_m_s=20 velocity_max_m_s=110 \
    velocity_step_m_s=45 threshold_tolerance_m_s=8 mesh_size_mm=3 thickness_size_mm=0 coarse_size_mm=6 \
    element_formulation=one-point
}
cases() { "$dermadyn" report "$1" --no-plots > /dev/null && cat "$1/cases.csv"; }
rows() { $py -c "import sqlite3,sys; print(sqlite3.connect(sys.argv[1]).execute('select count(*) from cases').fetchone()[0])" "$1/results.sqlite" 2>/dev/null || echo 0; }

small matrix > matrix.yaml
case $check in
workers)
  "$dermadyn" study matrix.yaml --out w1 --workers 1
  "$dermadyn" study matrix.yaml --out w2 --workers 2 2> w2.log > w2.out
  diff <(cases w1) <(cases w2)
  # How long a worker waited at the end, against the time of the cases.
  grep -Eq "^study: the longest a worker waited at the end: [0-9.]+ s \([0-9.]+ % of the [0-9.]+ s of running cases\)$" w2.out
  test "$(rows w1)" -eq 6
  # The size and cost before the first case; two workers' models over the limit are refused.
  grep -Eq "^  baseline: [0-9]+ elements \(0 selectively reduced\), about [0-9.]+ GiB; first step [0-9.e-]+ ms \(set by the [a-z-]+\): about [0-9.]+ s of wall time per simulated ms" w2.log
  grep -Eq "^  6 case\(s\) on 2 worker\(s\): at most about" w2.log
  if "$dermadyn" study matrix.yaml --out w3 --workers 2 --memory-limit-gib 0.021 2> w3.log; then exit 1; fi
  grep -q "2 worker(s), each with the largest configuration's model (--workers): expected a model of at most 0.021 GiB" w3.log
  ;;
mpi)
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
  "$dermadyn" study matrix.yaml --out w1 --workers 1
  mpirun -np 2 --oversubscribe "$dermadyn" study matrix.yaml --out mpi 2>&1 | tee mpi.log
  grep -q "one on each of 1 other ranks" mpi.log
  diff <(cases w1) <(cases mpi)
  $py -c "import sqlite3,sys; w={r[0] for r in sqlite3.connect('mpi/results.sqlite').execute('select worker from cases')}; print(w); sys.exit(not ('rank1' in w and 'rank0/thread0' in w))"
  ;;
threshold)
  # The bisection's brackets overlap the matrix's. The secant's need not: on this coarse mesh
  # the 1 g skin fails at 59.25 m/s but not at 65 (failure is not monotonic in velocity here),
  # and the secant's path meets that where the bisection's does not. Its brackets are checked
  # on its own cases: the upper end failed, the lower did not, within the tolerance.
  small threshold threshold_search=bisection > threshold.yaml
  small threshold threshold_search=secant > secant.yaml
  "$dermadyn" study matrix.yaml --out m
  "$dermadyn" study threshold.yaml --out t
  "$dermadyn" study secant.yaml --out s
  cases m > /dev/null && cases t > /dev/null && cases s > /dev/null
  $py - m/thresholds.csv t/thresholds.csv s/thresholds.csv s/results.sqlite <<'PY'
import csv, sqlite3, sys
m, t, s = ({r["mass_g"]: r for r in csv.DictReader(open(f))} for f in sys.argv[1:4])
failed = {(mass, v): f for mass, v, f in sqlite3.connect(sys.argv[4]).execute(
    "select mass_g, velocity_m_s, failed from cases")}
ok = True
for mass, a in m.items():
    b, c = t[mass], s[mass]
    print(mass, a["status"], a["no_failure_m_s"], a["failure_m_s"], "|", b["status"],
          b["no_failure_m_s"], b["failure_m_s"], "|", c["status"], c["no_failure_m_s"], c["failure_m_s"])
    if a["status"] != b["status"] or a["status"] != c["status"]:
        ok = False
    elif a["status"] == "found":
        lo_m, hi_m, lo_t, hi_t, lo_s, hi_s = (float(x) for x in (
            a["no_failure_m_s"], a["failure_m_s"], b["no_failure_m_s"], b["failure_m_s"],
            c["no_failure_m_s"], c["failure_m_s"]))
        # Both brackets hold the threshold: they overlap (the search need not land on the grid).
        ok &= max(lo_m, lo_t) < min(hi_m, hi_t) and hi_t - lo_t <= 8.0
        ok &= hi_s - lo_s <= 8.0 and failed[(float(mass), hi_s)] == 1 and failed[(float(mass), lo_s)] == 0
ok &= any(r["status"] == "found" for r in t.values())
sys.exit(not ok)
PY
  ;;
resume)
  "$dermadyn" study matrix.yaml --out whole --workers 1
  "$dermadyn" study matrix.yaml --out killed --workers 1 > first.log 2>&1 &
  pid=$!
  for _ in $(seq 600); do
    [ "$(rows killed)" -ge 2 ] && break
    sleep 0.05
  done
  # A second study on the same folder meanwhile is refused.
  ! "$dermadyn" study matrix.yaml --out killed 2> locked.log
  grep -q "another dermadyn study is running in this folder" locked.log
  kill -9 $pid
  wait $pid || true
  before=$(rows killed)
  echo "killed after $before stored cases"
  [ "$before" -ge 2 ] && [ "$before" -lt 6 ]
  "$dermadyn" study matrix.yaml --out killed --workers 2 | tee second.log
  grep -q "$((6 - before)) cases run, $before from the store" second.log
  test "$(rows killed)" -eq 6
  diff <(cases whole) <(cases killed)
  # A third run does nothing, and counts the stored skin failures as the first did.
  failures=$(grep -o "[0-9]* with skin failure" <("$dermadyn" study matrix.yaml --out whole))
  "$dermadyn" study matrix.yaml --out killed | tee third.log | grep -q "0 cases run, 6 from the store"
  grep -q "$failures" third.log
  [ "${failures%% *}" -gt 0 ]
  # The same folder with another mesh is refused, naming the case and the key.
  sed 's/mesh_size_mm: 3/mesh_size_mm: 2.5/' matrix.yaml > changed.yaml
  ! "$dermadyn" study changed.yaml --out killed 2> changed.log
  grep -q "changed.yaml:[0-9]*: key 'configurations\[0\]': expected the case files of the results already in the store .* changed: stored 'mesh_size_mm: 3', now 'mesh_size_mm: 2.5'" changed.log
  ;;
report)
  "$dermadyn" study matrix.yaml --out r
  "$dermadyn" report r > report.log
  grep -Eq "report: 6 cases; thresholds: [0-9] bracketed, [0-9] below the lowest velocity .it failed at every one., [0-9] above the highest" report.log
  for f in report.md thresholds.png damage_map.png floating_bars.png failure_displacement.png injury_response.png thresholds.csv injury_response.csv munitions.csv; do
    test -s "r/$f" || { echo "missing r/$f"; exit 1; }
  done
  grep -q "## Failure thresholds" r/report.md
  grep -q "0.68 calibre paintball" r/report.md
  # The merged risk function, even from one configuration and two masses (issue 28).
  for f in risk.yaml risk.md risk_curves.csv risk.png; do
    test -s "r/$f" || { echo "missing r/$f"; exit 1; }
  done
  "$dermadyn" risk --function r/risk.yaml --mass-g 5 --radius-mm 8.636 --velocity-m-s 60 > risk.log
  grep -Eq "^P\(open skin injury\) = [01]\.[0-9]{3} \(95 % [01]\.[0-9]{3}-[01]\.[0-9]{3}\) at 60 m/s" risk.log
  grep -Eq "^velocity for 10 % risk [0-9.]+ m/s .*50 % [0-9.]+ m/s .*90 % [0-9.]+ m/s" risk.log
  "$dermadyn" risk --function r/risk.yaml --table | grep -q "0.68 calibre paintball"
  "$dermadyn" risk --function r/risk.yaml --mass-g 5 --radius-mm 8.636 --shape cylinder \
    --velocity-m-s 60 | grep -q "WARNING: cylinder = 1, but the study had only 0"
  ;;
*)
  echo "unknown check $check"; exit 2 ;;
esac
echo "study_cli $check: ok"
