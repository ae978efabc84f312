#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Exits 0 when two results files hold identical copies of one group (/envelope, /optimization), bit for
bit: every dataset under it, the run tables' wall times aside (the one column that rightly differs between
runs). The group must be complete in both. Prints the first difference otherwise.
Usage: same_group.py GROUP EXPECTED.h5 ACTUAL.h5"""
import sys

import h5py
import numpy as np


def tables(path, group):
    out = {}
    with h5py.File(path, "r") as f:
        g = f[group]
        if int(g.attrs["complete"]) != 1:
            raise SystemExit(f"{path}: /{group} is not complete")

        def take(name, item):
            if isinstance(item, h5py.Dataset):
                data = np.asarray(item[()])  # a scalar (a string) as a 0-d array
                if data.dtype.names and "wall_time" in data.dtype.names:
                    data["wall_time"] = 0.0
                out[name] = data

        g.visititems(take)
    return out


def main():
    if len(sys.argv) != 4:
        raise SystemExit(__doc__)
    group = sys.argv[1]
    expected, actual = (tables(p, group) for p in sys.argv[2:])
    if sorted(expected) != sorted(actual):
        raise SystemExit(f"/{group} datasets differ: {sorted(expected)} / {sorted(actual)}")
    for name, a in expected.items():
        b = actual[name]
        if a.dtype.kind == "O":  # variable-length strings: by value (their bytes are pointers)
            if a.shape != b.shape or a.tolist() != b.tolist():
                raise SystemExit(f"/{group}/{name} differs: {a.tolist()} / {b.tolist()}")
            continue
        # Bytes, not values: NaN (a limit below the range, no alpha) must match NaN.
        if a.dtype != b.dtype or a.shape != b.shape or a.tobytes() != b.tobytes():
            rows = [i for i in range(min(len(a), len(b))) if a[i].tobytes() != b[i].tobytes()]
            raise SystemExit(f"/{group}/{name} differs: shapes {a.shape} / {b.shape}, first rows differing {rows[:5]}")
    print(f"identical: /{group}, {len(expected)} datasets")


if __name__ == "__main__":
    main()
