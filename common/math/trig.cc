// sin, cos and atan2: reduction by multiples of pi/2 (pi/2 in three parts, Cody and Waite) to
// [-pi/4, pi/4], Taylor series there; atan by atan(t) = pi/4 + atan((t - 1) / (t + 1)) to
// |t| <= tan(pi/8).
#include <cmath>
#include <cstdint>
#include <limits>

#include "common/math/elementary.h"
#include "common/math/series.h"

namespace skyweave::math {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
// pi/2 = kPio2A + kPio2B + kPio2C; A and B have 33 significant bits, so k * A and k * B are
// exact for |k| < 2^20.
constexpr double kPio2A = 0x1.921fb54400000p+0;
constexpr double kPio2B = 0x1.0b4611a600000p-34;
constexpr double kPio2C = 0x1.3198a2e037073p-69;
constexpr double kReduceMax = 0x1.0p+20;
// pi, pi/2, pi/4 rounded, and what the rounding left out.
constexpr double kPiHi = 0x1.921fb54442d18p+1;
constexpr double kPiLo = 0x1.1a62633145c07p-53;
constexpr double kPio2Hi = 0x1.921fb54442d18p+0;
constexpr double kPio2Lo = 0x1.1a62633145c07p-54;
constexpr double kPio4Hi = 0x1.921fb54442d18p-1;
constexpr double kPio4Lo = 0x1.1a62633145c07p-55;
constexpr double kTanPio8 = 0x1.a827999fcef32p-2;

// (-1)^k / (2k + 1)! for k = 1..8 and (-1)^k / (2k)! for k = 1..9: |r| <= pi/4.
constexpr auto kSinTail = [] {
  std::array<double, 8> c{};
  double factorial = 1.0;
  for (int k = 1; k <= 8; ++k) {
    factorial *= (2 * k) * (2 * k + 1);
    c[k - 1] = (k % 2 ? -1.0 : 1.0) / factorial;
  }
  return c;
}();
constexpr auto kCosTail = [] {
  std::array<double, 9> c{};
  double factorial = 1.0;
  for (int k = 1; k <= 9; ++k) {
    factorial *= (2 * k - 1) * (2 * k);
    c[k - 1] = (k % 2 ? -1.0 : 1.0) / factorial;
  }
  return c;
}();
// (-1)^k / (2k + 1) for k = 1..21: |u| <= tan(pi/8), u^42 / 43 < 2^-58.
constexpr auto kAtanTail = [] {
  std::array<double, 21> c{};
  for (int k = 1; k <= 21; ++k) c[k - 1] = (k % 2 ? -1.0 : 1.0) / (2 * k + 1);
  return c;
}();

double sin_kernel(double r) {
  const double z = r * r;
  return r + r * z * horner(kSinTail, z);
}

double cos_kernel(double r) {
  const double z = r * r;
  return 1.0 + z * horner(kCosTail, z);
}

struct Reduced {
  int quadrant;  // x = quadrant pi/2 + r (mod 2 pi)
  double r;
};

Reduced reduce(double x) {
  if (std::fabs(x) <= kPio4Hi) return {0, x};
  // Beyond 2^20 pi/2 (not reached by any angle of the model) the exact remainder by a rounded
  // 2 pi keeps the result deterministic, at the price of accuracy.
  if (std::fabs(x) >= kReduceMax * kPio2Hi) x = std::fmod(x, 2.0 * kPiHi);
  const double k = std::floor(x * kTwoOverPi + 0.5);
  const double r = ((x - k * kPio2A) - k * kPio2B) - k * kPio2C;
  const auto quadrant = static_cast<std::int64_t>(k) & 3;
  return {static_cast<int>(quadrant), r};
}

// atan(t) for 0 <= t <= 1.
double atan_unit(double t) {
  if (t <= kTanPio8) return t + t * (t * t) * horner(kAtanTail, t * t);
  const double u = (t - 1.0) / (t + 1.0);
  return kPio4Hi + (u + u * (u * u) * horner(kAtanTail, u * u) + kPio4Lo);
}

}  // namespace

double sin(double x) {
  if (!std::isfinite(x)) return kNaN;
  if (x == 0.0) return x;  // keeps the sign of -0
  const Reduced red = reduce(x);
  switch (red.quadrant) {
    case 0:
      return sin_kernel(red.r);
    case 1:
      return cos_kernel(red.r);
    case 2:
      return -sin_kernel(red.r);
    default:
      return -cos_kernel(red.r);
  }
}

double cos(double x) {
  if (!std::isfinite(x)) return kNaN;
  const Reduced red = reduce(x);
  switch (red.quadrant) {
    case 0:
      return cos_kernel(red.r);
    case 1:
      return -sin_kernel(red.r);
    case 2:
      return -cos_kernel(red.r);
    default:
      return sin_kernel(red.r);
  }
}

double atan2(double y, double x) {
  if (std::isnan(x) || std::isnan(y)) return kNaN;
  const double ay = std::fabs(y);
  const double ax = std::fabs(x);
  double a = 0.0;  // the angle of (|x|, |y|) in [0, pi/2]
  if (ay == 0.0) {
    a = 0.0;
  } else if (ax == 0.0 || (std::isinf(ay) && !std::isinf(ax))) {
    a = kPio2Hi;
  } else if (std::isinf(ax)) {
    a = std::isinf(ay) ? kPio4Hi : 0.0;
  } else if (ay <= ax) {
    a = atan_unit(ay / ax);
  } else {
    a = kPio2Hi - (atan_unit(ax / ay) - kPio2Lo);
  }
  if (std::signbit(x)) a = kPiHi - (a - kPiLo);
  return std::copysign(a, y);
}

}  // namespace skyweave::math
