#!/usr/bin/env bash
# expect.sh RC PATTERN -- COMMAND...
# Runs COMMAND; passes when its exit status is RC ("nonzero" for any failure) and its combined
# output matches the extended regular expression PATTERN. Used by the CLI tests.
set -u
want=$1 pattern=$2
shift 3
out=$("$@" 2>&1)
rc=$?
printf '%s\n' "$out"
if [ "$want" = nonzero ]; then
  [ "$rc" -ne 0 ] || { echo "expect.sh: exit status 0, wanted non-zero"; exit 1; }
else
  [ "$rc" -eq "$want" ] || { echo "expect.sh: exit status $rc, wanted $want"; exit 1; }
fi
printf '%s\n' "$out" | grep -Eq -- "$pattern" || { echo "expect.sh: output lacks /$pattern/"; exit 1; }
