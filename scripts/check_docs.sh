#!/usr/bin/env bash
# check_docs.sh — runs Doxygen on the public headers (Doxyfile: src/**/*.hpp, HTML in
# build/doxygen/html) and fails (exit 1, printing them) on any warning: a malformed comment, an
# unknown command or tag, a @param that names no parameter. Undocumented members are not
# warned about (WARN_IF_UNDOCUMENTED = NO: most are plain fields whose names say it).
set -euo pipefail
cd "$(dirname "$0")/.."
rm -rf build/doxygen
mkdir -p build/doxygen
doxygen Doxyfile > /dev/null
if [ -s build/doxygen/warnings.txt ]; then
  sed 's/^/check_docs: /' build/doxygen/warnings.txt
  exit 1
fi
echo "check_docs: $(ls src/*/*.hpp | wc -l) headers, no Doxygen warning (build/doxygen/html/index.html)"
