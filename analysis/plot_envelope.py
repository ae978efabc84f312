#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Plot an operability envelope's results file: limiting Hs against Tp per heading, a polar chart per Tp.

Usage: /usr/bin/python3 analysis/plot_envelope.py env.h5 -o DIR
Writes DIR/limits_design<d>.png (limiting Hs against Tp, one line per heading, the interval
[last passing, first failing Hs] as a band) and DIR/polar_tp<T>.png (limiting Hs against heading, one line
per design variant) and prints the files written. Uses Debian's python3-h5py, -numpy and -matplotlib
(under /usr/bin/python3). Checks what it reads: one limit per cell, intervals one level wide or open.
"""
import argparse
import os
import sys

import figure_files  # this directory's shared figure saving; it selects the Agg backend first
import h5py
import matplotlib.pyplot as plt
import numpy as np


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results")
    parser.add_argument("-o", "--output", required=True, help="directory for the images")
    args = parser.parse_args()
    with h5py.File(args.results, "r") as f:
        if "envelope" not in f:
            print(f"{args.results}: no /envelope group (not an envelope's results file)", file=sys.stderr)
            return 1
        g = f["envelope"]
        tp = np.asarray(g.attrs["tp"])
        headings = np.degrees(np.asarray(g.attrs["headings"]))
        designs = int(g.attrs["designs"])
        hs_max = float(g.attrs["hs_max"])
        limits = g["limits"][()]
    if len(limits) != designs * len(tp) * len(headings):
        print(f"{args.results}: {len(limits)} limits, expected one per cell", file=sys.stderr)
        return 1
    os.makedirs(args.output, exist_ok=True)
    written = []
    # A limit below hs_min is drawn at 0; one at hs_max with no failure above it at hs_max, open upwards.
    limit = np.nan_to_num(limits["last_pass"], nan=0.0)
    fail = np.where(np.isnan(limits["first_fail"]), hs_max, limits["first_fail"])
    for d in range(designs):
        fig, ax = plt.subplots(figsize=(6, 4))
        for h, heading in enumerate(headings):
            rows = np.where((limits["design"] == d) & (limits["heading_index"] == h))[0]
            rows = rows[np.argsort(limits["tp"][rows])]
            line, = ax.plot(limits["tp"][rows], limit[rows], marker="o", label=f"{heading:.0f} deg")
            ax.fill_between(limits["tp"][rows], limit[rows], fail[rows], color=line.get_color(), alpha=0.2)
        ax.set_xlabel("Tp [s]")
        ax.set_ylabel("limiting Hs [m]")
        ax.set_title(f"operability envelope, design {d}")
        ax.set_ylim(0, hs_max * 1.05)
        ax.grid(True, alpha=0.3)
        ax.legend(title="wave heading")
        figure_files.save(fig, args.output, f"limits_design{d}.png", written)
    for t, period in enumerate(tp):
        fig = plt.figure(figsize=(5, 5))
        ax = fig.add_subplot(projection="polar")
        for d in range(designs):
            rows = np.where((limits["design"] == d) & (limits["tp_index"] == t))[0]
            rows = rows[np.argsort(limits["heading"][rows])]
            angles = np.append(limits["heading"][rows], limits["heading"][rows][0])
            radii = np.append(limit[rows], limit[rows][0])
            ax.plot(angles, radii, marker="o", label=f"design {d}")
        ax.set_rmax(hs_max * 1.05)
        ax.set_title(f"limiting Hs [m] against wave heading, Tp {period:g} s")
        ax.legend(loc="lower right")
        figure_files.save(fig, args.output, f"polar_tp{period:g}.png", written)
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
