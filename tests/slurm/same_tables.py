#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Exits 0 when two study results files hold identical tables, bit for bit: the run table (wall times
aside, the one column that rightly differs between runs), the case table, and every metric's summary and
percentiles. Prints the first difference otherwise. Usage: same_tables.py EXPECTED.h5 ACTUAL.h5"""
import sys

import h5py
import numpy as np


def tables(path):
    out = {}
    with h5py.File(path, "r") as f:
        study = f["study"]
        if int(study.attrs["complete"]) != 1:
            raise SystemExit(f"{path}: the study is not complete")
        runs = study["runs"][()]
        runs["wall_time"] = 0.0
        out["runs"] = runs
        out["cases"] = study["cases"][()]
        for metric, group in study["statistics"].items():
            out[f"statistics/{metric}/summary"] = group["summary"][()]
            out[f"statistics/{metric}/percentiles"] = group["percentiles"][()]
    return out


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    expected, actual = (tables(p) for p in sys.argv[1:])
    if expected.keys() != actual.keys():
        raise SystemExit(f"different tables: {sorted(expected.keys() ^ actual.keys())}")
    for name, a in expected.items():
        b = actual[name]
        # Bytes, not values: NaN (no Gumbel fit for a non-maximum metric) must match NaN.
        if a.dtype != b.dtype or a.shape != b.shape or a.tobytes() != b.tobytes():
            rows = [i for i in range(min(len(a), len(b))) if a[i].tobytes() != b[i].tobytes()]
            raise SystemExit(f"{name} differs: shapes {a.shape} / {b.shape}, first rows differing {rows[:5]}")
    print(f"identical: {len(expected)} tables, {len(expected['runs'])} runs")


if __name__ == "__main__":
    main()
