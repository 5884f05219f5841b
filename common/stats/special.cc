#include "common/stats/special.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace skyweave::stats {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
// log sqrt(2 pi)
constexpr double kLogSqrt2Pi = 0.91893853320467274178032973640562;

// Lanczos, g = 7, n = 9 (Godfrey's coefficients): Gamma(z + 1) = sqrt(2 pi) t^(z + 1/2) e^-t A(z),
// t = z + g + 1/2, A(z) = c0 + sum_k c_k / (z + k).
constexpr double kLanczosG = 7.0;
constexpr std::array<double, 9> kLanczos = {
    0.99999999999980993,  676.5203681218851,     -1259.1392167224028,
    771.32342877765313,   -176.61502916214059,   12.507343278686905,
    -0.13857109526572012, 9.9843695780195716e-6, 1.5056327351493116e-7};

// The Stirling remainder log Gamma(x) - [(x - 1/2) log x - x + log sqrt(2 pi)], x >= 100: the
// series 1/(12x) - 1/(360x^3) + 1/(1260x^5) - 1/(1680x^7); the next term is < 1e-19 there.
double stirling_remainder(double x) {
  const double r = 1.0 / x, r2 = r * r;
  return r * (1.0 / 12.0 - r2 * (1.0 / 360.0 - r2 * (1.0 / 1260.0 - r2 / 1680.0)));
}
constexpr double kStirlingFrom = 100.0;

// The continued fraction K of I_x(a, b) = x^a y^b / (a B(a, b)) / K, y = 1 - x (A&S 26.5.8):
//   K = 1 + d1 / (1 + d2 / (1 + d3 / (1 + ...))),
//   d_{2m+1} = -(a + m)(a + b + m) x / ((a + 2m)(a + 2m + 1)),
//   d_{2m}   = m (b - m) x / ((a + 2m - 1)(a + 2m)).
// Where it is used, x < (a + 1) / (a + b + 2), K can be as small as ~2 / (a + b): for a large a
// (a = df / 2 of the t distribution) the leading 1 + d1 cancels all but a few digits, the error
// growing with df (1e-10 at df = 1e7). So it is evaluated as its odd part (Jones & Thron 1980,
// the contraction that pairs the levels),
//   K = (1 + d1) - d1 d2 / ((1 + d3) + d2 - d3 d4 / ((1 + d5) + d4 - d5 d6 / (...))),
// with each 1 + d_{2m+1} near 0 formed from y, where that cancels less:
//   (a + 2m)(a + 2m + 1) - (a + m)(a + b + m) x
//     = a (2m + 1 - b) + m (3m + 2 - b) + (a + m)(a + b + m) y,
// and by the modified Lentz method (Lentz 1976; Thompson & Barnett 1986); now no worse for a
// large a than for a small one.
double beta_continued_fraction(double x, double y, double a, double b) {
  constexpr double kTiny = 1e-300;
  constexpr double kTolerance = 1e-15;
  constexpr int kMaxLevels = 100000;
  const auto guard = [](double v) { return std::abs(v) < kTiny ? kTiny : v; };
  const auto d_odd = [&](double m) {  // d_{2m+1}
    return -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1));
  };
  const auto d_even = [&](double m) {  // d_{2m}
    return m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m));
  };
  // 1 + d_{2m+1} by whichever of the two sums cancels less (the one in y does for large b).
  const auto one_plus_d_odd = [&](double m) {
    const double d = d_odd(m), plain = 1.0 + d;
    const double t1 = a * (2 * m + 1 - b), t2 = m * (3 * m + 2 - b), t3 = (a + m) * (a + b + m) * y;
    const double in_y = t1 + t2 + t3;
    if ((1.0 - d) * std::abs(in_y) <= (std::abs(t1) + std::abs(t2) + t3) * std::abs(plain)) {
      return plain;
    }
    return in_y / ((a + 2 * m) * (a + 2 * m + 1));
  };
  // Lentz on k = b0 + a1 / (b1 + a2 / (b2 + ...)): b0 = 1 + d1, a_m = -d_{2m-1} d_{2m},
  // b_m = (1 + d_{2m+1}) + d_{2m}.
  double k = guard(one_plus_d_odd(0)), c = k, d = 0.0;
  for (int m = 1; m <= kMaxLevels; ++m) {
    const double numerator = -d_odd(m - 1) * d_even(m);
    const double denominator = one_plus_d_odd(m) + d_even(m);
    d = 1.0 / guard(denominator + numerator * d);
    c = guard(denominator + numerator / c);
    const double delta = c * d;
    k *= delta;
    if (std::abs(delta - 1.0) < kTolerance) break;
  }
  return k;
}

// log (x^a y^b / B(a, b)), y = 1 - x. Of x and y one is the caller's and the other rounded,
// unless it is >= 1/2 (then 1 - it is exact): each logarithm takes the one below 1/2, so that a
// large a or b does not multiply the rounding of the other (the t distribution: a = df / 2, x
// near 1). When a and b are both large, the terms of order a + b that cancel are taken out
// first by Stirling's series on all three log-gammas of B:
//   log (x^a y^b / B) = a log1p(e / a) + b log1p(-e / b) + log sqrt(a b / (2 pi (a + b)))
//                       - w(a) - w(b) + w(a + b),   e = b x - a y,
// as x (a + b) / a = 1 + e / a and y (a + b) / b = 1 - e / b.
double log_front(double x, double y, double a, double b) {
  if (std::min(a, b) >= kStirlingFrom) {
    const double e = b * x - a * y;
    return a * std::log1p(e / a) + b * std::log1p(-e / b) + 0.5 * std::log(a * b / (a + b)) -
           kLogSqrt2Pi - stirling_remainder(a) - stirling_remainder(b) + stirling_remainder(a + b);
  }
  const double log_x = x <= 0.5 ? std::log(x) : std::log1p(-y);
  const double log_y = y <= 0.5 ? std::log(y) : std::log1p(-x);
  return a * log_x + b * log_y - log_beta(a, b);
}

// I_x(a, b) where the continued fraction converges fast, x < (a + 1) / (a + b + 2).
double incomplete_beta_by_fraction(double x, double y, double a, double b) {
  return std::exp(log_front(x, y, a, b) - std::log(a)) / beta_continued_fraction(x, y, a, b);
}

}  // namespace

double log_gamma(double x) {
  if (!(x > 0.0)) return kNaN;
  if (std::isinf(x)) return kInf;
  // The approximation is made for x >= 1/2; Gamma(x) = Gamma(x + 1) / x below.
  if (x < 0.5) return log_gamma(x + 1.0) - std::log(x);
  const double z = x - 1.0;
  double sum = kLanczos[0];
  for (std::size_t k = 1; k < kLanczos.size(); ++k) sum += kLanczos[k] / (z + k);
  const double t = z + kLanczosG + 0.5;
  return kLogSqrt2Pi + (z + 0.5) * std::log(t) - t + std::log(sum);
}

double log_beta(double a, double b) {
  if (!(a > 0.0) || !(b > 0.0)) return kNaN;
  double big = std::max(a, b);
  const double small = std::min(a, b);
  // log Gamma(big) - log Gamma(big + small): two nearly equal log-gammas when small << big, so
  // not as their difference. Up to 100 by log Gamma(z) - log Gamma(z + s) = log1p(s / z)
  // + [log Gamma(z + 1) - log Gamma(z + 1 + s)], terms of one sign; from there by Stirling on
  // both, where
  //   (z - 1/2) log z - (z + s - 1/2) log(z + s) + s + w(z) - w(z + s)
  //     = -(z + s - 1/2) log1p(s / z) - s log z + s + w(z) - w(z + s)
  // leaves no difference of two large numbers but the one of order s.
  double difference = 0.0;
  for (; big < kStirlingFrom; big += 1.0) difference += std::log1p(small / big);
  difference += -(big + small - 0.5) * std::log1p(small / big) - small * std::log(big) + small +
                stirling_remainder(big) - stirling_remainder(big + small);
  return log_gamma(small) + difference;
}

double regularized_incomplete_beta(double x, double a, double b) {
  return regularized_incomplete_beta(x, 1.0 - x, a, b);
}

double regularized_incomplete_beta(double x, double y, double a, double b) {
  if (!(a > 0.0) || !(b > 0.0) || !(x >= 0.0 && x <= 1.0) || !(y >= 0.0 && y <= 1.0)) return kNaN;
  if (x == 0.0) return 0.0;
  if (y == 0.0) return 1.0;
  if (x < (a + 1.0) / (a + b + 2.0)) return incomplete_beta_by_fraction(x, y, a, b);
  return 1.0 - incomplete_beta_by_fraction(y, x, b, a);
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z * std::numbers::sqrt2 / 2.0); }

double normal_quantile(double p) {
  if (!(p >= 0.0 && p <= 1.0)) return kNaN;
  if (p == 0.0) return -kInf;
  if (p == 1.0) return kInf;
  if (p == 0.5) return 0.0;
  // Solve Phi(z) = q <= 1/2 for z <= 0, where Phi is accurate; 1 - p is exact for p >= 1/2.
  const double q = std::min(p, 1.0 - p);
  const double log_q = std::log(q);
  double z = -std::sqrt(-2.0 * log_q);
  for (int i = 0; i < 100; ++i) {
    const double cdf = normal_cdf(z);
    const double pdf = std::exp(-0.5 * z * z - kLogSqrt2Pi);
    // Newton on g(z) = log Phi(z) - log q, g'(z) = phi(z) / Phi(z).
    const double step = (log_q - std::log(cdf)) * cdf / pdf;
    if (!(step > 0.0)) break;  // at the root, to rounding (the iterates only rise)
    z += step;
    if (step <= 1e-16 * std::max(1.0, std::abs(z))) break;
  }
  return p < 0.5 ? z : -z;
}

}  // namespace skyweave::stats
