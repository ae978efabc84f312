#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Plot the natural modes of a `seacable modes CASE -o modes.h5` results file.

Usage: /usr/bin/python3 analysis/plot_modes.py modes.h5 -o DIR [--count N]
Writes DIR/mode_shapes.png (the first N mode shapes, default 6, drawn on the static equilibrium in the
vertical plane of the line, each scaled to a tenth of the line's extent, the component out of that plane
dashed) and DIR/mode_frequencies.png (frequency of each mode, coloured by its axial share), and prints the
files written. Uses Debian's python3-h5py, -numpy and -matplotlib (under /usr/bin/python3).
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
    parser.add_argument("--count", type=int, default=6, help="mode shapes to draw")
    args = parser.parse_args()
    with h5py.File(args.results, "r") as f:
        if "modes" not in f:
            print(f"{args.results}: no /modes group (not a modes results file)", file=sys.stderr)
            return 1
        g = f["modes"]
        table = g["table"][()]
        shapes = g["shapes"][()]
        nodes = g["node_positions"][()]
        free = g["free_node_index"][()]
    if shapes.shape != (len(table), 3 * len(free)):
        print(f"{args.results}: shapes {shapes.shape} do not match {len(table)} modes of {len(free)} nodes",
              file=sys.stderr)
        return 1
    os.makedirs(args.output, exist_ok=True)
    # The vertical plane of the line: its horizontal principal direction.
    horizontal = nodes[:, :2] - nodes[:, :2].mean(axis=0)
    _, _, vt = np.linalg.svd(horizontal, full_matrices=False)
    along = np.array([vt[0, 0], vt[0, 1], 0.0]) if np.ptp(horizontal) > 1e-9 else np.array([1.0, 0.0, 0.0])
    across = np.cross([0.0, 0.0, 1.0], along)
    s_static = nodes @ along
    extent = max(np.ptp(s_static), np.ptp(nodes[:, 2]), 1e-9)

    count = min(args.count, len(table))
    fig, axes = plt.subplots(1, max(count, 1), figsize=(2.6 * max(count, 1), 4.5), sharey=True, squeeze=False)
    for j in range(count):
        ax = axes[0, j]
        phi = shapes[j].reshape(-1, 3)
        u = np.zeros_like(nodes)
        u[free] = phi
        scale = 0.1 * extent / max(np.abs(u).max(), 1e-300)
        ax.plot(s_static, nodes[:, 2], color="0.7", lw=1.0, label="static")
        ax.plot(s_static + scale * (u @ along), nodes[:, 2] + scale * u[:, 2], color="C0", lw=1.6, label="in plane")
        ax.plot(s_static + scale * (u @ across), nodes[:, 2], color="C3", lw=1.0, ls="--", label="out of plane")
        row = table[j]
        ax.set_title(f"mode {row['mode']}: {row['frequency']:.4g} Hz\naxial {100 * row['axial_share']:.0f} %",
                     fontsize=9)
        ax.set_xlabel("horizontal m")
        ax.set_aspect("equal", adjustable="datalim")
    axes[0, 0].set_ylabel("z m")
    axes[0, 0].legend(fontsize=7, loc="best")
    fig.tight_layout()
    shapes_png = os.path.join(args.output, "mode_shapes.png")
    fig.savefig(shapes_png, dpi=90)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4))
    points = ax.scatter(table["mode"], table["frequency"], c=table["axial_share"], cmap="viridis", vmin=0, vmax=1,
                        s=30)
    fig.colorbar(points, ax=ax, label="axial share")
    ax.set_xlabel("mode")
    ax.set_ylabel("natural frequency Hz")
    ax.set_yscale("log")
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    freq_png = os.path.join(args.output, "mode_frequencies.png")
    fig.savefig(freq_png, dpi=90)
    plt.close(fig)
    print(shapes_png)
    print(freq_png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
