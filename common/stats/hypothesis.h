// Two-sided tests of "sample a and sample b come from the same place", e.g. one metric over the
// seeds of two algorithms, each with an effect size whose sign says which way: positive when a
// tends to be larger.
//
// welch_t_test(a, b): Welch's t test for a difference of means without assuming equal variances
//   (Welch 1947; the df of Satterthwaite 1946):
//     v_a = s_a^2 / n_a, v_b = s_b^2 / n_b (s^2 the sample variances), t = (mean_a - mean_b) /
//     sqrt(v_a + v_b), df = (v_a + v_b)^2 / (v_a^2 / (n_a - 1) + v_b^2 / (n_b - 1)),
//     p = 2 P(T_df <= -|t|).
//   Effect size Hedges' g (Hedges 1981), "hedges_g": (mean_a - mean_b) / s_pooled times the exact
//   small-sample correction J(m) = Gamma(m / 2) / (sqrt(m / 2) Gamma((m - 1) / 2)),
//   m = n_a + n_b - 2, s_pooled^2 = ((n_a - 1) s_a^2 + (n_b - 1) s_b^2) / m. (The pooled s assumes
//   equal variances where the test does not; it is the usual standardized difference.)
//   Needs n_a, n_b >= 2, else every number is NaN. Both samples constant (both variances 0): no
//   spread to measure the difference against, so the difference is certain: equal means give
//   t = 0, p = 1, g = 0; different means give t = g = +-inf, p = 0; df = NaN either way.
//
// mann_whitney_u(a, b): the Mann-Whitney U test (Mann & Whitney 1947; Wilcoxon 1945), rank based,
//   for "a tends to be larger or smaller than b". statistic = U of a = #{(i, j): a_i > b_j} +
//   #{(i, j): a_i = b_j} / 2 (from midranks), df = NaN.
//   p exact when no value occurs twice in a and b together and n_a + n_b <= 40: the null
//   distribution of U counted over all C(n_a + n_b, n_a) rank sets (by dynamic programming), and
//   p = min(1, 2 min(P(U <= u), P(U >= u))). Otherwise the normal approximation with the tie
//   correction and the continuity correction:
//     mu = n_a n_b / 2, sigma^2 = n_a n_b / 12 ((N + 1) - sum_ties (t^3 - t) / (N (N - 1))),
//     z = max(0, |U - mu| - 1/2) / sigma, p = 2 (1 - Phi(z)), N = n_a + n_b,
//   and p = 1 when every value is the same (sigma = 0).
//   Effect size the rank-biserial correlation (Kerby 2014), "rank_biserial":
//   r = 2 U / (n_a n_b) - 1, in [-1, 1], the probability that a draw of a beats one of b minus the
//   reverse. Needs n_a, n_b >= 1, else every number is NaN.
//
// The values are taken to be finite.
#pragma once

#include <span>
#include <string>

namespace skyweave::stats {

struct TestResult {
  double statistic;
  double df;  // degrees of freedom, NaN where the test has none
  double p_value;
  double effect_size;
  std::string effect_name;
};

TestResult welch_t_test(std::span<const double> a, std::span<const double> b);
TestResult mann_whitney_u(std::span<const double> a, std::span<const double> b);

}  // namespace skyweave::stats
