// SPDX-License-Identifier: MIT
// Equivalent linear damping of a quadratic drag k |w| w, w = U + u the relative velocity along one
// direction with mean U and oscillating part u.
#pragma once

namespace seacable::frequency {

/// Harmonic u = a cos(theta): the damping c = b1 / a, b1 the first Fourier coefficient of |w| w, which
/// dissipates per cycle the energy the quadratic drag does (Krolikowski & Gay 1980). U = 0 gives the
/// closed form 8 a / (3 pi); a -> 0 the tangent 2 |U|. Per unit k [m/s].
[[nodiscard]] double harmonic_drag_damping(double mean, double amplitude);

/// Gaussian u of standard deviation sigma: c = E[d(|w| w)/dw] = 2 E|w| (Borgman 1967; the least-squares
/// and the Gaussian-expectation linearisations agree), 2 [sigma sqrt(2/pi) exp(-U^2 / 2 sigma^2) +
/// U erf(U / (sigma sqrt 2))]: sqrt(8/pi) sigma without current. Per unit k [m/s].
[[nodiscard]] double stochastic_drag_damping(double mean, double sigma);

}  // namespace seacable::frequency
