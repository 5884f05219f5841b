#include "common/stats/student_t.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/stats/special.h"

namespace skyweave::stats {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// P(T <= -|t|) = I_x(df / 2, 1 / 2) / 2, finite df, with both x and 1 - x formed exactly.
double lower_tail(double t, double df) {
  const double t2 = t * t;
  if (std::isinf(t2)) return 0.0;
  return 0.5 * regularized_incomplete_beta(df / (df + t2), t2 / (df + t2), 0.5 * df, 0.5);
}

// f(t) = (1 + t^2 / df)^(-(df + 1) / 2) / (sqrt(df) B(df / 2, 1 / 2)).
double density(double t, double df) {
  return std::exp(-0.5 * (df + 1.0) * std::log1p(t * t / df) - 0.5 * std::log(df) -
                  log_beta(0.5 * df, 0.5));
}

}  // namespace

double student_t_cdf(double t, double df) {
  if (std::isnan(t) || !(df > 0.0)) return kNaN;
  if (std::isinf(df)) return normal_cdf(t);
  const double lower = lower_tail(t, df);
  return t <= 0.0 ? lower : 1.0 - lower;
}

double student_t_quantile(double p, double df) {
  if (!(p >= 0.0 && p <= 1.0) || !(df > 0.0)) return kNaN;
  if (std::isinf(df)) return normal_quantile(p);
  if (p == 0.0) return -kInf;
  if (p == 1.0) return kInf;
  if (p == 0.5) return 0.0;
  // Solve P(T <= t) = q <= 1/2 for t <= 0, where the lower tail is accurate; 1 - p is exact for
  // p >= 1/2. Far in a heavy tail (df near 1 or below) each step only about doubles t, hence the
  // generous bound on the steps; a root beyond the doubles ends at -inf.
  const double q = std::min(p, 1.0 - p);
  double t = normal_quantile(q);
  for (int i = 0; i < 5000 && std::isfinite(t); ++i) {
    const double excess = lower_tail(t, df) - q;
    if (!(excess > 0.0)) break;  // at the root, to rounding (the iterates only fall)
    const double step = excess / density(t, df);
    t -= step;
    if (!(step > 1e-16 * std::abs(t))) break;
  }
  return p < 0.5 ? t : -t;
}

}  // namespace skyweave::stats
