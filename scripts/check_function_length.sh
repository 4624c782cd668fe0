#!/usr/bin/env bash
# check_function_length.sh — no function in src/ over 100 lines (issue 26, point 7), measured
# by universal-ctags (definition line to closing brace). `allowed` lists any function let stay
# over it, with its length: it may shrink, never grow (empty since the solver's split, issue 26
# point 1).
set -euo pipefail
cd "$(dirname "$0")/.."
limit=100
declare -A allowed=()
failed=0
count=0
while read -r length file name; do
  key="$file $name"
  count=$((count + 1))
  if [ -z "${allowed[$key]:-}" ]; then
    echo "check_function_length: $file: $name is $length lines (over $limit): split it into named steps"
    failed=1
  elif [ "$length" -gt "${allowed[$key]}" ]; then
    echo "check_function_length: $file: $name grew to $length lines (allowed ${allowed[$key]} until it is split)"
    failed=1
  fi
done < <(ctags -R --languages=C++ --kinds-C++=f --fields=+ne -f - src |
  awk -F'\t' -v limit="$limit" '{
    n = ""; e = ""
    for (i = 4; i <= NF; i++) {
      if ($i ~ /^line:/) n = substr($i, 6)
      if ($i ~ /^end:/) e = substr($i, 5)
    }
    if (e != "" && e - n + 1 > limit) print e - n + 1, $2, $1
  }')
[ "$failed" -eq 0 ] || exit 1
echo "check_function_length: no new function in src/ over $limit lines ($count still listed)"
