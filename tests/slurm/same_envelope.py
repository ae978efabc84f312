#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Exits 0 when two envelope results files hold identical /envelope tables, bit for bit: the limits (with
their intervals, governing criteria and forecast limits), every evaluated sea state with its criteria, and
the run table (wall times aside, the one column that rightly differs between runs). Prints the first
difference otherwise. Usage: same_envelope.py EXPECTED.h5 ACTUAL.h5"""
import sys

import h5py


def tables(path):
    with h5py.File(path, "r") as f:
        g = f["envelope"]
        if int(g.attrs["complete"]) != 1:
            raise SystemExit(f"{path}: the search is not complete")
        runs = g["runs"][()]
        runs["wall_time"] = 0.0
        return {"limits": g["limits"][()], "sea_states": g["sea_states"][()], "criteria": g["criteria"][()],
                "runs": runs}


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    expected, actual = (tables(p) for p in sys.argv[1:])
    for name, a in expected.items():
        b = actual[name]
        # Bytes, not values: NaN (a limit below the range, no alpha) must match NaN.
        if a.dtype != b.dtype or a.shape != b.shape or a.tobytes() != b.tobytes():
            rows = [i for i in range(min(len(a), len(b))) if a[i].tobytes() != b[i].tobytes()]
            raise SystemExit(f"{name} differs: shapes {a.shape} / {b.shape}, first rows differing {rows[:5]}")
    print(f"identical: {len(expected['limits'])} limits, {len(expected['sea_states'])} sea states, "
          f"{len(expected['runs'])} runs")


if __name__ == "__main__":
    main()
