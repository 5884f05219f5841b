#include "launcher/figures/learning_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "common/stats/summary.h"
#include "launcher/figures/run_table.h"

namespace skyweave {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> ys(std::span<const Point> points) {
  std::vector<double> out;
  for (const Point& p : points) out.push_back(p.y);
  return out;
}

}  // namespace

double final_reward(std::span<const Point> evaluations) {
  if (evaluations.empty()) return kNaN;
  const std::size_t n = evaluations.size();
  const std::size_t last = std::max<std::size_t>(1, static_cast<std::size_t>(std::floor(0.2 * n)));
  return stats::mean(ys(evaluations.subspan(n - last)));
}

double convergence_episode(std::span<const Point> evaluations) {
  if (evaluations.empty()) return kNaN;
  const double start = evaluations.front().y, final = final_reward(evaluations);
  const double target = start + 0.9 * (final - start);
  for (const Point& p : evaluations) {
    if (final >= start ? p.y >= target : p.y <= target) return p.x;
  }
  return evaluations.back().x;
}

double late_variance(std::span<const Point> training) {
  const std::size_t n = training.size();
  const std::size_t third = std::max<std::size_t>(2, n / 3);
  if (n < 2) return kNaN;
  return stats::sample_variance(ys(training.subspan(n - std::min(third, n))));
}

std::vector<Point> sliding_variance(std::span<const Point> training, int window) {
  if (window < 2) throw std::invalid_argument("sliding_variance: window < 2");
  std::vector<Point> out;
  for (std::size_t end = window; end <= training.size(); ++end) {
    out.push_back(
        {training[end - 1].x, stats::sample_variance(ys(training.subspan(end - window, window)))});
  }
  return out;
}

void add_band(TableWriter& table, const std::string& variant,
              const std::vector<std::vector<Point>>& per_seed) {
  std::map<double, std::vector<double>> at;
  for (const auto& series : per_seed) {
    for (const Point& p : series) at[p.x].push_back(p.y);
  }
  for (const auto& [x, values] : at) {
    if (values.size() != per_seed.size()) continue;  // only where every seed has a value
    const stats::Interval i = stats::t_interval(values);
    table.add({variant, cell(x), cell(i.n), cell(i.mean), cell(i.low), cell(i.high)});
  }
}

TableWriter band_table(const std::string& x) {
  return TableWriter({"variant", x, "n", "mean", "low", "high"});
}

std::vector<Point> as_points(const std::vector<double>& per_slot) {
  std::vector<Point> out;
  for (std::size_t s = 0; s < per_slot.size(); ++s)
    out.push_back({static_cast<double>(s), per_slot[s]});
  return out;
}

}  // namespace skyweave
