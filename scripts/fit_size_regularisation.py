#!/usr/bin/env python3
"""Fit a skin set's mesh-size regularisation of the failure stretch on the dogbone alone.

The dogbone (the source's 180 /s tension specimen) fails at a gauge stretch that falls as the
mesh is refined (1.577 at 3 mm to 1.544 at 0.5 mm with skin-average's lam_f 1.61): the eroding
element stretches past the gauge as the neck localises. A regularisation table (LS-DYNA's
LCREGD: element size h -> factor f on the failure strain lam_f - 1) is fitted so that the gauge
stretch at failure is lam_f at every mesh: each mesh's dogbone is run, its first eroded
element's size and erosion stretch read from summary.json, and its factor moved by the gauge's
shortfall (d lam_gauge / d lam_element is close to 1), until every mesh is within --tolerance.
Only tension data (the 180 /s dogbone and the set's lam_f) go in: the dynamic indentation and
the literature thresholds stay validation data.

  /usr/bin/python3 scripts/fit_size_regularisation.py --material skin-average \\
      --out skin-average-reg.yaml
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile


def run(dermadyn, args, **kw):
    return subprocess.run([dermadyn] + args, check=True, capture_output=True, text=True, **kw)


def with_table(base_yaml, name, sizes, factors, note):
    """The material file text with the table under damage: and the name and source changed."""
    out = []
    for line in base_yaml.splitlines():
        if line.startswith("name:"):
            line = 'name: "%s"' % name
        elif line.startswith("source:"):
            line = line[:-1] + '; ' + note + '"' if line.endswith('"') else line
        out.append(line)
        if line.strip().startswith("failure_stretch:") and sizes:
            out.append("  size_regularisation:")
            out.append("    element_size_mm: [%s]" % ", ".join("%.6g" % s for s in sizes))
            out.append("    factor: [%s]" % ", ".join("%.6g" % f for f in factors))
    return "\n".join(out) + "\n"


def dogbone(dermadyn, work, material_file, mesh):
    case = os.path.join(work, "db_%g.yaml" % mesh)
    text = run(dermadyn, ["new", "dogbone", "material=" + material_file, "mesh_size_mm=%g" % mesh,
                          "field_interval_ms=0"]).stdout
    with open(case, "w") as f:
        f.write(text)
    out = os.path.join(work, "db_%g" % mesh)
    run(dermadyn, ["run", case, "--out", out, "--threads", "1"])
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    if not s.get("failed"):
        sys.exit("dogbone at %g mm did not fail: raise its end stretch" % mesh)
    return (s["failure_stretch"], s["first_eroded_element_size_mm"],
            s["first_eroded_element_erosion_stretch"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--material", default="skin-average", help="built-in set or material file")
    ap.add_argument("--meshes", default="3,2,1,0.5", help="dogbone mesh sizes, mm")
    ap.add_argument("--tolerance", type=float, default=0.002, help="on the gauge stretch")
    ap.add_argument("--iterations", type=int, default=6)
    ap.add_argument("--out", required=True, help="material file to write")
    ap.add_argument("--dermadyn", default=os.path.join(os.path.dirname(__file__), "..", "build",
                                                        "release", "apps", "dermadyn"))
    a = ap.parse_args()
    meshes = [float(m) for m in a.meshes.split(",")]
    base = run(a.dermadyn, ["material", "show", a.material]).stdout
    lam_f = next(float(l.split(":")[1].split("#")[0]) for l in base.splitlines()
                 if l.strip().startswith("failure_stretch:"))
    name = os.path.splitext(os.path.basename(a.material))[0] + "-reg"
    with tempfile.TemporaryDirectory() as work:
        current = os.path.abspath(os.path.join(work, "material.yaml"))
        with open(current, "w") as f:
            f.write(base)
        factors = {}
        for it in range(a.iterations + 1):
            rows = [(m,) + dogbone(a.dermadyn, work, current, m) for m in meshes]
            worst = max(abs(g - lam_f) for _, g, _, _ in rows)
            print("iteration %d (target gauge stretch %.4g):" % (it, lam_f))
            for m, g, size, lam_e in rows:
                print("  mesh %4g mm: element %.4f mm erodes at %.4f, gauge %.4f (%+.4f)"
                      % (m, size, lam_e, g, g - lam_f))
            if worst < a.tolerance:
                break
            for m, g, size, lam_e in rows:
                factors[m] = (size, ((lam_e - 1.0) + (lam_f - g)) / (lam_f - 1.0))
            table = sorted(factors.values())
            note = ("size regularisation fitted by scripts/fit_size_regularisation.py on the "
                    "180 /s dogbone at %s mm" % a.meshes)
            with open(current, "w") as f:
                f.write(with_table(base, name, [s for s, _ in table], [f_ for _, f_ in table],
                                   note))
        if worst >= a.tolerance:
            sys.exit("not converged: worst gauge error %.4f after %d iterations" %
                     (worst, a.iterations))
        with open(current) as f:
            text = f.read()
    with open(a.out, "w") as f:
        f.write(text)
    print("wrote %s (worst gauge error %.4f)" % (a.out, worst))


if __name__ == "__main__":
    main()
