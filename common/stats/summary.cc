#include "common/stats/summary.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/stats/student_t.h"

namespace skyweave::stats {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

double mean(std::span<const double> x) {
  if (x.empty()) return kNaN;
  double sum = 0.0;
  for (const double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

double sample_variance(std::span<const double> x) {
  if (x.size() < 2) return kNaN;
  const double m = mean(x);
  double squares = 0.0, deviations = 0.0;
  for (const double v : x) {
    squares += (v - m) * (v - m);
    deviations += v - m;
  }
  const double n = static_cast<double>(x.size());
  // Never below 0, which rounding could otherwise reach for nearly equal values.
  return std::max(0.0, squares - deviations * deviations / n) / (n - 1.0);
}

Interval t_interval(std::span<const double> x, double confidence) {
  const int n = static_cast<int>(x.size());
  const double m = mean(x);
  if (n < 2) return {m, m, m, kNaN, n};
  if (!(confidence > 0.0 && confidence < 1.0)) return {m, kNaN, kNaN, kNaN, n};
  const double t = student_t_quantile(0.5 * (1.0 + confidence), n - 1.0);
  const double half_width = t * std::sqrt(sample_variance(x) / n);
  return {m, m - half_width, m + half_width, half_width, n};
}

}  // namespace skyweave::stats
