#!/usr/bin/python3
"""Plot and tabulate `dermadyn run` folders: single-element stress-stretch against the point
driver, and the dogbone mesh study (engineering stress vs gauge stretch, failure stretch per
mesh size). Reads DIR/history.csv and DIR/summary.json.

  /usr/bin/python3 scripts/plot_cases.py --out a.png --point p.csv --single DIR... --dogbone DIR...
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from csv_columns import read_columns as columns  # noqa: E402


def summary(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)


def case_label(folder, s):
    """The folder's name with what tells the curves apart: elements and the measured rate."""
    rate = s.get("gauge_rate_per_s")
    rate_text = f", {rate:.3g} /s" if isinstance(rate, (int, float)) else ""
    return f"{os.path.basename(os.path.normpath(folder))}: {s['elements']} elements{rate_text}"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", required=True)
    p.add_argument("--point", nargs="*", default=[])
    p.add_argument("--single", nargs="*", default=[])
    p.add_argument("--dogbone", nargs="*", default=[])
    a = p.parse_args()
    panels = int(bool(a.point or a.single)) + int(bool(a.dogbone))
    if panels == 0:
        p.error("give --point/--single and/or --dogbone")
    fig, axes = plt.subplots(1, panels, figsize=(6 * panels, 4.5), squeeze=False)
    left = axes[0][0] if (a.point or a.single) else None
    right = axes[0][-1] if a.dogbone else None
    for path in a.point:
        c = columns(path, ["stretch", "true_stress_MPa"])
        left.plot(c["stretch"], c["true_stress_MPa"], "k-", lw=1, alpha=0.6)
    print(f"{'case':<32} {'failure stretch':>15} {'peak eng MPa':>13} {'hg/internal':>11} {'cycles':>7} {'elements':>8}")
    for folder in a.single:
        c = columns(os.path.join(folder, "history.csv"), ["stretch", "true_stress_MPa"])
        s = summary(folder)
        left.plot(c["stretch"], c["true_stress_MPa"], "--", label=case_label(folder, s))
        print(f"{os.path.basename(folder):<32} {s['failure_stretch'] or float('nan'):15.4f} "
              f"{s['peak_eng_stress_MPa']:13.2f} {s['hourglass_to_internal'] or 0:11.2e} "
              f"{s['cycles']:7d} {s['elements']:8d}")
    rates = set()
    for folder in a.dogbone:
        c = columns(os.path.join(folder, "history.csv"), ["stretch", "eng_stress_MPa"])
        s = summary(folder)
        if isinstance(s.get("gauge_rate_per_s"), (int, float)):
            rates.add(f"{s['gauge_rate_per_s']:.3g}")
        right.plot(c["stretch"], c["eng_stress_MPa"], label=case_label(folder, s))
        print(f"{os.path.basename(folder):<32} {s['failure_stretch'] or float('nan'):15.4f} "
              f"{s['peak_eng_stress_MPa']:13.2f} {s['hourglass_to_internal'] or 0:11.2e} "
              f"{s['cycles']:7d} {s['elements']:8d}")
    if right is not None:
        right.errorbar([1.59], [25.5], xerr=[0.09], yerr=[5.4], fmt="ko",
                       label="experiment at 180 /s, parallel (UTS, lam_UTS, mean +- SD)")
        right.set(xlabel="gauge stretch [-]", ylabel="engineering stress [MPa]",
                  title="Dogbone" + (f" at {', '.join(sorted(rates))} /s (gauge rate)"
                                     if rates else ""))
    if left is not None:
        left.set(xlabel="stretch [-]", ylabel="true stress [MPa]",
                 title="Single element (dashed) vs point driver (black)")
    for ax in axes[0]:
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7, loc="upper left")  # curves rise to the right: nothing there
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
