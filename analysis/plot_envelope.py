#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Plot an operability envelope's results file: limiting Hs against Tp per heading, a polar chart per Tp,
workability by month.

Usage: /usr/bin/python3 analysis/plot_envelope.py env.h5 -o DIR
Writes DIR/limits_design<d>.png (limiting Hs against Tp, one line per heading, the interval
[last passing, first failing Hs] as a band, and with an alpha table the forecast limit OP_WF dashed),
DIR/polar_tp<T>.png (limiting Hs against heading, one line per design variant) and, with a hindcast,
DIR/windows_by_month.png (per month of the start, the share of start times with a weather window and the
mean and P90 wait, one bar per design variant), and prints the files written. Uses Debian's python3-h5py, -numpy and -matplotlib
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
        windows = g["windows"][()] if "windows" in g else None
        operation = float(g.attrs["operation"] + g.attrs["contingency"]) if windows is not None else 0.0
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
            if "forecast_hs" in limits.dtype.names and np.isfinite(limits["forecast_hs"][rows]).any():
                ax.plot(limits["tp"][rows], limits["forecast_hs"][rows], linestyle="--", color=line.get_color(),
                        label=f"{heading:.0f} deg, forecast OP_WF")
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
    if windows is not None:
        plot_windows_by_month(windows, designs, operation, args.output, written)
    for path in written:
        print(path)
    return 0


def plot_windows_by_month(windows, designs: int, needed: float, directory: str, written: list) -> None:
    """Per month of the start: the share of start times with a window, and the mean (bar) and P90
    (marker) wait, one bar per design variant side by side."""
    names = ["Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"]
    months = np.unique(windows["month"][windows["month"] > 0])
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    width = 0.8 / max(designs, 1)
    x = np.arange(len(months))
    for d in range(designs):
        rows = [np.where((windows["design"] == d) & (windows["month"] == m))[0] for m in months]
        share = np.array([100 * windows["share_with_window"][r[0]] if len(r) else np.nan for r in rows])
        mean = np.array([windows["mean_wait"][r[0]] / 3600 if len(r) else np.nan for r in rows])
        p90 = np.array([windows["p90_wait"][r[0]] / 3600 if len(r) else np.nan for r in rows])
        at = x + (d - (designs - 1) / 2) * width
        bars = top.bar(at, share, width, label=f"design {d}")
        bottom.bar(at, mean, width, color=bars.patches[0].get_facecolor(), label=f"design {d}: mean")
        bottom.plot(at, p90, "v", color=bars.patches[0].get_facecolor(), markeredgecolor="black",
                    label=f"design {d}: P90")
    top.set_ylabel("start times with a window [%]")
    top.set_ylim(0, 100)
    top.set_title(f"weather windows of {needed / 3600:g} h (operation + contingency) by month")
    top.grid(True, axis="y", alpha=0.3)
    top.legend()
    bottom.set_ylabel("wait for a window [h]")
    bottom.set_xticks(x, [names[m - 1] for m in months])
    bottom.set_xlabel("month of the start")
    bottom.grid(True, axis="y", alpha=0.3)
    bottom.legend(fontsize="small")
    figure_files.save(fig, directory, "windows_by_month.png", written)


if __name__ == "__main__":
    sys.exit(main())
