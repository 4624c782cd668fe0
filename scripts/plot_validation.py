#!/usr/bin/python3
"""Plots of a `dermadyn validate` folder: per material, DIR/<material>.png with four panels —
dynamic tension (engineering stress vs stretch at 1, 75, 180 /s, table 4's UTS at the stretch
at UTS with 1-SD bars), stress relaxation (the four step-holds), dynamic indentation (force per
thickness vs centre displacement, the experiment's 1-SD box) and the sub-system forces (tube
test and the two cylinder impacts, filtered). Reads DIR/scoreboard.json and the run folders.

  /usr/bin/python3 scripts/plot_validation.py DIR
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from csv_columns import read_columns  # noqa: E402

# Table 4, parallel and perpendicular: rate -> (UTS mean, sd, stretch at UTS mean, sd).
TABLE4 = {
    1: [(28.3, 6.3, 1.66, 0.08), (22.0, 4.5, 1.95, 0.15)],
    75: [(20.5, 7.8, 1.52, 0.09), (16.6, 5.8, 1.62, 0.05)],
    180: [(25.5, 5.4, 1.59, 0.09), (20.4, 4.7, 1.61, 0.05)],
}
DI = (28.77, 3.84, 415.0, 107.42)


def columns_if(path, names):
    return read_columns(path, names) if os.path.isfile(path) else None


def tension(ax, d):
    for rate, colour in ((1, "C0"), (75, "C1"), (180, "C2")):
        c = columns_if(os.path.join(d, f"tension_{rate}_per_s.csv"), ["stretch", "eng_stress_MPa"])
        if c:
            ax.plot(c["stretch"], c["eng_stress_MPa"], color=colour, label=f"{rate} /s")
        for k, (uts, sd, lam, lam_sd) in enumerate(TABLE4[rate]):
            ax.errorbar([lam], [uts], xerr=[lam_sd], yerr=[sd], fmt="s" if k == 0 else "^",
                        color=colour, ms=5, capsize=2)
    ax.set_xlabel("stretch")
    ax.set_ylabel("engineering stress (MPa)")
    ax.set_title("dynamic tension (squares ∥, triangles ⊥: table 4)", fontsize=8)
    ax.legend(fontsize=7)


def relaxation(ax, d):
    c = columns_if(os.path.join(d, "relaxation.csv"), ["time_ms", "true_stress_MPa"])
    if c:
        ax.plot([t * 1e-3 for t in c["time_ms"]], c["true_stress_MPa"], color="C3")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("true stress (MPa)")
    ax.set_title("stress relaxation, 10/15/20/30 % at 2 /s", fontsize=8)


def indentation(ax, d):
    x, sx, y, sy = DI
    ax.add_patch(Rectangle((x - sx, y - sy), 2 * sx, 2 * sy, color="0.85", zorder=0,
                           label="experiment, 1 SD"))
    for variant in ("taut-fixed", "taut-sandwiched", "curved-sandwiched"):
        c = columns_if(os.path.join(d, f"indentation-{variant}", "history.csv"),
                       ["centre_displacement_mm", "force_per_thickness_N_mm", "eroded_elements"])
        if not c:
            continue
        n = next((i for i, e in enumerate(c["eroded_elements"]) if e > 0), len(c["eroded_elements"]))
        ax.plot(c["centre_displacement_mm"][:n + 1], c["force_per_thickness_N_mm"][:n + 1],
                label=variant)
    ax.set_xlabel("centre displacement (mm)")
    ax.set_ylabel("force / thickness (N/mm)")
    ax.set_title("dynamic indentation, 9 kg at 7 m/s", fontsize=8)
    ax.legend(fontsize=7)


def subsystem(ax, d):
    for folder, table, label in (("tube-test", "indenter_force", "tube test (66 %)"),
                                 ("impact-pectoralis-major-11", "impactor_force", "pectoral 11 m/s"),
                                 ("impact-rectus-abdominis-5", "impactor_force", "abdomen 5 m/s")):
        c = columns_if(os.path.join(d, folder, table + ".csv"), ["time_ms", "filtered_N"])
        if c:
            line, = ax.plot(c["time_ms"], c["filtered_N"], label=label)
            # Where the peak is: a flat face's can be the slap at contact, not the push later.
            i = max(range(len(c["filtered_N"])), key=c["filtered_N"].__getitem__)
            ax.plot([c["time_ms"][i]], [c["filtered_N"][i]], "v", color=line.get_color())
            ax.annotate(f"peak {c['filtered_N'][i]:.0f} N at {c['time_ms'][i]:.2g} ms",
                        (c["time_ms"][i], c["filtered_N"][i]), xytext=(6, 5),
                        textcoords="offset points", fontsize=7, color=line.get_color())
    ax.axhline(500.0, color="0.5", ls="--", lw=0.8, label="tube test ~500 N")
    ax.set_xlabel("time (ms)")
    ax.set_ylabel("force, filtered (N)")
    ax.set_title("skin-adipose-muscle sub-system", fontsize=8)
    ax.legend(fontsize=7)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    path = os.path.join(out, "scoreboard.json")
    try:
        with open(path) as f:
            board = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        sys.exit(f"{path}: expected a dermadyn scoreboard, found {e}")
    for label in board.get("labels", []):
        d = os.path.join(out, label)
        fig, axes = plt.subplots(2, 2, figsize=(10, 7.5))
        tension(axes[0][0], d)
        relaxation(axes[0][1], d)
        indentation(axes[1][0], d)
        subsystem(axes[1][1], d)
        for ax in axes.flat:
            ax.grid(alpha=0.3)
        fig.suptitle(f"dermadyn validate: {label}", fontsize=10)
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"{label}.png"), dpi=110)
        plt.close(fig)
        print(f"wrote {os.path.join(out, label + '.png')}")


if __name__ == "__main__":
    main()
