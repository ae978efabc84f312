// SPDX-License-Identifier: MIT
// The linear dispersion relation omega^2 = g k tanh(k h): wave number from frequency and depth.
#pragma once

namespace seacable::waves {

/// The wave number k [rad/m] with omega^2 = g k tanh(k h), for omega [rad/s] > 0, depth h [m] > 0 or
/// +infinity (deep water, k = omega^2 / g), gravity g [m/s^2]. Newton's method from Fenton and McKee's
/// explicit approximation; the relative residual is below 1e-14.
[[nodiscard]] double wave_number(double omega, double depth, double gravity);

}  // namespace seacable::waves
