// erfc: 1 - erf(x) by the Maclaurin series of erf for |x| < 1/2; beyond, exp(-x^2) erfcx(x)
// with erfcx(x) = exp(x^2) erfc(x) from Chebyshev series on [2^(i-1), 2^i) (the table is
// written by scripts/erfcx_chebyshev.py); erfc(-x) = 2 - erfc(x).
#include <bit>
#include <cmath>
#include <cstdint>

#include "common/math/elementary.h"
#include "common/math/erfcx_chebyshev.h"
#include "common/math/series.h"

namespace skyweave::math {
namespace {

constexpr double kTwoOverSqrtPi = 0x1.20dd750429b6dp+0;
// erfc(x) < 2^-1075 (rounds to 0) for x > 27.3.
constexpr double kErfcZero = 27.3;

// (-1)^n / (n! (2n + 1)) for n = 1..14: erf(x) = 2/sqrt(pi) x (1 + x^2 (...)), x^2 < 1/4.
constexpr auto kErfTail = [] {
  std::array<double, 14> c{};
  double factorial = 1.0;
  for (int n = 1; n <= 14; ++n) {
    factorial *= n;
    c[n - 1] = (n % 2 ? -1.0 : 1.0) / (factorial * (2 * n + 1));
  }
  return c;
}();

double erfcx_chebyshev(double x) {
  int e = 0;
  std::frexp(x, &e);  // x in [2^(e-1), 2^e)
  const double a = std::ldexp(1.0, e - 1);
  const double b = 2.0 * a;
  const auto& c = detail::kErfcxSeries[static_cast<std::size_t>(e)];
  const double t = (2.0 * x - (a + b)) / (b - a);
  // Clenshaw's recurrence for sum c_k T_k(t).
  double b1 = 0.0;
  double b2 = 0.0;
  for (std::size_t k = c.size() - 1; k > 0; --k) {
    const double b0 = 2.0 * t * b1 - b2 + c[k];
    b2 = b1;
    b1 = b0;
  }
  return t * b1 - b2 + c[0];
}

// exp(-x^2) with x^2 split exactly: x = hi + lo with hi of 26 bits, x^2 = hi^2 + lo (x + hi),
// hi^2 exact; one rounded square would cost up to x^2 ulp.
double exp_minus_square(double x) {
  const double hi = std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) & ~((1ULL << 27) - 1));
  const double lo = x - hi;
  return exp(-hi * hi) * exp(-lo * (x + hi));
}

}  // namespace

double erfc(double x) {
  if (std::isnan(x)) return x;
  if (std::fabs(x) < 0.5) {
    const double z = x * x;
    return 1.0 - kTwoOverSqrtPi * (x + x * z * horner(kErfTail, z));
  }
  if (x < 0.0) return 2.0 - erfc(-x);
  if (x > kErfcZero) return 0.0;
  return exp_minus_square(x) * erfcx_chebyshev(x);
}

}  // namespace skyweave::math
