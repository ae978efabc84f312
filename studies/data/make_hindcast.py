#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Writes studies/data/hindcast_synthetic.csv: a SYNTHETIC 3-hourly series of sea states for January to
March 2025, for the weather windows of studies/envelope_lift.toml. Not a real site's: Hs is a 5-day storm
cycle, 2.2 + 1.2 sin(2 pi t / 5 d) m, plus AR(1) noise (3-hour correlation 0.9, std 0.35 m), at least 0.3 m;
Tp = 4.2 sqrt(Hs) + 2.5 s plus noise (std 0.5 s); the direction the waves travel towards swings between
about 40 and 140 degrees with a 9-day period. Seeded (numpy default_rng(2026)), so rerunning it writes the
same file.  Usage: /usr/bin/python3 studies/data/make_hindcast.py
"""
import os

import numpy as np

rng = np.random.default_rng(2026)
hours = np.arange(0, 90 * 24, 3)
days = hours / 24.0
noise = np.zeros(len(hours))
for i in range(1, len(hours)):
    noise[i] = 0.9 * noise[i - 1] + np.sqrt(1 - 0.81) * 0.35 * rng.standard_normal()
hs = np.maximum(0.3, 2.2 + 1.2 * np.sin(2 * np.pi * days / 5.0) + noise)
tp = 4.2 * np.sqrt(hs) + 2.5 + 0.5 * rng.standard_normal(len(hours))
direction = 90.0 + 50.0 * np.sin(2 * np.pi * days / 9.0) + 5.0 * rng.standard_normal(len(hours))
start = np.datetime64("2025-01-01T00:00")
path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "hindcast_synthetic.csv")
with open(path, "w") as f:
    f.write("# SYNTHETIC sea states, not a real site's: written by studies/data/make_hindcast.py\n")
    f.write("time,hs,tp,direction_deg\n")
    for h, a, b, c in zip(hours, hs, tp, direction):
        t = str(start + np.timedelta64(int(h), "h"))[:16]
        f.write(f"{t}Z,{a:.2f},{b:.2f},{c:.1f}\n")
print(path)
