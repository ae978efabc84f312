#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Plot any study's results file: case statistics with their confidence intervals, a Gumbel probability
plot of a case's maxima, and the kept time series.

Usage: /usr/bin/python3 analysis/plot_study.py results.h5 -o DIR [--metric top_tension_max] [--case 0]
Writes DIR/cases_<metric>.png (mean of the maxima, Gumbel MPM and P90 with their bootstrap intervals, per
case), DIR/gumbel_case<c>_<metric>.png (the case's maxima against the Gumbel reduced variate
-ln(-ln F), F = (i - 0.44) / (n + 0.12) (Gringorten's plotting positions), with the fitted line) and
DIR/series_run<id>.png for each kept run (top tension against time), and prints the files written.
Uses Debian's python3-h5py, -numpy and -matplotlib (under /usr/bin/python3).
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
    parser.add_argument("-o", "--output", required=True)
    parser.add_argument("--metric", default="top_tension_max")
    parser.add_argument("--case", type=int, default=0)
    args = parser.parse_args()
    os.makedirs(args.output, exist_ok=True)
    written = []
    with h5py.File(args.results, "r") as f:
        if "study" not in f or not f["study"].attrs["complete"]:
            print(f"{args.results}: not a complete study's results file", file=sys.stderr)
            return 1
        study = f["study"]
        s = study[f"statistics/{args.metric}/summary"][()]
        runs = study["runs"][()]
        realisations = int(study.attrs["realisations"])
        cases = np.arange(len(s))
        fig, ax = plt.subplots(figsize=(7, 4))
        ax.plot(cases, s["mean"], "o", label="mean of the maxima")
        for name, shift in (("mpm", -0.1), ("p90", 0.1)):
            low, high = s[f"{name}_low"], s[f"{name}_high"]
            ax.errorbar(cases + shift, s[name], yerr=[s[name] - low, high - s[name]], fmt="s", capsize=3,
                        label=f"Gumbel {name.upper()} [bootstrap interval]")
        ax.set_xlabel("case")
        ax.set_ylabel(args.metric)
        ax.grid(True, alpha=0.3)
        ax.legend()
        figure_files.save(fig, args.output, f"cases_{args.metric}.png", written)

        rows = runs[args.case * realisations:(args.case + 1) * realisations]
        x = np.sort(rows[args.metric][rows["status"] == 1])
        n = len(x)
        if n >= 2:
            reduced = -np.log(-np.log((np.arange(1, n + 1) - 0.44) / (n + 0.12)))
            mu, beta = s["gumbel_location"][args.case], s["gumbel_scale"][args.case]
            fig, ax = plt.subplots(figsize=(6, 4))
            ax.plot(reduced, x, "o", label=f"case {args.case}: {n} maxima")
            if np.isfinite(mu) and np.isfinite(beta):
                ax.plot(reduced, mu + beta * reduced, "-", label=f"Gumbel fit (mu {mu:.4g}, beta {beta:.4g})")
            ax.set_xlabel("Gumbel reduced variate -ln(-ln F)")
            ax.set_ylabel(args.metric)
            ax.grid(True, alpha=0.3)
            ax.legend()
            figure_files.save(fig, args.output, f"gumbel_case{args.case}_{args.metric}.png", written)

        if "time_series" in study:
            for name, run in study["time_series"].items():
                series = run["run/time_series"] if "run" in run else run["time_series"]
                fig, ax = plt.subplots(figsize=(7, 3.5))
                ax.plot(series["time"][()], series["top_tension"][()] / 1e3)
                ax.set_xlabel("time [s]")
                ax.set_ylabel("top tension [kN]")
                ax.set_title(name)
                ax.grid(True, alpha=0.3)
                figure_files.save(fig, args.output, f"series_{name.replace('_', '')}.png", written)
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
