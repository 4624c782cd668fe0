#!/usr/bin/env bash
# check_layers.sh [--write] — the module graph has no edge upwards (issue 26): every library's
# CMake link dependencies (cmake --graphviz on build/release) and every #include between the
# folders of src/ go to a lower layer of the table below, and docs/architecture.md's graph is
# the one CMake gives today (--write rewrites it). Run after `cmake --preset release`.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f build/release/CMakeCache.txt ] || { echo "check_layers: configure first (cmake --preset release)" >&2; exit 2; }
dot=$(mktemp -d)/deps.dot
cmake --graphviz="$dot" build/release > /dev/null
/usr/bin/python3 - "$dot" "${1:-}" <<'PY'
import pathlib, re, sys

# Layer of each module (a folder of src/, a library each; data/ also holds the signal filters).
# A module may use only modules of a lower layer.
LAYERS = {
    "tensor": 0, "umat_skin": 0,
    "material": 1, "mesh": 1, "signal": 1,
    "point": 2, "solver": 2, "data": 2,
    "setups": 3, "io": 3,
    "fit": 4, "cases": 4,
    "calibrate": 5, "study": 5,
    "validate": 6,
}
FOLDER = {"signal": "data", "umat_skin": "lsdyna"}
dot, mode = sys.argv[1], sys.argv[2]
edges = set()
for line in open(dot):
    m = re.search(r"// dermadyn_(\w+) -> dermadyn_(\w+)", line)
    if m and m.group(1) in LAYERS and m.group(2) in LAYERS:
        edges.add((m.group(1), m.group(2)))
bad = [f"CMake: dermadyn_{a} (layer {LAYERS[a]}) -> dermadyn_{b} (layer {LAYERS[b]})"
       for a, b in sorted(edges) if LAYERS[a] <= LAYERS[b]]
# The includes between folders, with the folder's layer (its highest library's).
folder_layer = {}
for module, layer in LAYERS.items():
    f = FOLDER.get(module, module)
    folder_layer[f] = max(folder_layer.get(f, 0), layer)
for path in sorted(pathlib.Path("src").glob("*/*.[ch]pp")):
    here = path.parts[1]
    for n, text in enumerate(path.read_text().splitlines(), 1):
        m = re.match(r'#include "(\w+)/', text)
        if m and m.group(1) != here and m.group(1) in folder_layer and here in folder_layer:
            if folder_layer[here] <= folder_layer[m.group(1)]:
                bad.append(f"{path}:{n}: {here} (layer {folder_layer[here]}) includes "
                           f"{m.group(1)} (layer {folder_layer[m.group(1)]})")
# The graph for docs/architecture.md: layers top down, then the edges.
graph = ["```mermaid", "graph TD"]
for a, b in sorted(edges, key=lambda e: (-LAYERS[e[0]], e[0], e[1])):
    graph.append(f"  {a} --> {b}")
graph.append("```")
doc = pathlib.Path("docs/architecture.md")
text = doc.read_text()
begin, end = "<!-- module graph: scripts/check_layers.sh --write -->", "<!-- end of module graph -->"
head, rest = text.split(begin)
_, tail = rest.split(end)
new = head + begin + "\n" + "\n".join(graph) + "\n" + end + tail
if mode == "--write":
    doc.write_text(new)
    print(f"check_layers: wrote the graph of {len(edges)} edges to {doc}")
elif new != text:
    bad.append(f"{doc}: its graph is not CMake's (run scripts/check_layers.sh --write)")
for b in bad:
    print("check_layers:", b)
if bad:
    sys.exit(1)
print(f"check_layers: {len(edges)} library edges and the includes of src/ all go down the "
      f"{max(LAYERS.values()) + 1} layers")
PY
