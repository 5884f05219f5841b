#include "common/bo/expected_improvement.h"

#include <algorithm>
#include <cmath>

#include "common/math/elementary.h"

namespace skyweave::bo {

double normal_pdf(double u) {
  // 1 / sqrt(2 pi)
  constexpr double kInvSqrt2Pi = 0.398942280401432677939946;
  return kInvSqrt2Pi * math::exp(-0.5 * u * u);
}

// erfc rather than 1 + erf keeps the lower tail accurate, where EI of unpromising points lives.
double normal_cdf(double u) { return 0.5 * math::erfc(-u * M_SQRT1_2); }

double expected_improvement(double mean, double var, double best, double xi) {
  const double gain = mean - best - xi;
  const double sigma = std::sqrt(std::max(var, 0.0));
  if (sigma <= 0.0) return std::max(gain, 0.0);
  const double u = gain / sigma;
  // Far in the lower tail both terms underflow to zero; the clamp removes the tiny negative
  // values that their cancellation can leave.
  return std::max(0.0, gain * normal_cdf(u) + sigma * normal_pdf(u));
}

double expected_improvement(const GaussianProcess& gp, const Eigen::Vector2d& query, double xi) {
  const Prediction p = gp.predict(query);
  return expected_improvement(p.mean, p.var, gp.best_y(), xi);
}

}  // namespace skyweave::bo
