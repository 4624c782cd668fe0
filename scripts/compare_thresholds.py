#!/usr/bin/python3
"""Failure thresholds of several impact studies side by side, against a reference study:
the mesh (or end-criterion) check of issue 7. Each DIR is a study folder after
`dermadyn report DIR` (its thresholds.csv); thresholds are matched by configuration and mass.

    /usr/bin/python3 scripts/compare_thresholds.py --step 5 --reference 0.75mm=DIR0 \\
        built-in=DIR1 1mm=DIR2 [--check]

Prints a markdown table: per configuration and mass, each study's threshold (the lowest
velocity that opened the skin, with the bracket's lower end) and its difference from the
reference's; then, per study, the largest difference and whether every threshold lies within
the velocity step. --check exits 1 when one does not, or when one of the reference's
thresholds is missing or not found (status no_failure: none up to the search's upper bound;
fails_at_lowest: failure at its lower bound; incomplete)."""
import argparse
import math
import os
import sys

from csv_columns import read_table

REQUIRED = ("configuration", "mass_g", "status", "no_failure_m_s", "failure_m_s")


def labelled(text):
    label, sep, directory = text.partition("=")
    if not sep or not label or not directory:
        raise argparse.ArgumentTypeError(f"expected LABEL=DIR, found {text!r}")
    return label, directory


def read_thresholds(directory):
    """{(configuration, mass_g): (status, no_failure_m_s, failure_m_s)} of DIR/thresholds.csv;
    exits with the file, line and column on bad input."""
    path = os.path.join(directory, "thresholds.csv")
    if not os.path.isfile(path):
        sys.exit(f"{path}: no such file (run `dermadyn report {directory}` first)")
    header, rows = read_table(path, REQUIRED, "the thresholds.csv of dermadyn report")
    at = {name: header.index(name) for name in REQUIRED}
    out = {}
    for line, row in enumerate(rows, start=2):

        def number(name, allow_empty):
            text = row[at[name]]
            if text == "" and allow_empty:
                return math.nan
            try:
                return float(text)
            except ValueError:
                sys.exit(f"{path}:{line}: column {name}: expected a number, found {text!r}")

        mass = number("mass_g", False)
        key = (row[at["configuration"]], mass)
        if key in out:
            sys.exit(f"{path}:{line}: configuration {key[0]} mass {mass:g} g appears twice")
        out[key] = (row[at["status"]], number("no_failure_m_s", True),
                    number("failure_m_s", True))
    return out


def cell(entry):
    if entry is None:
        return "missing"
    status, below, failed = entry
    if status != "found":
        return status
    return f"{failed:.2f} (no failure {below:.2f})"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--reference", type=labelled, required=True, metavar="LABEL=DIR")
    parser.add_argument("studies", type=labelled, nargs="+", metavar="LABEL=DIR")
    parser.add_argument("--step", type=float, required=True,
                        help="velocity step the thresholds must stay within [m/s]")
    parser.add_argument("--check", action="store_true",
                        help="exit 1 unless every threshold lies within the step")
    args = parser.parse_args()
    if not args.step > 0:
        parser.error(f"--step: expected a positive velocity in m/s, found {args.step:g}")

    ref_label, ref_dir = args.reference
    reference = read_thresholds(ref_dir)
    studies = [(label, read_thresholds(d)) for label, d in args.studies]

    head = ["configuration", "mass (g)", f"{ref_label} (m/s)"]
    for label, _ in studies:
        head += [f"{label} (m/s)", f"{label} - {ref_label}"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    worst = {label: 0.0 for label, _ in studies}
    unmatched = {label: 0 for label, _ in studies}
    for key in sorted(reference):
        ref = reference[key]
        row = [key[0], f"{key[1]:g}", cell(ref)]
        for label, table in studies:
            entry = table.get(key)
            row.append(cell(entry))
            if ref[0] == "found" and entry is not None and entry[0] == "found":
                diff = entry[2] - ref[2]
                worst[label] = max(worst[label], abs(diff))
                row.append(f"{diff:+.2f}")
            else:
                unmatched[label] += 1
                row.append("-")
        print("| " + " | ".join(row) + " |")
    print()
    ok = True
    for label, _ in studies:
        within = worst[label] < args.step and unmatched[label] == 0
        ok = ok and within
        verdict = "within" if within else "NOT within"
        extra = f"; {unmatched[label]} threshold(s) not comparable" if unmatched[label] else ""
        print(f"{label}: largest difference from {ref_label} {worst[label]:.2f} m/s, "
              f"{verdict} the {args.step:g} m/s step{extra}")
    if args.check and not ok:
        sys.exit(1)


if __name__ == "__main__":
    main()
