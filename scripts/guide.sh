#!/usr/bin/env bash
# guide.sh [--all] [--keep DIR] FILE.md... — runs the ```sh command blocks of the README and
# the user guide as a newcomer would: in order, in one shell, in an empty folder (with links to
# the repository's build/, scripts/ and examples/, and `dermadyn` on PATH), and fails on the
# first command whose exit status is not the one the guide announces.
#
# A command's trailing comment may say:
#   (exits N ...)  the status it ends with (default 0)
#   (slow ...)     skipped unless --all (ctest -L slow runs them all)
# The two install commands (scripts/quickstart.sh, scripts/test.sh) are not run: CI runs the
# second itself, and the first is a part of it. Blocks fenced ```text are synopses, not run.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
all=0 keep=""
while [ $# -gt 0 ]; do
  case $1 in
  --all) all=1; shift ;;
  --keep) keep=$2; shift 2 ;;
  *) break ;;
  esac
done
[ $# -gt 0 ] || { echo "usage: guide.sh [--all] [--keep DIR] FILE.md..." >&2; exit 2; }
bin="$repo/build/release/apps"
[ -x "$bin/dermadyn" ] || { echo "guide.sh: $bin/dermadyn: not built (cmake --build --preset release)" >&2; exit 2; }

for doc in "$@"; do
  doc=$(cd "$(dirname "$doc")" && pwd)/$(basename "$doc")
  work=${keep:+$keep/$(basename "$doc" .md)}
  work=${work:-$(mktemp -d)}
  rm -rf "$work" && mkdir -p "$work"
  ln -s "$repo/build" "$repo/scripts" "$repo/examples" "$work/"
  script="$work/.guide-commands.sh"
  # One logical line per command (backslash continuations joined), with its line number.
  awk -v all="$all" -v doc="$doc" '
    function emit(cmd, line,   want, comment) {
      if (cmd ~ /^[[:space:]]*(#|$)/) return
      if (cmd ~ /^[[:space:]]*bash scripts\/(quickstart|test)\.sh/) return
      comment = cmd; sub(/^[^#]*#?/, "", comment)
      if (comment ~ /\(slow/ && !all) { printf "echo \"guide: %s:%d: skipped (slow)\"\n", doc, line; return }
      want = 0
      if (match(comment, /\(exits [0-9]+/)) want = substr(comment, RSTART + 7, RLENGTH - 7) + 0
      gsub(/\047/, "\047\\\047\047", cmd)
      printf "echo \047+ %s\047\nset +e; %s\nrc=$?; set -e\n", cmd, cmd
      printf "if [ $rc -ne %d ]; then echo \"guide: %s:%d: exit status $rc, the guide says %d\"; exit 1; fi\n", want, doc, line, want
    }
    /^```sh[[:space:]]*$/ { inside = 1; next }
    /^```/ { inside = 0; next }
    inside {
      if (pending != "") { pending = pending " " $0 } else { pending = $0; start = FNR }
      if (pending ~ /\\[[:space:]]*$/) { sub(/\\[[:space:]]*$/, "", pending); next }
      emit(pending, start); pending = ""
    }' "$doc" > "$script"
  echo "guide: $doc: $(grep -c '^set +e' "$script") command(s) in $work"
  (cd "$work" && PATH="$bin:$PATH" bash -u "$script")
  [ -n "$keep" ] || rm -rf "$work"
done
echo "guide: every command ended as its guide says"
