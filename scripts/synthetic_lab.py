#!/usr/bin/python3
"""synthetic_lab.py CURVE.csv OUT_DIR [--seed N] — a raw dogbone record made from a model curve.

CURVE.csv is `dermadyn point` output (time_ms, stretch, eng_stress_MPa): the specimen's true
response. The record is what a lab's rig would give for it: a load cell in kN and two video-
tracked gauge markers in mm, sampled at --rate-hz (5,000 Hz, as the source's), with Gaussian
noise on both, and marker dropouts (NaN runs) as a tracker loses a marker; --rest-ms of the
specimen at rest before the test (the markers tracked before the rig moves); with
--section-sd-mm, the specimen file's width and thickness are measurements (the true ones plus a
normal error of that SD, declared as width_sd_mm and thickness_sd_mm). OUT_DIR gets
record.csv (time_s, load_kN, marker_a_mm, marker_b_mm) and specimen.yaml for
`dermadyn data reduce`. Run with Debian's interpreter (numpy):

    dermadyn point --rate-per-s 1 --stretch 1.9 --steps 400 --out truth.csv
    /usr/bin/python3 scripts/synthetic_lab.py truth.csv lab --seed 3
    dermadyn data reduce lab/specimen.yaml --out reduced
"""
import argparse
import os

import numpy as np


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("curve")
    p.add_argument("out")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--rate-hz", type=float, default=5000.0)
    p.add_argument("--width-mm", type=float, default=6.35)
    p.add_argument("--thickness-mm", type=float, default=3.669)
    p.add_argument("--marker-gauge-mm", type=float, default=20.0)
    p.add_argument("--force-noise", type=float, default=0.002, help="SD as a fraction of the peak")
    p.add_argument("--marker-noise-mm", type=float, default=0.005)
    p.add_argument("--dropouts", type=int, default=3, help="marker b dropouts of 2-10 samples")
    p.add_argument("--rest-ms", type=float, default=0.0, help="at rest before the test starts")
    p.add_argument("--section-sd-mm", type=float, default=0.0,
                   help="SD of the width and thickness measurements (declared in the file)")
    p.add_argument("--cutoff-hz", type=float, default=50.0, help="the reduction's low pass")
    p.add_argument("--orientation", default="parallel", help="to Langer's lines, as tagged")
    p.add_argument("--name", help="the specimen's name (default synthetic-SEED)")
    a = p.parse_args()

    truth = np.genfromtxt(a.curve, delimiter=",", names=True)
    rng = np.random.default_rng(a.seed)
    t_ms = np.arange(0.0, a.rest_ms + truth["time_ms"][-1], 1000.0 / a.rate_hz)
    stretch = np.interp(t_ms - a.rest_ms, truth["time_ms"], truth["stretch"])
    force_n = (np.interp(t_ms - a.rest_ms, truth["time_ms"], truth["eng_stress_MPa"]) * a.width_mm *
               a.thickness_mm)
    force_n += rng.normal(0.0, a.force_noise * force_n.max(), t_ms.size)
    half = 0.5 * a.marker_gauge_mm * stretch
    marker_a = 50.0 - half + rng.normal(0.0, a.marker_noise_mm, t_ms.size)
    marker_b = 50.0 + half + rng.normal(0.0, a.marker_noise_mm, t_ms.size)
    for start in rng.integers(t_ms.size // 10, t_ms.size * 9 // 10, a.dropouts):
        marker_b[start:start + rng.integers(2, 11)] = np.nan
    width, thickness = a.width_mm, a.thickness_mm
    if a.section_sd_mm > 0:  # what the caliper reads
        width += rng.normal(0.0, a.section_sd_mm)
        thickness += rng.normal(0.0, a.section_sd_mm)

    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "record.csv"), "w") as f:
        f.write("# synthetic dogbone record from %s, seed %d\n" % (a.curve, a.seed))
        f.write("time_s,load_kN,marker_a_mm,marker_b_mm\n")
        for row in zip(t_ms / 1000.0, force_n / 1000.0, marker_a, marker_b):
            f.write(",".join("nan" if np.isnan(v) else "%.10g" % v for v in row) + "\n")
    with open(os.path.join(a.out, "specimen.yaml"), "w") as f:
        f.write(
            "specimen: %s\norientation: %s\nwidth_mm: %.10g\nthickness_mm: %.10g\n"
            "record: record.csv\ntime_column: time_s\ntime_unit: s\nforce_column: load_kN\n"
            "force_unit: kN\nmarker_a_column: marker_a_mm\nmarker_b_column: marker_b_mm\n"
            "filter: butterworth\nfilter_order: 4\nfilter_cutoff_hz: %g\n"
            % (a.name or "synthetic-%d" % a.seed, a.orientation, width, thickness, a.cutoff_hz))
        if a.section_sd_mm > 0:
            f.write("width_sd_mm: %g\nthickness_sd_mm: %g\n" % (a.section_sd_mm, a.section_sd_mm))
    print("wrote %s/record.csv (%d rows at %g Hz) and specimen.yaml" % (a.out, t_ms.size, a.rate_hz))


if __name__ == "__main__":
    main()
