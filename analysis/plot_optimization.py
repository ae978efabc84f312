#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Plot an optimisation's results file: the history, and the evaluated designs over the objective.

Usage: /usr/bin/python3 analysis/plot_optimization.py opt.h5 -o DIR
Writes DIR/history.png (objective against evaluation, one colour per start, feasible points filled,
infeasible hollow, failed ones as crosses at the top; the best feasible so far as a line; the validation
figures of each start's starting and best design as diamonds at the end) and DIR/points.png (the first two
variables of every evaluation, coloured by objective, each start's path, its best starred; with one
variable: objective against it) and prints the files written. Uses Debian's python3-h5py, -numpy and
-matplotlib (under /usr/bin/python3).
"""
import argparse
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results")
    parser.add_argument("-o", "--output", required=True, help="directory for the images")
    args = parser.parse_args()
    with h5py.File(args.results, "r") as f:
        if "optimization" not in f:
            print(f"{args.results}: no /optimization group (not an optimisation's results file)", file=sys.stderr)
            return 1
        g = f["optimization"]
        history = g["history"][()]
        x = g["history_x"][()]
        validation = g["validation"][()]
        starts = g["starts"][()]
        names = [v.decode() if isinstance(v, bytes) else str(v) for v in g.attrs["variables"]]
        objective_text = g.attrs["objective"]
        objective_text = objective_text.decode() if isinstance(objective_text, bytes) else str(objective_text)
        minimise = (g.attrs["goal"].decode() if isinstance(g.attrs["goal"], bytes) else str(g.attrs["goal"])) == "minimise"
    if len(history) == 0 or x.shape[0] != len(history):
        print(f"{args.results}: an empty or inconsistent history", file=sys.stderr)
        return 1
    os.makedirs(args.output, exist_ok=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    ok = (history["failed"] == 0)
    feasible = (history["feasible"] == 1)
    objective = np.where(ok, history["objective"], np.nan)
    top = np.nanmax(objective) if np.any(ok) else 1.0

    fig, ax = plt.subplots(figsize=(8, 5))
    for k in range(len(starts)):
        mine = history["start"] == k
        c = colours[k % len(colours)]
        n = history["evaluation"][mine]
        ax.scatter(n[feasible[mine]], objective[mine][feasible[mine]], color=c, s=18, label=f"start {k}")
        hollow = mine & ok & ~feasible
        ax.scatter(history["evaluation"][hollow], objective[hollow], facecolors="none", edgecolors=c, s=18)
        failed = mine & ~ok
        ax.scatter(history["evaluation"][failed], np.full(failed.sum(), top), marker="x", color=c, s=18)
        best = np.full(mine.sum(), np.nan)
        running = np.nan
        for i, (f_, o) in enumerate(zip(feasible[mine], objective[mine])):
            if f_ and (np.isnan(running) or (o < running if minimise else o > running)):
                running = o
            best[i] = running
        ax.step(n, best, where="post", color=c, linewidth=1)
        for which in ("validation_first", "validation_best"):
            v = starts[which][k]
            if v >= 0:
                ax.scatter([len(history)], [validation["objective"][v]], marker="D", color=c, s=30)
    ax.set_xlabel("evaluation")
    ax.set_ylabel("objective")
    ax.set_title(objective_text + "\n(filled: feasible, hollow: infeasible, x: failed, diamonds: validation)",
                 fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    path = os.path.join(args.output, "history.png")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    print(path)

    fig, ax = plt.subplots(figsize=(7, 6))
    if x.shape[1] >= 2:
        s = ax.scatter(x[ok, 0], x[ok, 1], c=objective[ok], cmap="viridis", s=24)
        fig.colorbar(s, ax=ax, label="objective")
        for k in range(len(starts)):
            mine = history["start"] == k
            ax.plot(x[mine, 0], x[mine, 1], color=colours[k % len(colours)], linewidth=0.7, alpha=0.7)
            b = starts["best"][k]
            if b >= 0:
                ax.scatter([x[b, 0]], [x[b, 1]], marker="*", s=200, color=colours[k % len(colours)],
                           edgecolors="black")
        ax.set_xlabel(names[0])
        ax.set_ylabel(names[1])
        if x.shape[1] > 2:
            ax.set_title(f"the first two of {x.shape[1]} variables", fontsize=9)
    else:
        ax.scatter(x[ok, 0], objective[ok], s=24)
        ax.set_xlabel(names[0])
        ax.set_ylabel("objective")
    ax.grid(True, alpha=0.3)
    path = os.path.join(args.output, "points.png")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
