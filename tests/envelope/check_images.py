#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Check that PNG images exist and are not blank: each has at least 1 % of its pixels away from the
background (the most common colour) and at least 3 distinct colours. Prints one line per image and
"images: ok"; exits 1 otherwise."""
import sys

import matplotlib.image as mpimg
import numpy as np


def main() -> int:
    paths = sys.argv[1:]
    if not paths:
        print("no images given", file=sys.stderr)
        return 1
    ok = True
    for path in paths:
        try:
            pixels = mpimg.imread(path)[..., :3].reshape(-1, 3)
        except (OSError, ValueError) as e:
            print(f"{path}: unreadable ({e})")
            ok = False
            continue
        colours, counts = np.unique(np.round(pixels * 255).astype(int), axis=0, return_counts=True)
        drawn = 1.0 - counts.max() / counts.sum()
        good = drawn >= 0.01 and len(colours) >= 3
        print(f"{path}: {len(colours)} colours, {100 * drawn:.1f} % drawn{'' if good else ': BLANK'}")
        ok = ok and good
    print("images: ok" if ok else "images: BLANK OR MISSING")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
