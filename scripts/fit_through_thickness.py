#!/usr/bin/env python3
"""Calibrates a transversely isotropic skin set (skin-<bound>-ti) from the reference data's
material tests alone (docs/theory.md 4a):

- compression along the skin's normal (point driver, --direction through-thickness, 1 /s,
  stretch 1 -> 0.5) follows the response of the same set with table 10's compression pair as
  an isotropic second Ogden term (skin-<bound>-c): the source's compression fit (ch. 6);
- in-plane uniaxial tension at 180 /s up to the failure stretch follows table 9's law
  (skin-<bound>): the source's tension fit (ch. 5).

Free parameters: the through-thickness term (mu_MPa, alpha) and, with --refit-tension, the
in-plane Ogden term (mu_MPa, alpha) too; the Prony series, Poisson ratio and damage stay
table 9's. Objective: the sum of the two engineering-stress N-RMSEs. A coarse grid on the
through-thickness term, then a pattern search on all free parameters. Standard library only.

  python3 scripts/fit_through_thickness.py average [--refit-tension] [--dermadyn EXE]

Prints the fitted values and both N-RMSEs; builtin.cpp holds the values it printed."""
import argparse, csv, math, os, subprocess, tempfile


def curve(path):
    rows = list(csv.DictReader(open(path)))
    return [float(r["eng_stress_MPa"]) for r in rows[1:]]


def point(exe, material, out, direction, stretch, rate):
    p = subprocess.run([exe, "point", "--material", material, "--direction", direction,
                        "--path", "uniaxial", "--stretch", str(stretch), "--rate-per-s",
                        str(rate), "--steps", "200", "--out", out], capture_output=True,
                       text=True)
    return p.returncode == 0 or os.path.exists(out)


def nrmse(c, ref):
    if len(c) != len(ref):
        return math.inf
    mean = sum(abs(s) for s in ref) / len(ref)
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(c, ref)) / len(ref)) / mean


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bound", choices=["average", "upper", "lower"])
    ap.add_argument("--refit-tension", action="store_true")
    ap.add_argument("--dermadyn", default="build/release/apps/dermadyn")
    a = ap.parse_args()
    exe = a.dermadyn
    tmp = tempfile.mkdtemp()
    shown = subprocess.run([exe, "material", "show", f"skin-{a.bound}-ti"], capture_output=True,
                           text=True, check=True).stdout.splitlines()
    failure = next(float(l.split(":")[1].split("#")[0]) for l in shown
                   if l.strip().startswith("failure_stretch:"))
    tension_to = failure - 1e-3  # up to (not onto) the failure stretch: erosion ends the run
    ref_c = os.path.join(tmp, "c.csv")
    ref_t = os.path.join(tmp, "t.csv")
    point(exe, f"skin-{a.bound}-c", ref_c, "through-thickness", 0.5, 1)
    point(exe, f"skin-{a.bound}", ref_t, "in-plane", tension_to, 180)
    ref_c, ref_t = curve(ref_c), curve(ref_t)
    mu_at = next(i for i, l in enumerate(shown) if l.strip().startswith("mu_MPa:"))
    tt_at = next(i for i, l in enumerate(shown) if l.startswith("through_thickness:"))
    mu1 = float(shown[mu_at].split("[")[1].split("]")[0])
    a1 = float(shown[mu_at + 1].split("[")[1].split("]")[0])

    def errors(x):
        m1, al1, mn, aln = x
        lines = list(shown)
        lines[mu_at] = f"  mu_MPa: [{m1!r}]"
        lines[mu_at + 1] = f"  alpha: [{al1!r}]"
        lines = lines[:tt_at + 1] + [f"  mu_MPa: {mn!r}", f"  alpha: {aln!r}"]
        path = os.path.join(tmp, "trial.yaml")
        open(path, "w").write("\n".join(lines) + "\n")
        out_c, out_t = os.path.join(tmp, "tc.csv"), os.path.join(tmp, "tt.csv")
        for f in (out_c, out_t):
            if os.path.exists(f):
                os.remove(f)
        ec = nrmse(curve(out_c), ref_c) if point(exe, path, out_c, "through-thickness", 0.5,
                                                 1) else math.inf
        et = nrmse(curve(out_t), ref_t) if point(exe, path, out_t, "in-plane", tension_to,
                                                 180) else math.inf
        return ec, et

    def objective(x):
        ec, et = errors(x)
        return ec + et

    free = [0, 1, 2, 3] if a.refit_tension else [2, 3]
    best = min((objective([mu1, a1, mn, al]), [mu1, a1, mn, al])
               for mn in [-1, -2, -3, -4, -5] for al in [0.25, 0.5, 1, 2])
    f, x = best
    step = {0: 0.05 * mu1, 1: 0.5, 2: 0.25, 3: 0.25}
    for _ in range(300):  # a pattern search; it ends when the steps are below 1e-3
        if step[2] <= 1e-3:
            break
        trials = []
        for i in free:
            for sign in (1, -1):
                y = list(x)
                y[i] += sign * step[i]
                trials.append((objective(y), y))
        t = min(trials)
        if t[0] < f - 1e-6:
            f, x = t
        else:
            step = {k: v / 2 for k, v in step.items()}
    ec, et = errors(x)
    print(f"skin-{a.bound}-ti: ogden mu_MPa {x[0]:.6g}, alpha {x[1]:.6g}; through_thickness "
          f"mu_MPa {x[2]:.6g}, alpha {x[3]:.6g}; N-RMSE {100 * ec:.2f} % (compression along N "
          f"vs skin-{a.bound}-c), {100 * et:.2f} % (in-plane 180 /s tension vs skin-{a.bound})")


if __name__ == "__main__":
    main()
