#!/usr/bin/env bash
# kill_test.sh [DERMADYN] [OUT] [KILLS] — kills a small study and a single run at random moments
# (SIGKILL and SIGTERM in turn), resumes each after every kill, and compares the end with an
# uninterrupted run: the study's cases (0 lost, 0 repeated, cases.csv byte-equal) and the run's
# history.csv and tables (byte-equal). Prints the figures; exit 1 on any difference.
#   bash scripts/kill_test.sh build/release/apps/dermadyn out/kill 10
set -euo pipefail
dermadyn=$(realpath "${1:-build/release/apps/dermadyn}")
out=${2:-out/kill}
kills=${3:-10}
py=/usr/bin/python3
rm -rf "$out" && mkdir -p "$out"
cd "$out"
RANDOM=20261218 # the same moments on every machine, for the same speed

rows() { $py -c "import sqlite3,sys; print(sqlite3.connect(sys.argv[1]).execute('select count(*) from cases').fetchone()[0])" "$1/results.sqlite" 2>/dev/null || echo 0; }
cases() { "$dermadyn" report "$1" --no-plots > /dev/null && cat "$1/cases.csv"; }
moment() { printf '0.%02d\n' $((RANDOM % 60)); } # 0.00-0.59 of the uninterrupted time
signal_of() { if [ $(($1 % 2)) -eq 0 ]; then echo KILL; else echo TERM; fi; }

# --- the study: 2 masses x 6 velocities, coarse one-point mesh (tests/study_cli.sh's) ---
"$dermadyn" new study mode=matrix masses_g=1,40 velocity_min_m_s=20 velocity_max_m_s=110 \
  velocity_step_m_s=18 threshold_tolerance_m_s=8 mesh_size_mm=3 thickness_size_mm=0 \
  coarse_size_mm=6 element_formulation=one-point > study.yaml
start=$(date +%s.%N)
"$dermadyn" study study.yaml --out whole --workers 2 > whole.log 2>&1
whole_s=$($py -c "import sys; print(float(sys.argv[2]) - float(sys.argv[1]))" "$start" "$(date +%s.%N)")
total=$(rows whole)
killed=0
i=0
while [ "$killed" -lt "$kills" ] && [ "$i" -lt $((4 * kills)) ]; do
  i=$((i + 1))
  done_rows=$(rows killed)
  [ "$done_rows" -ge "$total" ] && break
  # A moment within what is left to run: a resume has fewer cases ahead of it.
  wait_s=$($py -c "import sys; m, t, d, n = map(float, sys.argv[1:]); print(m * t * (n - d) / n)" \
    "$(moment)" "$whole_s" "$done_rows" "$total")
  "$dermadyn" study study.yaml --out killed --workers 2 >> killed.log 2>&1 &
  pid=$!
  sleep "$wait_s"
  kill -"$(signal_of "$i")" "$pid" 2> /dev/null && killed=$((killed + 1))
  wait "$pid" 2> /dev/null || true
done
"$dermadyn" study study.yaml --out killed --workers 2 >> killed.log 2>&1
study_rows=$(rows killed)
study_same=yes
diff <(cases whole) <(cases killed) > study.diff || study_same=no
echo "study: $killed kills, $study_rows of $total cases stored, cases.csv equal: $study_same"

# --- a single run: rows every 0.05 ms, no fields ---
"$dermadyn" new sam-impact mesh_size_mm=3 thickness_size_mm=0 coarse_size_mm=6 \
  element_formulation=one-point velocity_m_s=20 field_interval_ms=0 history_interval_ms=0.05 > run.yaml
start=$(date +%s.%N)
"$dermadyn" run run.yaml --out run_whole --threads 1 > /dev/null 2>&1
run_s=$($py -c "import sys; print(float(sys.argv[2]) - float(sys.argv[1]))" "$start" "$(date +%s.%N)")
run_kills=0
i=0
while [ "$run_kills" -lt "$kills" ] && [ "$i" -lt $((4 * kills)) ]; do
  i=$((i + 1))
  wait_s=$($py -c "import sys; print(float(sys.argv[1]) * float(sys.argv[2]))" "$(moment)" "$run_s")
  "$dermadyn" run run.yaml --out run_killed --threads 1 > /dev/null 2>&1 &
  pid=$!
  sleep "$wait_s"
  kill -"$(signal_of "$i")" "$pid" 2> /dev/null && run_kills=$((run_kills + 1))
  wait "$pid" 2> /dev/null || true
done
"$dermadyn" run run.yaml --out run_killed --threads 1 > /dev/null 2>&1
run_same=yes
for f in history.csv impactor_force.csv; do
  cmp -s "run_whole/$f" "run_killed/$f" || run_same=no
done
leftovers=$(find run_killed -name '*.part' | wc -l)
echo "run: $run_kills kills, history.csv and impactor_force.csv equal: $run_same, .part files left: $leftovers"
[ "$study_same" = yes ] && [ "$study_rows" -eq "$total" ] && [ "$run_same" = yes ] && [ "$leftovers" -eq 0 ]
