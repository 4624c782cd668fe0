#!/usr/bin/python3
"""Plot `dermadyn fit` curves: data against the fitted model, one panel per curve (stress vs
time for curves with holds, stress vs stretch otherwise), under it the residual (model - data)
over time, and the parameter table with its intervals when the material file has them
(`dermadyn fit qlv`'s provenance uncertainty block). Reads the OUT.curves/ folders the fits
write (columns time_ms, stretch, true_stress_MPa, model_true_stress_MPa; or, for a curve of
F lambda / A0, true_stress_incompressible_MPa and model_true_stress_incompressible_MPa).

  /usr/bin/python3 scripts/plot_fit.py --out fit.png qlv.yaml.curves [skin.yaml.curves ...]
"""
import argparse
import glob
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from csv_columns import read_columns  # noqa: E402

COLUMNS = ["time_ms", "stretch"]
# The stress columns by the curve's measure: Cauchy, or F lambda / A0 (data reduce's).
MEASURES = ["true_stress_MPa", "true_stress_incompressible_MPa"]


def stress_columns(path, columns):
    """The data and model stress columns of a curve file's `columns`: the first measure whose
    pair is there. Exits naming the file when neither is."""
    for m in MEASURES:
        if m in columns and "model_" + m in columns:
            return m, "model_" + m
    sys.exit(f"{path}:1: expected columns {' or '.join(m + ' and model_' + m for m in MEASURES)}, "
             f"found {', '.join(columns)}")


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


def material_of(folder):
    material = os.path.normpath(folder)
    return material[:-len(".curves")] if material.endswith(".curves") else material


def intervals(material):
    """[(name, value, standard_error, lower, upper)] from the provenance's uncertainty block,
    and its confidence; ([], None) when there is none."""
    rows, confidence = [], None
    try:
        text = open(material).read()
    except OSError:
        return rows, confidence
    m = re.search(r"^    confidence: ([0-9.]+)", text, re.M)
    confidence = float(m.group(1)) if m else None
    for m in re.finditer(r"- \{name: ([A-Za-z0-9_]+), value: ([^,]+), standard_error: ([^,]+), "
                         r"lower: ([^,]+), upper: ([^}]+)\}", text):
        rows.append((m.group(1),) + tuple(float(v.replace(".nan", "nan")) for v in m.groups()[1:]))
    return rows, confidence


def table_panel(ax, folder):
    rows, confidence = intervals(material_of(folder))
    ax.axis("off")
    if not rows:
        return False
    cells = [[n, "%.5g" % v, "%.3g" % se, "[%.5g, %.5g]" % (lo, hi)] for n, v, se, lo, hi in rows]
    t = ax.table(cellText=cells, colLabels=["parameter", "value", "std. error",
                                            "%g %% interval" % (100 * confidence)],
                 loc="center", cellLoc="left", colWidths=[0.22, 0.2, 0.18, 0.4])
    t.auto_set_font_size(False)
    t.set_fontsize(8)
    t.scale(1.0, 1.3)
    ax.set_title(os.path.basename(material_of(folder)) + ": parameters", fontsize=9)
    return True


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
    tables = [f for f in a.folders if intervals(material_of(f))[0]]
    panels = len(files) + len(tables)
    cols = min(3, panels)
    rows = math.ceil(panels / cols)
    fig, grid = plt.subplots(2 * rows, cols, figsize=(5 * cols, 6 * rows), squeeze=False,
                             gridspec_kw={"height_ratios": [3, 1.4] * rows})
    top = [grid[2 * (k // cols)][k % cols] for k in range(rows * cols)]
    bottom = [grid[2 * (k // cols) + 1][k % cols] for k in range(rows * cols)]
    for ax, res, (folder, path) in zip(top, bottom, files):
        c = read_columns(path, COLUMNS)
        data, fitted = stress_columns(path, c)
        s = c["stretch"]
        holds = any(abs(s[i + 1] - s[i]) < 1e-12 for i in range(len(s) - 1))
        x = c["time_ms"] if holds else s
        ax.plot(x, c[data], ".", ms=2, color="0.5", label="data")
        model = [(xi, m) for xi, m in zip(x, c[fitted]) if not math.isnan(m)]
        ax.plot([m[0] for m in model], [m[1] for m in model], "r-", lw=1.2, label="model")
        if holds:
            ax.set_xscale("symlog", linthresh=100.0)
        ax.set_xlabel("time (ms)" if holds else "stretch")
        ax.set_ylabel("true stress (MPa)" if data == MEASURES[0] else "F λ / A0 (MPa)")
        ax.set_title(title(folder, path), fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        r = [(t, m - d) for t, m, d in zip(c["time_ms"], c[fitted], c[data])
             if not math.isnan(m)]
        res.plot([p[0] for p in r], [p[1] for p in r], "-", lw=0.6, color="C0")
        res.axhline(0.0, color="0.3", lw=0.6)
        if holds:
            res.set_xscale("symlog", linthresh=100.0)
        res.set_xlim(left=0.0)
        res.set_xlabel("time (ms)")
        res.set_ylabel("model - data (MPa)")
        res.grid(alpha=0.3)
    k = len(files)
    for folder in tables:
        table_panel(top[k], folder)
        bottom[k].axis("off")
        k += 1
    for ax in top[k:] + bottom[k:]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
