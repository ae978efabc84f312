#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Print the provenance and the tables of a seacable results file.

Usage: /usr/bin/python3 analysis/read_results.py results.h5
Uses Debian's python3-h5py and python3-numpy (under /usr/bin/python3).
"""
import sys

import h5py


def main(path: str) -> int:
    with h5py.File(path, "r") as f:
        print(f"{path}: {f.attrs['format']} v{f.attrs['format_version']}, "
              f"seacable {f.attrs['seacable_version']} ({f.attrs['git_describe']})")
        for key in ("command_line", "host", "start_time_utc", "end_time_utc", "mpi_ranks", "threads"):
            print(f"  {key}: {f.attrs[key]}")

        def show(name, obj):
            if isinstance(obj, h5py.Dataset):
                units = obj.attrs.get("units")
                print(f"/{name}: shape {obj.shape}" + (f", units {list(units)}" if units is not None else ""))
                if obj.dtype.names:
                    print("  " + " | ".join(obj.dtype.names))
                    for row in obj[:10]:
                        print("  " + " | ".join(
                            v.decode() if isinstance(v, bytes) else f"{v:.6g}" if isinstance(v, float) else str(v)
                            for v in row))
        f.visititems(show)
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
