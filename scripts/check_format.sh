#!/usr/bin/env bash
# check_format.sh — fails (exit 1, naming the files) when a C++ source the repository tracks is
# not as clang-format (.clang-format) writes it. `clang-format -i FILE` fixes one.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
if ! clang-format --dry-run --Werror "${files[@]}" 2> /tmp/dermadyn-format.$$; then
  grep -E '^[^ :]+:[0-9]+:[0-9]+: error' /tmp/dermadyn-format.$$ | cut -d: -f1 | sort -u |
    sed 's/^/check_format: not formatted: /'
  rm -f /tmp/dermadyn-format.$$
  exit 1
fi
rm -f /tmp/dermadyn-format.$$
echo "check_format: ${#files[@]} files as clang-format writes them"
