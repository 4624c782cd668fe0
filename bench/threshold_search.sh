#!/usr/bin/env bash
# threshold_search.sh — the built-in baseline study (the main job: `dermadyn new study`, six
# masses, threshold mode to 1 m/s) run once per search method, bisection and secant, on the
# same machine one after the other; prints per method the wall time, and per mass the cases
# run, their summed case time and the bracket found (issue 25: the search lever). About 10 min
# on 2 cores. Reading: a method's wall time is set by its longest chain of cases (the heaviest
# masses', whose runs near the threshold take 20-40 s each) and by the cases its speculation
# ran on otherwise idle workers.
#   bash bench/threshold_search.sh         # after cmake --build --preset release
set -euo pipefail
cd "$(dirname "$0")/.."
dermadyn=$PWD/build/release/apps/dermadyn
root=out/bench-threshold-search
rm -rf "$root" && mkdir -p "$root"
echo "commit $(git rev-parse --short HEAD), $(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores"
for method in bisection secant; do
  dir=$root/$method
  mkdir -p "$dir"
  "$dermadyn" new study threshold_search="$method" > "$dir/study.yaml"
  start=$(date +%s.%N)
  "$dermadyn" study "$dir/study.yaml" --out "$dir" > "$dir/study.log" 2>&1
  wall=$(/usr/bin/python3 -c "print(f'{$(date +%s.%N) - $start:.1f}')")
  "$dermadyn" report "$dir" > /dev/null 2>&1 || true
  echo
  echo "## $method: $(tail -n 1 "$dir/study.log" | sed 's/; wrote.*//'), wall ${wall} s"
  echo "mass_g cases case_time_s"
  /usr/bin/python3 -c 'import sqlite3, sys
for row in sqlite3.connect(sys.argv[1]).execute("SELECT mass_g, COUNT(*), ROUND(SUM(wall_s), 1) "
                                                "FROM cases GROUP BY mass_g ORDER BY mass_g"):
    print(*row)' "$dir/results.sqlite"
  sed -n '/^## Failure thresholds/,/^!\[/p' "$dir/report.md" | grep '^|' || true
done
