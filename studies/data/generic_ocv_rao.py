#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Writes generic_ocv_rao.csv: approximate displacement RAOs of a generic 120 m offshore construction vessel.
#
# Where the numbers come from: not from a diffraction (BEM) analysis and not from any real ship. Each DOF is
# a single-degree-of-freedom response to a Froude-Krylov-type excitation of a box-shaped hull, derived here
# so that the long-wave limits are exact (the ship follows the wave surface) and the resonances sit where
# such vessels have them. Use it for studies of method and for tests, and a BEM RAO set of the real vessel
# for design work. docs/waves-and-vessel.md gives the derivation.
#
#   x_j = F_j / C_j / (1 - (w/w_j)^2 + 2 i z_j w/w_j)             heave, roll, pitch (lead phase, e^{iwt})
#   F3/C33 = e^{-kT} sinc(pL/2) sinc(qB/2)                          mean elevation over the waterplane
#   F5/C55 = i p e^{-kT} S1(pL/2) sinc(qB/2)                        mean wave slope along x, sign: bow down
#   F4/C44 = -i q e^{-kT} S1(qB/2) sinc(pL/2)                       mean wave slope along y, sign: starboard down
#   surge = -i cos(b) A,  sway = -i sin(b) A,  A = (1 - e^{-kT})/(kT) sinc(pL/2) sinc(qB/2)
#                                                                   mean particle displacement over the hull
#   yaw = 0 (the model has no yaw moment)
# with p = k cos b, q = k sin b, k = w^2/g (deep water), b the heading of wave travel from the bow towards
# port, sinc(u) = sin(u)/u and S1(u) = 3 (sin u - u cos u)/u^3 (the normalised first moment, 1 at u = 0).
import cmath
import math

RHO, G = 1025.0, 9.81
L, B, T = 120.0, 24.0, 7.0          # m: waterline length, beam, draught
CB, CWP, CIL = 0.70, 0.82, 0.70     # block, waterplane and waterplane-inertia coefficients
GM_T = 2.0                          # m: transverse metacentric height (loaded, crane in use)
KXX, KYY = 0.38 * B, 0.25 * L       # m: radii of gyration in roll and pitch
ADDED = {"heave": 0.8, "roll": 0.2, "pitch": 1.0}   # added mass / inertia as a fraction of the rigid body's
ZETA = {"heave": 0.20, "roll": 0.06, "pitch": 0.20} # damping ratios; roll includes viscous and bilge-keel damping

MASS = RHO * CB * L * B * T
VOLUME = MASS / RHO
W_HEAVE = math.sqrt(RHO * G * CWP * L * B / ((1 + ADDED["heave"]) * MASS))
W_ROLL = math.sqrt(RHO * G * VOLUME * GM_T / ((1 + ADDED["roll"]) * MASS * KXX**2))
GM_L = CIL * L**3 * B / 12.0 / VOLUME
W_PITCH = math.sqrt(RHO * G * VOLUME * GM_L / ((1 + ADDED["pitch"]) * MASS * KYY**2))


def sinc(u):
    return 1.0 - u * u / 6.0 if abs(u) < 1e-4 else math.sin(u) / u


def s1(u):
    return 1.0 - u * u / 10.0 if abs(u) < 1e-3 else 3.0 * (math.sin(u) - u * math.cos(u)) / u**3


def sdof(w, wn, zeta):
    r = w / wn
    return 1.0 / complex(1.0 - r * r, 2.0 * zeta * r)


def raos(w, beta):
    k = w * w / G
    p, q = k * math.cos(beta), k * math.sin(beta)
    smith = math.exp(-k * T)
    mean_displacement = (1.0 - smith) / (k * T) * sinc(p * L / 2) * sinc(q * B / 2)
    surge = -1j * math.cos(beta) * mean_displacement
    sway = -1j * math.sin(beta) * mean_displacement
    heave = smith * sinc(p * L / 2) * sinc(q * B / 2) * sdof(w, W_HEAVE, ZETA["heave"])
    roll = -1j * q * smith * s1(q * B / 2) * sinc(p * L / 2) * sdof(w, W_ROLL, ZETA["roll"])
    pitch = 1j * p * smith * s1(p * L / 2) * sinc(q * B / 2) * sdof(w, W_PITCH, ZETA["pitch"])
    return [surge, sway, heave, roll, pitch, 0j]


def main():
    lines = [
        "# Generic offshore construction vessel: approximate 6-DOF displacement RAOs (NOT from a BEM analysis).",
        "# Written by generic_ocv_rao.py beside this file, which states and derives the model.",
        f"# L = {L} m, B = {B} m, T = {T} m, Cb = {CB}, displacement {MASS / 1000:.0f} t, GM_T = {GM_T} m, deep water.",
        f"# Natural periods: heave {2 * math.pi / W_HEAVE:.2f} s, roll {2 * math.pi / W_ROLL:.2f} s, "
        f"pitch {2 * math.pi / W_PITCH:.2f} s; damping ratios heave {ZETA['heave']}, roll {ZETA['roll']}, "
        f"pitch {ZETA['pitch']}.",
        "# Axes: x forward, y to port, z up, origin on the waterline amidships. Heading: direction the waves",
        "# travel towards, from the bow towards port (180 = head seas). Phase lead in degrees: x = A cos(w t + p)",
        "# for a wave crest at the origin at t = 0. Translations m/m, rotations deg/m; omega in rad/s.",
        "omega,heading,surge_amp,surge_phase,sway_amp,sway_phase,heave_amp,heave_phase,roll_amp,roll_phase,"
        "pitch_amp,pitch_phase,yaw_amp,yaw_phase",
    ]
    for ih in range(24):
        heading = 15.0 * ih
        for iw in range(60):
            w = 0.05 * (iw + 1)
            fields = [f"{w:.2f}", f"{heading:.0f}"]
            for j, h in enumerate(raos(w, math.radians(heading))):
                h = 0j if abs(h) < 1e-9 else h  # cos(90 deg) round-off, not a response
                amplitude = abs(h) * (180.0 / math.pi if j >= 3 else 1.0)
                phase = math.degrees(cmath.phase(h)) if h != 0 else 0.0
                fields += [f"{amplitude:.6g}", f"{phase:.4f}"]
            lines.append(",".join(fields))
    with open(__file__.replace(".py", ".csv"), "w") as out:
        out.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
