// A second route to Student t probabilities for the stats tests, sharing nothing with the
// continued fraction of common/stats: int_0^t of the t density by composite Simpson, the constant
// Gamma((df + 1) / 2) / (sqrt(df pi) Gamma(df / 2)) from std::tgamma.
#pragma once

#include <cmath>
#include <numbers>

namespace skyweave::stats::testing {

inline double t_density_integral(double t, double df) {
  const double c =
      std::tgamma(0.5 * (df + 1.0)) / (std::sqrt(df * std::numbers::pi) * std::tgamma(0.5 * df));
  const int n = 20000;  // even
  const double h = t / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double s = i * h;
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += w * c * std::pow(1.0 + s * s / df, -0.5 * (df + 1.0));
  }
  return sum * h / 3.0;
}

}  // namespace skyweave::stats::testing
