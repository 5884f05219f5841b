// Helpers of the series in this folder: coefficient tables built at compile time and Horner's
// rule, kept apart so that each function file holds only its reduction.
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace skyweave::math {

// c[0] + x (c[1] + x (c[2] + ...)).
template <std::size_t N>
constexpr double horner(const std::array<double, N>& c, double x) {
  double p = c[N - 1];
  for (std::size_t i = N - 1; i-- > 0;) p = c[i] + x * p;
  return p;
}

// 1/n! for n = First..Last, each the division of 1 by n! rounded once (n! is exact for n <= 22).
template <int First, int Last>
constexpr std::array<double, Last - First + 1> inverse_factorials() {
  static_assert(First >= 0 && Last <= 22 && First <= Last);
  std::array<double, Last - First + 1> c{};
  double factorial = 1.0;
  for (int n = 1; n < First; ++n) factorial *= n;
  for (int n = First; n <= Last; ++n) {
    if (n > 0) factorial *= n;
    c[n - First] = 1.0 / factorial;
  }
  return c;
}

// p 2^k, as std::ldexp(p, k): one multiplication by 2^k built from its bits where 2^k is a normal
// double (a product rounds once, as ldexp does), ldexp elsewhere. exp's last step, and glibc's
// ldexp (scalbn behind a wrapper) cost as much as the rest of exp in the BO's acquisition.
inline double times_pow2(double p, int k) {
  if (k < -1022 || k > 1023) return std::ldexp(p, k);
  return p * std::bit_cast<double>(static_cast<std::uint64_t>(k + 1023) << 52);
}

}  // namespace skyweave::math
