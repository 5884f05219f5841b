#include "common/stats/hypothesis.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "common/stats/special.h"
#include "common/stats/student_t.h"
#include "common/stats/summary.h"

namespace skyweave::stats {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
// Up to 40 values the exact null counts fit a uint64_t exactly (C(40, 20) = 1.4e11) and their
// table is small (at most 21 x 821); seeds come in far fewer.
constexpr int kExactMaxTotal = 40;

// Hedges' J(m) = Gamma(m/2) / (sqrt(m/2) Gamma((m-1)/2)) = sqrt(pi) / (sqrt(m/2) B((m-1)/2, 1/2)),
// through log B, which stays accurate for large m.
double hedges_correction(double m) {
  return std::exp(0.5 * std::log(std::numbers::pi / (0.5 * m)) - log_beta(0.5 * (m - 1.0), 0.5));
}

// P(U <= u) and P(U >= u) for U of a sample of n_a against n_b without ties, u an integer: the
// number of n_a-subsets of the ranks 1..N with each rank sum, U = rank sum - n_a (n_a + 1) / 2.
std::pair<double, double> exact_tails(int n_a, int n_b, std::int64_t u) {
  const int n = n_a + n_b;
  const int max_sum = n * (n + 1) / 2;
  // ways[k][s]: subsets of k of the ranks seen so far with sum s.
  std::vector<std::vector<std::uint64_t>> ways(n_a + 1, std::vector<std::uint64_t>(max_sum + 1));
  ways[0][0] = 1;
  for (int rank = 1; rank <= n; ++rank) {
    for (int k = std::min(rank, n_a); k >= 1; --k) {
      for (int s = max_sum; s >= rank; --s) ways[k][s] += ways[k - 1][s - rank];
    }
  }
  const std::int64_t offset = std::int64_t{n_a} * (n_a + 1) / 2;
  std::uint64_t below = 0, above = 0, total = 0;
  for (int s = 0; s <= max_sum; ++s) {
    const std::uint64_t count = ways[n_a][s];
    total += count;
    if (s - offset <= u) below += count;
    if (s - offset >= u) above += count;
  }
  return {static_cast<double>(below) / total, static_cast<double>(above) / total};
}

}  // namespace

TestResult welch_t_test(std::span<const double> a, std::span<const double> b) {
  TestResult result{kNaN, kNaN, kNaN, kNaN, "hedges_g"};
  if (a.size() < 2 || b.size() < 2) return result;
  const double n_a = a.size(), n_b = b.size();
  const double var_a = sample_variance(a), var_b = sample_variance(b);
  const double difference = mean(a) - mean(b);
  const double share_a = var_a / n_a, share_b = var_b / n_b;
  const double se2 = share_a + share_b;
  if (se2 == 0.0) {
    const bool same = difference == 0.0;
    result.statistic = same ? 0.0 : std::copysign(kInf, difference);
    result.p_value = same ? 1.0 : 0.0;
    result.effect_size = result.statistic;
    return result;
  }
  result.statistic = difference / std::sqrt(se2);
  result.df = se2 * se2 / (share_a * share_a / (n_a - 1.0) + share_b * share_b / (n_b - 1.0));
  result.p_value = std::min(1.0, 2.0 * student_t_cdf(-std::abs(result.statistic), result.df));
  const double m = n_a + n_b - 2.0;
  const double pooled_sd = std::sqrt(((n_a - 1.0) * var_a + (n_b - 1.0) * var_b) / m);
  result.effect_size = hedges_correction(m) * difference / pooled_sd;
  return result;
}

TestResult mann_whitney_u(std::span<const double> a, std::span<const double> b) {
  TestResult result{kNaN, kNaN, kNaN, kNaN, "rank_biserial"};
  if (a.empty() || b.empty()) return result;
  const int n_a = static_cast<int>(a.size()), n_b = static_cast<int>(b.size());
  const int n = n_a + n_b;
  // The pooled sample sorted, each value marked with its sample.
  std::vector<std::pair<double, bool>> pooled;
  pooled.reserve(n);
  for (const double v : a) pooled.emplace_back(v, true);
  for (const double v : b) pooled.emplace_back(v, false);
  std::sort(pooled.begin(), pooled.end());
  // Midranks: the run of equal values at 0-based [i, j) shares the ranks i + 1 .. j.
  double rank_sum_a = 0.0, tie_term = 0.0;
  for (int i = 0; i < n;) {
    int j = i, from_a = 0;
    for (; j < n && pooled[j].first == pooled[i].first; ++j) from_a += pooled[j].second;
    rank_sum_a += from_a * 0.5 * (i + 1 + j);
    const double t = j - i;
    tie_term += t * t * t - t;
    i = j;
  }
  const double pairs = static_cast<double>(n_a) * n_b;
  const double u = rank_sum_a - 0.5 * n_a * (n_a + 1.0);
  result.statistic = u;
  result.effect_size = 2.0 * u / pairs - 1.0;
  if (tie_term == 0.0 && n <= kExactMaxTotal) {
    const auto [below, above] = exact_tails(n_a, n_b, std::llround(u));
    result.p_value = std::min(1.0, 2.0 * std::min(below, above));
    return result;
  }
  const double var = pairs / 12.0 * ((n + 1.0) - tie_term / (static_cast<double>(n) * (n - 1.0)));
  if (!(var > 0.0)) {
    result.p_value = 1.0;
    return result;
  }
  const double z = std::max(0.0, std::abs(u - 0.5 * pairs) - 0.5) / std::sqrt(var);
  result.p_value = std::min(1.0, 2.0 * normal_cdf(-z));
  return result;
}

}  // namespace skyweave::stats
