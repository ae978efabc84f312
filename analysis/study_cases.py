#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Summarise a study's results file per case, and optionally plot a metric's extremes against Hs.

Usage: /usr/bin/python3 analysis/study_cases.py results.h5 [--metric top_tension_max] [--plot out.png]
Uses Debian's python3-h5py, -numpy and -matplotlib (under /usr/bin/python3). Checks what it reads: the
run table's rows of each case against the case table's counts, so a damaged file is noticed.
"""
import argparse
import sys

import h5py
import numpy as np


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results")
    parser.add_argument("--metric", default="top_tension_max")
    parser.add_argument("--plot")
    args = parser.parse_args()
    with h5py.File(args.results, "r") as f:
        study = f["study"]
        if not study.attrs["complete"]:
            print(f"{args.results}: the study is not complete; resume it first", file=sys.stderr)
            return 1
        runs = study["runs"][()]
        cases = study["cases"][()]
        stats = study[f"statistics/{args.metric}/summary"][()]
        factors = [p.decode() if isinstance(p, bytes) else p for p in study.attrs["factors"]]
        designs = study["design_values"][()]
        realisations = int(study.attrs["realisations"])
        print(f"{study.attrs['name']}: {len(cases)} cases x {realisations} realisations; metric {args.metric}")
        for c, s in zip(cases, stats):
            rows = runs[c["case_id"] * realisations:(c["case_id"] + 1) * realisations]
            ok = rows[rows["status"] == 1]
            assert len(ok) == c["runs_ok"], f"case {c['case_id']}: run table and case table disagree"
            assert np.isclose(ok[args.metric].mean(), s["mean"], rtol=1e-12), "statistics do not match the runs"
            values = ", ".join(f"{name} = {v:g}" for name, v in zip(factors, designs[c["design"]]))
            print(f"  case {c['case_id']:3d} ({values}) Hs {c['hs']:.3g} m Tp {c['tp']:.3g} s "
                  f"dir {np.degrees(c['heading']):.0f} deg: mean {s['mean']:.6g}, MPM {s['mpm']:.6g} "
                  f"[{s['mpm_low']:.6g}, {s['mpm_high']:.6g}], P(slack) {c['slack_probability']:.2f}")
        if args.plot:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
            fig, ax = plt.subplots()
            for d in np.unique(cases["design"]):
                sel = cases["design"] == d
                ax.errorbar(cases["hs"][sel], stats["mpm"][sel],
                            yerr=[stats["mpm"][sel] - stats["mpm_low"][sel], stats["mpm_high"][sel] - stats["mpm"][sel]],
                            fmt="o", label=f"design {d}")
            ax.set_xlabel("Hs [m]")
            ax.set_ylabel(f"{args.metric} Gumbel MPM")
            ax.legend()
            fig.savefig(args.plot, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
