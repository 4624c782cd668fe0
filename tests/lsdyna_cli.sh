#!/usr/bin/env bash
# lsdyna_cli.sh CHECK DERMADYN OUT SCRIPTS — LS-DYNA decks as a user runs them (issue 24 part 3):
#   round_trip  `export lsdyna --long` of a case, then `run DECK.k`: every history.csv column the
#               deck's run writes is the case run's, character for character (dogbone and a
#               short sam-impact)
#   hbm         the body-model-like region (scripts/hbm_like_deck.py: includes, gaps, long and
#               free format, mm-ms-kg-kN-GPa) imports and runs: the sphere pushes in and the
#               skin takes load
#   bad         a deck without --units, without *END, with text in a number: exit 2 and the
#               file, line, keyword and field
set -euo pipefail
check=$1 dermadyn=$2 out=$3/lsdyna_$1 scripts=$4
rm -rf "$out" && mkdir -p "$out"
cd "$out"

# The columns of $2/history.csv that $1/history.csv has, compared as text.
same_columns() {
  /usr/bin/python3 - "$1" "$2" <<'PY'
import csv, sys
a = list(csv.DictReader(open(sys.argv[1] + "/history.csv")))
b = list(csv.DictReader(open(sys.argv[2] + "/history.csv")))
common = [c for c in a[0] if c in b[0]]
bad = [c for c in common if any(x[c] != y[c] for x, y in zip(a, b))]
print(f"{sys.argv[1]}: {len(a)} rows, {len(common)} of {len(a[0])} columns in the direct run; differ: {bad}")
sys.exit(1 if bad or len(a) != len(b) or len(common) != len(a[0]) else 0)
PY
}

case $check in
round_trip)
  "$dermadyn" new dogbone end_at_first_erosion=false field_interval_ms=0 end_stretch=1.2 > db.yaml
  "$dermadyn" run db.yaml --out db-direct > /dev/null
  "$dermadyn" export lsdyna db.yaml --out db-deck --long
  "$dermadyn" run db-deck/db.k --units mm-ms-g-N-MPa --out db-back | grep -q "lsdyna-deck: end time"
  same_columns db-back db-direct
  "$dermadyn" new sam-impact end=end-time end_time_ms=0.05 end_at_first_erosion=false \
    field_interval_ms=0 > si.yaml
  "$dermadyn" run si.yaml --out si-direct > /dev/null
  "$dermadyn" export lsdyna si.yaml --out si-deck --long
  "$dermadyn" run si-deck/si.k --units mm-ms-g-N-MPa --out si-back > /dev/null
  same_columns si-back si-direct
  ;;
hbm)
  /usr/bin/python3 "$scripts/hbm_like_deck.py" region --dermadyn "$dermadyn"
  "$dermadyn" import lsdyna region/region.k --units mm-ms-kg-kN-GPa --out import |
    grep -q "4410 nodes, 3600 solids, 3 block(s), 1 rigid bod(ies)"
  grep -q "sphere of radius 18.55 mm" import/import.md
  grep -q "DATABASE_HISTORY_NODE: 1 time(s), first at region/region.k:[0-9]* (ignored" import/import.md
  "$dermadyn" run region/region.k --units mm-ms-kg-kN-GPa --out run | grep -q "end time after"
  /usr/bin/python3 - <<'PY'
import csv, json, sys
rows = list(csv.DictReader(open("run/history.csv")))
force = max(float(r["impactor_force_z_N"]) for r in rows)
travel = -min(float(r["impactor_u_z_mm"]) for r in rows)
summary = json.load(open("run/summary.json"))
print(f"hbm-like region: peak force {force:.0f} N, travel {travel:.2f} mm, {summary['cycles']} cycles")
sys.exit(0 if force > 1000 and 5 < travel < 20 and summary["setup"] == "lsdyna-deck" else 1)
PY
  ;;
bad)
  printf '*KEYWORD\n*NODE\n       1       0.0\n' > no_end.k
  printf '*KEYWORD\n*NODE\n       1     1.0e0x\n*END\n' > text.k
  expect() { # RC PATTERN COMMAND...
    local rc=0 text
    text=$("${@:3}" 2>&1) || rc=$?
    echo "$text"
    [ "$rc" -eq "$1" ] && grep -Eq -- "$2" <<< "$text"
  }
  expect 2 "no_end.k: key '--units': expected the deck's unit system: mm-ms-g-N-MPa" \
    "$dermadyn" run no_end.k
  expect 2 "no_end.k:3: key '\*END': expected the deck to end with \*END" \
    "$dermadyn" run no_end.k --units mm-ms-g-N-MPa
  expect 2 "text.k:3: key '\*NODE X \(field 2\)': expected a number, found '1.0e0x'" \
    "$dermadyn" import lsdyna text.k --units mm-ms-g-N-MPa --out text
  expect 2 "--units: expected one of mm-ms-g-N-MPa" \
    "$dermadyn" run text.k --units inch-lbf-s
  ;;
*)
  echo "lsdyna_cli.sh: unknown check $check" >&2
  exit 2
  ;;
esac
