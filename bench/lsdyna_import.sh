#!/usr/bin/env bash
# lsdyna_import.sh [NX NY NZ] — times `dermadyn import lsdyna` on a generated 1 M-element deck
# (scripts/hbm_like_deck.py --cells 100 100 100: 1,000,000 solids, 1,030,301 nodes and a rigid
# sphere in long format over six included files) and prints the wall time and the largest
# resident memory (issue 24's target: under 20 s and 2 GB). Not in CI: the deck is ~0.6 GB.
#   bash bench/lsdyna_import.sh            # after cmake --build --preset release
set -euo pipefail
cd "$(dirname "$0")/.."
cells=("${@:-100 100 100}")
dermadyn=build/release/apps/dermadyn
dir=out/bench-lsdyna
rm -rf "$dir" && mkdir -p "$dir"
/usr/bin/python3 scripts/hbm_like_deck.py "$dir/deck" --dermadyn "$dermadyn" --cells ${cells[*]}
du -sh "$dir/deck"
/usr/bin/time -f "lsdyna import: %e s wall, %M KiB max resident" \
  "$dermadyn" import lsdyna "$dir/deck/region.k" --units mm-ms-kg-kN-GPa --out "$dir/import"
