# SPDX-License-Identifier: MIT
"""The figure-saving step the analysis scripts share: one place for the layout, resolution and closing,
so that every image they write looks alike and no figure stays open. Uses Debian's python3-matplotlib
(under /usr/bin/python3); imported by plot_envelope.py and plot_study.py from this directory."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def save(fig, directory: str, name: str, written: list) -> str:
    """Writes `fig` to DIRECTORY/NAME at 100 dpi with a tight layout, closes it, and appends the path to
    `written` (the list a script prints at the end); returns the path."""
    path = os.path.join(directory, name)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    written.append(path)
    return path
