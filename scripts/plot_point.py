#!/usr/bin/python3
"""Plots of `dermadyn point` CSV files: tension stress-stretch curves against the experiment's
UTS and lambda_UTS (reference data, ch. 3 table 4, 180 /s) and relaxation histories.

Run with Debian's interpreter (it sees python3-matplotlib):
  /usr/bin/python3 scripts/plot_point.py --out DIR --tension a.csv b.csv --relaxation c.csv
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from csv_columns import read_columns  # noqa: E402

# Engineering UTS (MPa) and stretch at UTS, mean and SD, 180 /s (reference data, table 4).
EXPERIMENT_180 = {
    "parallel": {"uts": (25.5, 5.4), "lam_uts": (1.59, 0.09)},
    "perpendicular": {"uts": (20.4, 4.7), "lam_uts": (1.61, 0.05)},
}
REQUIRED = ["time_ms", "stretch", "true_stress_MPa", "eng_stress_MPa", "failed"]


def first_rate_per_s(c):
    """The engineering strain rate of the first ramp, 1/s (stretch per ms x 1000)."""
    t, s = c["time_ms"], c["stretch"]
    for i in range(1, len(t)):
        if s[i] != s[0] and t[i] > t[0]:
            return abs(s[i] - s[0]) / (t[i] - t[0]) * 1000.0
    return float("nan")


def label(path, c):
    """The file's name and the rate it was driven at, read from its rows."""
    return f"{os.path.splitext(os.path.basename(path))[0]} ({first_rate_per_s(c):.3g} /s)"


def hold_levels(c):
    """Stretches held for more than two rows (the relaxation steps), in order."""
    levels = []
    s = c["stretch"]
    for i in range(2, len(s)):
        if s[i] == s[i - 1] == s[i - 2] and s[i] != 1.0 and (not levels or levels[-1] != s[i]):
            levels.append(s[i])
    return levels


def tension_plot(paths, out):
    fig, (ax_true, ax_eng) = plt.subplots(1, 2, figsize=(11, 4.5))
    print(f"{'curve':<28} {'eng UTS MPa':>11} {'lam_UTS':>8} {'lam_fail':>8}")
    for path in paths:
        c = read_columns(path, REQUIRED)
        ax_true.plot(c["stretch"], c["true_stress_MPa"], label=label(path, c))
        ax_eng.plot(c["stretch"], c["eng_stress_MPa"], label=label(path, c))
        i = max(range(len(c["eng_stress_MPa"])), key=c["eng_stress_MPa"].__getitem__)
        failed = [s for s, f in zip(c["stretch"], c["failed"]) if f > 0.5]
        fail = f"{failed[0]:.3f}" if failed else "-"
        print(f"{label(path, c):<28} {c['eng_stress_MPa'][i]:11.2f} {c['stretch'][i]:8.3f} {fail:>8}")
    for name, e in EXPERIMENT_180.items():
        (uts, uts_sd), (lam, lam_sd) = e["uts"], e["lam_uts"]
        print(f"{'experiment 180/s ' + name:<28} {uts:8.1f}+-{uts_sd:<3} {lam:5.2f}+-{lam_sd}")
        box = Rectangle((lam - lam_sd, uts - uts_sd), 2 * lam_sd, 2 * uts_sd, fill=False,
                        linestyle="--" if name == "parallel" else ":", color="k",
                        label=f"experiment 180/s {name}: UTS and lam_UTS, mean +- 1 SD")
        ax_eng.add_patch(box)
        ax_eng.plot([lam], [uts], "ko")
    ax_true.set(xlabel="stretch [-]", ylabel="true stress [MPa]", title="Uniaxial tension")
    ax_eng.set(xlabel="stretch [-]", ylabel="engineering stress [MPa]",
               title="Engineering stress vs the 180 /s experiment (table 4)")
    ax_true.legend(fontsize=7, loc="upper left")
    ax_eng.legend(fontsize=7, loc="upper left")  # the curves rise to the right: no data there
    for ax in (ax_true, ax_eng):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    target = os.path.join(out, "tension.png")
    fig.savefig(target, dpi=120)
    print(f"wrote {target}")


def relaxation_plot(paths, out):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    levels = set()
    for path in paths:
        c = read_columns(path, REQUIRED)
        t = [x * 1e-3 for x in c["time_ms"]]  # s
        ax.plot(t, c["true_stress_MPa"], label=label(path, c))
        levels.update(f"{100 * (lam - 1):.3g}" for lam in hold_levels(c))
    strains = ", ".join(sorted(levels, key=float))
    ax.set(xlabel="time [s]", ylabel="true stress [MPa]",
           title=f"Step-hold relaxation to {strains} % strain" if strains else "Relaxation")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    target = os.path.join(out, "relaxation.png")
    fig.savefig(target, dpi=120)
    print(f"wrote {target}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="folder for the PNG files")
    parser.add_argument("--tension", nargs="*", default=[], help="tension CSV files")
    parser.add_argument("--relaxation", nargs="*", default=[], help="relaxation CSV files")
    args = parser.parse_args()
    if not args.tension and not args.relaxation:
        parser.error("give --tension and/or --relaxation CSV files")
    os.makedirs(args.out, exist_ok=True)
    if args.tension:
        tension_plot(args.tension, args.out)
    if args.relaxation:
        relaxation_plot(args.relaxation, args.out)


if __name__ == "__main__":
    main()
