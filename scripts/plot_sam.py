#!/usr/bin/python3
"""Force-time plots and a table of the skin-adipose-muscle runs (dermadyn sam-impact and
sam-relaxation folders): the filtered force of each run (impactor_force.csv or
indenter_force.csv) against time, and a markdown table of their summaries.

    /usr/bin/python3 scripts/plot_sam.py --out out/sam/validation RUN_DIR [RUN_DIR ...]

Writes OUT.png and OUT.md. Uses Debian's matplotlib (run with /usr/bin/python3)."""
import argparse
import csv
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLUMNS = [
    ("setup", "set-up", "{}"),
    ("peak_force_N", "peak force (N)", "{:.4g}"),
    ("peak_force_time_ms", "at (ms)", "{:.3g}"),
    ("peak_contact_force_N", "peak contact force (N)", "{:.4g}"),
    ("max_impactor_displacement_mm", "impactor travel (mm)", "{:.3g}"),
    ("max_skin_displacement_mm", "max skin displacement (mm)", "{:.3g}"),
    ("edge_max_stretch", "skin edge stretch", "{:.4f}"),
    ("failed", "skin failed", "{:.0f}"),
    ("max_damage", "max damage", "{:.3g}"),
    ("end", "end", "{}"),
    ("elements", "elements", "{}"),
    ("cycles", "cycles", "{}"),
    ("wall_s", "wall (s)", "{:.1f}"),
    ("element_cycles_per_s", "element-cycles/s", "{:.3g}"),
]


def read_force(run):
    for name in ("impactor_force.csv", "indenter_force.csv"):
        path = os.path.join(run, name)
        if os.path.exists(path):
            with open(path) as f:
                rows = list(csv.DictReader(f))
            return [float(r["time_ms"]) for r in rows], [float(r["filtered_N"]) for r in rows]
    return [], []


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True)
    parser.add_argument("runs", nargs="+")
    a = parser.parse_args()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    lines = ["| run | " + " | ".join(c[1] for c in COLUMNS) + " |",
             "|---|" + "---|" * len(COLUMNS)]
    for run in a.runs:
        with open(os.path.join(run, "summary.json")) as f:
            s = json.load(f)
        t, force = read_force(run)
        ax.plot(t, force, label=os.path.basename(run.rstrip("/")))
        cells = []
        for key, _, fmt in COLUMNS:
            value = s.get(key)
            cells.append("-" if value is None else fmt.format(value))
        lines.append(f"| {os.path.basename(run.rstrip('/'))} | " + " | ".join(cells) + " |")
    ax.set_xlabel("time (ms)")
    ax.set_ylabel("force, 4-pole zero-phase Butterworth 4000 Hz (N)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    fig.savefig(a.out + ".png", dpi=120)
    with open(a.out + ".md", "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"wrote {a.out}.png and {a.out}.md")


if __name__ == "__main__":
    main()
