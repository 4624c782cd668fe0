#!/usr/bin/python3
"""Plots of an impact study folder (dermadyn report DIR writes the CSV files read here):

    thresholds.png            threshold velocity, energy density and momentum density against
                              sectional density per configuration, with the less-lethal
                              munitions of table 13 and the literature thresholds
    damage_map.png            contours of max damage over velocity x sectional density (matrix
                              mode only: a threshold search's cases are bisection points)
    floating_bars.png         velocity of damage initiation to failure per sectional density,
                              and normalised to each configuration's maximum (matrix mode only)
    failure_displacement.png  skin displacement at failure against velocity, energy density and
                              momentum density
    injury_response.png       Weibull injury response per configuration with the experimental
                              energy-density thresholds (the fits in matrix mode only)
    risk.png                  the merged risk function (risk_curves.csv): per configuration,
                              the energy densities of 10 / 50 / 90 % risk against sectional
                              density with the thresholds' brackets, the configuration's own
                              fit and the literature points

    /usr/bin/python3 scripts/plot_study.py DIR

Uses Debian's matplotlib (run with /usr/bin/python3)."""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import NullFormatter  # noqa: E402


def read(directory, name):
    with open(os.path.join(directory, name), newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    return float(text) if text not in ("", None) else math.nan


def by_configuration(rows):
    out = {}
    for r in rows:
        out.setdefault(r["configuration"], []).append(r)
    return out


def munition_points(ax, munitions, y_key):
    xs = [number(m["sectional_density_g_cm2"]) for m in munitions]
    ys = [number(m[y_key]) for m in munitions]
    ax.scatter(xs, ys, marker="*", s=90, color="black", zorder=5, label="table 13 munitions")


def legend_below(fig, axes, columns=3):
    """One legend for the figure, under the panels, so that it hides no data."""
    seen = {}
    for ax in axes:
        for handle, label in zip(*ax.get_legend_handles_labels()):
            seen.setdefault(label, handle)
    if seen:
        fig.legend(list(seen.values()), list(seen.keys()), loc="lower center", ncol=columns,
                   fontsize=7, frameon=False)
        rows = math.ceil(len(seen) / columns)
        fig.tight_layout(rect=(0, min(0.45, 0.05 + 0.045 * rows), 1, 1))
    else:
        fig.tight_layout()


def plot_thresholds(directory, thresholds, munitions, literature):
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
    panels = [("failure_m_s", "velocity_m_s", "threshold velocity (m/s)", "Threshold velocity"),
              ("energy_density_J_cm2", "energy_density_J_cm2", "energy density (J/cm$^2$)",
               "Threshold energy density"),
              ("momentum_density_Ns_cm2", "momentum_density_Ns_cm2",
               "momentum density (N s/cm$^2$)", "Threshold momentum density")]
    for ax, (key, munition_key, label, title) in zip(axes, panels):
        ax.set_title(title)
        for name, rows in by_configuration(thresholds).items():
            found = [r for r in rows if r["status"] == "found"]
            ax.plot([number(r["sectional_density_g_cm2"]) for r in found],
                    [number(r[key]) for r in found], "o-", label=name)
        munition_points(ax, munitions, munition_key)
        ax.set_xscale("log")
        ax.xaxis.set_minor_formatter(NullFormatter())  # minor labels overlap on short ranges
        ax.set_xlabel("sectional density (g/cm$^2$)")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
    bands = 0
    for lit in literature:
        lo, hi = number(lit["energy_density_lo_J_cm2"]), number(lit["energy_density_hi_J_cm2"])
        sd, v = number(lit["sectional_density_g_cm2"]), number(lit["velocity_m_s"])
        at = number(lit.get("projectile_sectional_density_g_cm2"))
        label = f"{lit['source']}: {lit['what']}"
        if not math.isnan(sd):
            axes[1].scatter([sd], [lo], marker="s", color="grey", zorder=4)
            axes[1].annotate(lit["what"], (sd, lo), fontsize=7)
            axes[0].scatter([sd], [v], marker="s", color="grey", zorder=4)
        elif not math.isnan(lo) and not math.isnan(at):
            # A band measured with one projectile: drawn at its sectional density only.
            # Bands of one projectile side by side (4 % apart on the log axis), each its colour.
            axes[1].errorbar([at * 1.04 ** bands], [0.5 * (lo + hi)], yerr=[[0.5 * (hi - lo)]],
                             fmt="none", capsize=5, lw=2, zorder=4,
                             color=("tab:red", "tab:purple", "tab:brown")[bands % 3],
                             label=f"{label} (at {at:.3g} g/cm$^2$)")
            bands += 1
        elif not math.isnan(lo):
            axes[1].axhspan(lo, hi, alpha=0.12, label=f"{label} (projectile not given)")
        elif not math.isnan(v):
            axes[0].axhline(v, color="grey", ls="--", label=f"{label} (projectile not given)")
    legend_below(fig, axes)
    fig.savefig(os.path.join(directory, "thresholds.png"), dpi=120)
    plt.close(fig)


def plot_damage_map(directory, cases, munitions):
    configurations = by_configuration([c for c in cases if c["ok"] == "1"])
    n = len(configurations)
    fig, axes = plt.subplots(1, n, figsize=(5 * n, 4.2), squeeze=False)
    for ax, (name, rows) in zip(axes[0], configurations.items()):
        sds = sorted({number(r["sectional_density_g_cm2"]) for r in rows})
        vs = sorted({number(r["velocity_m_s"]) for r in rows})
        grid = {(number(r["sectional_density_g_cm2"]), number(r["velocity_m_s"])):
                number(r["max_damage"]) for r in rows}
        z = [[grid.get((sd, v), math.nan) for sd in sds] for v in vs]
        if len(sds) > 1 and len(vs) > 1:
            c = ax.contourf(sds, vs, z, levels=12, cmap="viridis")
            fig.colorbar(c, ax=ax, label="max damage")
            failed = [(number(r["sectional_density_g_cm2"]), number(r["velocity_m_s"]))
                      for r in rows if r["failed"] == "1"]
            ax.scatter([p[0] for p in failed], [p[1] for p in failed], s=6, color="red",
                       label="skin failed")
        munition_points(ax, munitions, "velocity_m_s")
        ax.set_xscale("log")
        ax.set_title(name)
        ax.set_xlabel("sectional density (g/cm$^2$)")
        ax.set_ylabel("velocity (m/s)")
    legend_below(fig, axes[0])
    fig.savefig(os.path.join(directory, "damage_map.png"), dpi=120)
    plt.close(fig)


def plot_floating_bars(directory, thresholds):
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    groups = by_configuration(thresholds)
    densities = sorted({number(r["sectional_density_g_cm2"]) for r in thresholds})
    slot = {sd: i for i, sd in enumerate(densities)}  # every configuration at its own density
    width = 0.8 / max(1, len(groups))
    for k, (name, rows) in enumerate(groups.items()):
        rows = [r for r in rows if r["status"] == "found"]
        lo = [number(r["damage_initiation_m_s"]) for r in rows]
        hi = [number(r["failure_m_s"]) for r in rows]
        x = [slot[number(r["sectional_density_g_cm2"])] + (k - (len(groups) - 1) / 2) * width
             for r in rows]
        top = max(hi) if hi else 1.0
        bars = axes[0].bar(x, [h - l for h, l in zip(hi, lo)], width, bottom=lo, label=name)
        axes[1].bar(x, [(h - l) / top for h, l in zip(hi, lo)], width,
                    bottom=[l / top for l in lo], label=name)
        # Both ends marked: damage that starts at the failing velocity is a bar of no height.
        colour = bars.patches[0].get_facecolor() if bars.patches else None
        for ax, scale in ((axes[0], 1.0), (axes[1], top)):
            ax.scatter(x + x, [v / scale for v in lo + hi], marker="_", s=400 * width,
                       color=colour, zorder=3)
    for ax in axes:
        ax.set_xticks(range(len(densities)))
        ax.set_xticklabels([f"{sd:.3g}" for sd in densities])
    axes[0].set_ylabel("velocity, damage initiation to failure (m/s)")
    axes[1].set_ylabel("normalised to each curve's maximum")
    axes[0].set_title("Damage initiation to failure")
    axes[1].set_title("Normalised to each configuration's maximum")
    for ax in axes:
        ax.set_xlabel("sectional density (g/cm$^2$)")
    legend_below(fig, axes)
    fig.savefig(os.path.join(directory, "floating_bars.png"), dpi=120)
    plt.close(fig)


def plot_failure_displacement(directory, cases):
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    keys = [("velocity_m_s", "velocity (m/s)"),
            ("energy_density_J_cm2", "energy density (J/cm$^2$)"),
            ("momentum_density_Ns_cm2", "momentum density (N s/cm$^2$)")]
    for name, rows in by_configuration([c for c in cases if c["failed"] == "1"]).items():
        for ax, (key, label) in zip(axes, keys):
            ax.scatter([number(r[key]) for r in rows],
                       [number(r["max_skin_displacement_mm"]) for r in rows], s=10, label=name)
            ax.set_xlabel(label)
    for ax, (key, label) in zip(axes, keys):
        ax.set_ylabel("skin displacement at failure (mm)")
        ax.set_title("Failure displacement against " + label.split(" (")[0])
        ax.grid(True, alpha=0.3)
    legend_below(fig, axes)
    fig.savefig(os.path.join(directory, "failure_displacement.png"), dpi=120)
    plt.close(fig)


def plot_injury_response(directory, responses, points, literature, mode):
    fig, ax = plt.subplots(figsize=(7.5, 6))
    pts = by_configuration(points)
    # Log energy axis: the study's energies span four decades (0.005-190 J/cm^2) and the
    # curves rise within one of them, which a linear axis squeezes against zero.
    energies = [number(p["energy_density_J_cm2"]) for p in points]
    positive = [e for e in energies if e > 0]
    top = max(energies + [60.0])
    bottom = min(positive + [0.1]) / 1.5
    for r in responses:
        name = r["configuration"]
        line = None
        if name in pts:
            line = ax.scatter([number(p["energy_density_J_cm2"]) for p in pts[name]],
                              [number(p["normalised_damage"]) for p in pts[name]], s=8)
        lam, k = number(r["scale_J_cm2"]), number(r["shape"])
        if not math.isnan(lam):
            xs = [bottom * (top / bottom) ** (i / 300) for i in range(301)]
            ax.plot(xs, [1 - math.exp(-((x / lam) ** k)) for x in xs],
                    color=line.get_facecolor()[0] if line else None,
                    label=f"{name}: $\\lambda$ = {lam:.3g} J/cm$^2$, k = {k:.3g}")
    for lit in literature:
        lo, hi = number(lit["energy_density_lo_J_cm2"]), number(lit["energy_density_hi_J_cm2"])
        at = number(lit.get("projectile_sectional_density_g_cm2"))
        if math.isnan(number(lit["sectional_density_g_cm2"])) and not math.isnan(lo):
            where = f" ({at:.3g} g/cm$^2$)" if not math.isnan(at) else ""
            ax.axvspan(lo, hi, alpha=0.1, label=f"{lit['source']}: {lit['what']}{where}")
    ax.set_xscale("log")
    ax.set_xlim(bottom, top * 1.5)
    ax.set_xlabel("impactor energy density (J/cm$^2$)")
    ax.set_ylabel("normalised damage / injury probability")
    ax.set_ylim(-0.02, 1.05)
    ax.grid(True, alpha=0.3)
    ax.set_title("Injury response" if mode == "matrix" else
                 "Injury response: no fit in threshold mode (bisection points)")
    legend_below(fig, [ax], columns=1)
    fig.savefig(os.path.join(directory, "injury_response.png"), dpi=120)
    plt.close(fig)


def plot_risk(directory, curves, thresholds, literature):
    by_config = by_configuration(curves)
    names = list(by_config)
    cols = min(3, len(names))
    rows = math.ceil(len(names) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(5 * cols, 4 * rows), squeeze=False)
    brackets = by_configuration(thresholds)
    for ax, name in zip(axes.flat, names):
        c = by_config[name]
        sd = [number(r["sectional_density_g_cm2"]) for r in c]
        ax.fill_between(sd, [number(r["e50_lo_J_cm2"]) for r in c],
                        [number(r["e50_hi_J_cm2"]) for r in c], alpha=0.2, color="C0",
                        label="merged: 50 % risk, 95 % interval")
        ax.plot(sd, [number(r["e50_J_cm2"]) for r in c], color="C0", label="merged: 50 % risk")
        ax.plot(sd, [number(r["e10_J_cm2"]) for r in c], "--", color="C0", lw=0.8,
                label="merged: 10 and 90 % risk")
        ax.plot(sd, [number(r["e90_J_cm2"]) for r in c], "--", color="C0", lw=0.8)
        ax.plot(sd, [number(r["e50_alone_J_cm2"]) for r in c], ":", color="C3",
                label="this configuration alone: 50 %")
        for t in brackets.get(name, []):
            x = number(t["sectional_density_g_cm2"])
            hi = number(t["energy_density_J_cm2"])
            lo_v, hi_v = number(t["no_failure_m_s"]), number(t["failure_m_s"])
            lo = hi * (lo_v / hi_v) ** 2 if not math.isnan(lo_v) else hi / 10
            ax.plot([x, x], [lo, hi], color="black", lw=2,
                    label="study: bracket (no failure to failure)")
        for lit in literature:
            x = number(lit["sectional_density_g_cm2"])
            if math.isnan(x):
                x = number(lit.get("projectile_sectional_density_g_cm2"))
            lo, hi = number(lit["energy_density_lo_J_cm2"]), number(lit["energy_density_hi_J_cm2"])
            if math.isnan(x) or math.isnan(lo):
                continue
            ax.errorbar([x], [math.sqrt(lo * hi)], yerr=[[math.sqrt(lo * hi) - lo],
                        [hi - math.sqrt(lo * hi)]], fmt="s", ms=4, capsize=3,
                        label=f"{lit['source']}: {lit['what']}")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(name)
        ax.set_xlabel("sectional density (g/cm$^2$)")
        ax.set_ylabel("energy density (J/cm$^2$)")
        ax.grid(True, which="both", alpha=0.3)
    for ax in list(axes.flat)[len(names):]:
        ax.axis("off")
    legend_below(fig, list(axes.flat), columns=2)
    fig.savefig(os.path.join(directory, "risk.png"), dpi=120)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    directory = sys.argv[1]
    with open(os.path.join(directory, "study.json")) as f:
        mode = json.load(f)["mode"]
    cases = read(directory, "cases.csv")
    thresholds = read(directory, "thresholds.csv")
    munitions = read(directory, "munitions.csv")
    literature = read(directory, "literature.csv")
    plot_thresholds(directory, thresholds, munitions, literature)
    written = ["thresholds.png"]
    if mode == "matrix":
        plot_damage_map(directory, cases, munitions)
        plot_floating_bars(directory, thresholds)
        written += ["damage_map.png", "floating_bars.png"]
    else:  # drawn from bisection points they would mislead; a stale one would too
        for stale in ("damage_map.png", "floating_bars.png"):
            if os.path.exists(os.path.join(directory, stale)):
                os.remove(os.path.join(directory, stale))
    plot_failure_displacement(directory, cases)
    plot_injury_response(directory, read(directory, "injury_response.csv"),
                         read(directory, "response_points.csv"), literature, mode)
    written += ["failure_displacement.png", "injury_response.png"]
    if os.path.exists(os.path.join(directory, "risk_curves.csv")):
        plot_risk(directory, read(directory, "risk_curves.csv"), thresholds, literature)
        written.append("risk.png")
    print(f"plot_study: wrote {directory}/" + ", ".join(written))


if __name__ == "__main__":
    main()
