#include "common/bo/expected_improvement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace skyweave::bo {
namespace {

TEST(ExpectedImprovement, AtTheIncumbentIsSigmaTimesPhiOfZero) {
  // mu = f*: u = 0, EI = 0 * Phi(0) + sigma phi(0) = sigma / sqrt(2 pi) = 0.398942 sigma.
  for (double sigma : {0.01, 0.5, 1.0, 3.0}) {
    EXPECT_NEAR(expected_improvement(2.0, sigma * sigma, 2.0), 0.398942 * sigma, 1e-6 * sigma);
  }
  EXPECT_NEAR(normal_pdf(0.0), 0.398942, 1e-6);
}

TEST(ExpectedImprovement, WithoutUncertaintyIsThePositivePartOfTheGain) {
  EXPECT_EQ(expected_improvement(3.0, 0.0, 1.0), 2.0);
  EXPECT_EQ(expected_improvement(1.0, 0.0, 3.0), 0.0);
  EXPECT_EQ(expected_improvement(3.0, 0.0, 1.0, 0.5), 1.5);  // xi lowers the gain
}

// E[max(f - f*, 0)], f ~ N(mu, sigma^2), by composite Simpson over [f*, mu + 12 sigma] (the
// integrand is smooth there and negligible beyond).
double integrate_ei(double mu, double sigma, double best) {
  const double lo = best, hi = std::max(best, mu) + 12.0 * sigma;
  const int n = 20000;  // even
  const double h = (hi - lo) / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double f = lo + i * h;
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += w * (f - best) * normal_pdf((f - mu) / sigma) / sigma;
  }
  return sum * h / 3.0;
}

TEST(ExpectedImprovement, MatchesNumericalIntegration) {
  const double best = 1.0;
  for (const auto& [mu, sigma] : std::initializer_list<std::pair<double, double>>{
           {1.0, 1.0}, {2.5, 0.3}, {0.2, 0.5}, {-1.0, 2.0}, {1.05, 0.01}}) {
    const double closed = expected_improvement(mu, sigma * sigma, best);
    EXPECT_NEAR(closed, integrate_ei(mu, sigma, best), 1e-9 + 1e-7 * closed)
        << "mu " << mu << " sigma " << sigma;
  }
}

TEST(ExpectedImprovement, OfTheGpUsesTheBestObservation) {
  Points x(2, 2);
  x << 0.0, 0.0, 1.0, 0.0;
  const GaussianProcess gp(GpParams{1.0, 1e-6}, x, Eigen::Vector2d(1.0, -1.0));
  const Eigen::Vector2d q(0.25, 0.5);
  const Prediction p = gp.predict(q);
  EXPECT_EQ(expected_improvement(gp, q), expected_improvement(p.mean, p.var, 1.0));
}

}  // namespace
}  // namespace skyweave::bo
