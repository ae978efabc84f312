// SPDX-License-Identifier: MIT
// sin, cos and exp written branch-free so that loops over wave components vectorise (the C library's are
// scalar calls, and were nearly all of the kinematics cost).
#pragma once

#include <bit>
#include <cstdint>

namespace seacable::waves::detail {

// Adding 1.5 * 2^52 rounds a double of magnitude < 2^51 to an integer (round to nearest) and leaves that
// integer, offset by 2^51, in the low mantissa bits: a rounding and a conversion that vectorise with SSE2.
inline constexpr double round_magic = 6755399441055744.0;

/// The largest |x| for which sin_cos keeps full accuracy: the quadrant count must stay below 2^20 so that
/// its products with the 33-bit parts of pi/2 are exact.
inline constexpr double sin_cos_max_argument = 1.0e6;

/// sin x and cos x for |x| <= sin_cos_max_argument, within 1 to 2 ulp of the exact values (the argument
/// is reduced by a three-part pi/2, fdlibm's constants; the polynomials on [-pi/4, pi/4] are Cephes's
/// minimax fits, relative error below 2.2e-16 there).
inline void sin_cos(double x, double& sin_x, double& cos_x) {
  constexpr double two_over_pi = 6.36619772367581382433e-01;
  constexpr double pio2_1 = 1.57079632673412561417e+00;   // first 33 bits of pi/2
  constexpr double pio2_2 = 6.07710050630396597660e-11;   // next 33 bits
  constexpr double pio2_2t = 2.02226624879595063154e-21;  // pi/2 - pio2_1 - pio2_2
  const double shifted = x * two_over_pi + round_magic;
  const double q = shifted - round_magic;
  const std::uint64_t quadrant = std::bit_cast<std::uint64_t>(shifted);
  const double r = ((x - q * pio2_1) - q * pio2_2) - q * pio2_2t;
  const double z = r * r;
  const double s =
      r + r * z *
              (-1.66666666666666307295e-1 +
               z * (8.33333333332211858878e-3 +
                    z * (-1.98412698295895385996e-4 +
                         z * (2.75573136213857245213e-6 +
                              z * (-2.50507477628578072866e-8 + z * 1.58962301576546568060e-10)))));
  const double c = 1.0 - 0.5 * z +
                   z * z *
                       (4.16666666666665929218e-2 +
                        z * (-1.38888888888730564116e-3 +
                             z * (2.48015872888517045348e-5 +
                                  z * (-2.75573141792967388112e-7 +
                                       z * (2.08757008419747316778e-9 + z * -1.13585365213876817300e-11)))));
  // Quadrant q mod 4 (the offset 2^51 is a multiple of 4): swap in odd quadrants, negate sin in quadrants
  // 2 and 3 and cos in 1 and 2.
  const std::uint64_t odd = 0U - (quadrant & 1U);  // all ones in odd quadrants
  const std::uint64_t s_bits = std::bit_cast<std::uint64_t>(s), c_bits = std::bit_cast<std::uint64_t>(c);
  const std::uint64_t sin_sign = (quadrant & 2U) << 62;
  const std::uint64_t cos_sign = ((quadrant + 1U) & 2U) << 62;
  sin_x = std::bit_cast<double>(((c_bits & odd) | (s_bits & ~odd)) ^ sin_sign);
  cos_x = std::bit_cast<double>(((s_bits & odd) | (c_bits & ~odd)) ^ cos_sign);
}

/// e^x for x <= 0, within 1 to 2 ulp; exactly 0 below -700 (true value < 1e-304, and 2^n stays normal).
inline double exp_nonpositive(double x) {
  constexpr double log2e = 1.44269504088896338700e+00;
  constexpr double ln2_hi = 6.93147180369123816490e-01;  // fdlibm's split of ln 2
  constexpr double ln2_lo = 1.90821492927058770002e-10;
  const double clamped = x < -700.0 ? -700.0 : x;
  const double shifted = clamped * log2e + round_magic;
  const double n = shifted - round_magic;
  const double r = (clamped - n * ln2_hi) - n * ln2_lo;  // |r| <= ln2 / 2
  // Taylor series to r^12: the remainder r^13 / 13! < 1.7e-16 for |r| <= 0.347.
  double p = 1.0 / 479001600.0;
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  // 2^n from the integer in the low bits of `shifted` (n + 2^51 there, n >= -1010).
  const std::uint64_t biased =
      (std::bit_cast<std::uint64_t>(shifted) & 0xFFFFFFFFFFFFFULL) - (1ULL << 51) + 1023U;
  const double scale = std::bit_cast<double>(biased << 52);
  return x < -700.0 ? 0.0 : p * scale;
}

}  // namespace seacable::waves::detail
