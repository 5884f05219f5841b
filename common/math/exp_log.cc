// exp, expm1, log, log2, pow and tanh: argument reduction by powers of two (exact) and Taylor or
// atanh series with enough terms for double precision, evaluated with +, -, *, /.
#include <cmath>
#include <limits>

#include "common/math/elementary.h"
#include "common/math/series.h"

namespace skyweave::math {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// ln 2 = kLn2Hi + kLn2Lo; kLn2Hi has 32 significant bits, so k * kLn2Hi is exact for |k| < 2^21.
constexpr double kLn2Hi = 0x1.62e42fee00000p-1;
constexpr double kLn2Lo = 0x1.a39ef35793c76p-33;
constexpr double kInvLn2 = 0x1.71547652b82fep+0;
constexpr double kSqrtHalf = 0x1.6a09e667f3bcdp-1;
// exp overflows above ln(DBL_MAX) and is 0 below ln of half the smallest subnormal.
constexpr double kExpMax = 0x1.62e42fefa39efp+9;
constexpr double kExpMin = -0x1.74910d52d3052p+9;

// 1/n! for n = 2..13: e^r - 1 - r = r^2 (1/2! + r (1/3! + ...)), |r| <= ln(2)/2.
constexpr auto kExpTail = inverse_factorials<2, 13>();
// 1/n! for n = 2..14 (|x| < 0.35 in expm1).
constexpr auto kExpm1Tail = inverse_factorials<2, 14>();
// 2 / (2k + 1) for k = 1..11: log(1 + f) = 2 atanh(s), s = f / (2 + f), |s| < 0.1716.
constexpr auto kAtanhTail = [] {
  std::array<double, 11> c{};
  for (int k = 1; k <= 11; ++k) c[k - 1] = 2.0 / (2 * k + 1);
  return c;
}();

// x = m 2^e with m in [sqrt(1/2), sqrt(2)); returns log(m) = log(1 + f).
double log_mantissa(double x, int& e) {
  double m = std::frexp(x, &e);
  if (m < kSqrtHalf) {
    m *= 2.0;
    --e;
  }
  const double f = m - 1.0;  // exact (Sterbenz)
  const double s = f / (2.0 + f);
  const double z = s * s;
  const double r = z * horner(kAtanhTail, z);
  const double half_f2 = 0.5 * f * f;
  // 2s = f - s f, so log(1 + f) = 2s + s r = f - (f^2/2 - s (f^2/2 + r)): f is exact and the
  // correction small.
  return f - (half_f2 - s * (half_f2 + r));
}

}  // namespace

double exp(double x) {
  if (std::isnan(x)) return x;
  if (x > kExpMax) return kInf;
  if (x < kExpMin) return 0.0;
  const double k = std::floor(x * kInvLn2 + 0.5);
  const double r = (x - k * kLn2Hi) - k * kLn2Lo;
  const double p = 1.0 + (r + r * r * horner(kExpTail, r));
  return times_pow2(p, static_cast<int>(k));
}

double expm1(double x) {
  if (std::isnan(x)) return x;
  if (std::fabs(x) < 0.35) return x + x * x * horner(kExpm1Tail, x);
  if (x < -40.0) return -1.0;
  return exp(x) - 1.0;
}

double log(double x) {
  if (std::isnan(x) || x == kInf) return x;
  if (x < 0.0) return kNaN;
  if (x == 0.0) return -kInf;
  int e = 0;
  const double log_m = log_mantissa(x, e);
  return e * kLn2Hi + (log_m + e * kLn2Lo);
}

double log2(double x) {
  if (std::isnan(x) || x == kInf) return x;
  if (x < 0.0) return kNaN;
  if (x == 0.0) return -kInf;
  int e = 0;
  const double log_m = log_mantissa(x, e);
  return e + log_m * kInvLn2;
}

double pow(double x, double y) {
  if (y == 0.0 || x == 1.0) return 1.0;
  if (std::isnan(x) || std::isnan(y)) return kNaN;
  if (x < 0.0) {
    if (std::isinf(y)) return pow(-x, y);
    if (std::floor(y) != y) return kNaN;
    const double magnitude = pow(-x, y);
    return std::fmod(y, 2.0) != 0.0 ? -magnitude : magnitude;
  }
  if (x == 0.0) return y > 0.0 ? 0.0 : kInf;
  if (x == kInf) return y > 0.0 ? kInf : 0.0;
  return exp(y * log(x));
}

double tanh(double x) {
  if (std::isnan(x)) return x;
  const double a = std::fabs(x);
  if (a > 22.0) return std::copysign(1.0, x);  // 1 - tanh(22) < 2^-63
  if (a < 0x1.0p-28) return x;
  const double t = expm1(2.0 * a);
  return std::copysign(t / (t + 2.0), x);
}

}  // namespace skyweave::math
