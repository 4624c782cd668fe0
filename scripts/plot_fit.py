#!/usr/bin/python3
"""Plot `dermadyn fit` curves: data against the fitted model, one panel per curve (stress vs
time for curves with holds, stress vs stretch otherwise). Reads the OUT.curves/ folders the
fits write (columns time_ms, stretch, true_stress_MPa, model_true_stress_MPa).

  /usr/bin/python3 scripts/plot_fit.py --out fit.png qlv.yaml.curves [skin.yaml.curves ...]
"""
import argparse
import glob
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from csv_columns import read_columns  # noqa: E402

COLUMNS = ["time_ms", "stretch", "true_stress_MPa", "model_true_stress_MPa"]


def title(folder, path):
    """"fitted-skin.yaml fit to data/tension.csv, N-RMSE 0.028": the material file the fit
    wrote (the folder without .curves) and its provenance's N-RMSE of this curve, if there."""
    material = os.path.normpath(folder)
    material = material[:-len(".curves")] if material.endswith(".curves") else material
    curve = os.path.basename(path)
    nrmse = ""
    try:
        with open(material) as f:
            for line in f:
                if "nrmse:" in line and f"{curve}\"" in line:
                    nrmse = ", N-RMSE " + line.split("nrmse:")[1].split(",")[0].strip()
                    where = line.split("file:")[1].split(",")[0].strip().strip('"')
                    curve = where
    except OSError:
        pass
    return f"{os.path.basename(material)} fit to {curve}{nrmse}"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", required=True, help="PNG file")
    p.add_argument("folders", nargs="+", help="OUT.curves folders written by dermadyn fit")
    a = p.parse_args()
    files = []
    for folder in a.folders:
        found = sorted(glob.glob(os.path.join(folder, "*.csv")))
        if not found:
            sys.exit(f"{folder}: expected the CSV curves of a dermadyn fit, found none")
        files += [(folder, f) for f in found]
    cols = min(3, len(files))
    rows = math.ceil(len(files) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(5 * cols, 4 * rows), squeeze=False)
    for ax, (folder, path) in zip(axes.flat, files):
        c = read_columns(path, COLUMNS)
        s = c["stretch"]
        holds = any(abs(s[i + 1] - s[i]) < 1e-12 for i in range(len(s) - 1))
        x = c["time_ms"] if holds else s
        ax.plot(x, c["true_stress_MPa"], ".", ms=2, color="0.5", label="data")
        model = [(xi, m) for xi, m in zip(x, c["model_true_stress_MPa"]) if not math.isnan(m)]
        ax.plot([m[0] for m in model], [m[1] for m in model], "r-", lw=1.2, label="model")
        if holds:
            ax.set_xscale("symlog", linthresh=100.0)
        ax.set_xlabel("time (ms)" if holds else "stretch")
        ax.set_ylabel("true stress (MPa)")
        ax.set_title(title(folder, path), fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    for ax in list(axes.flat)[len(files):]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
