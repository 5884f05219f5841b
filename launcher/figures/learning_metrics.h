// The metrics a learning claim is judged on, one value per run (docs/results.md, "Metrics"):
//   final reward     the mean of the last 20 % of the evaluations (at least one);
//   convergence      the first evaluation's episode at which the reward has come 90 % of the way
//                    from the first evaluation to the final reward (the paper says "converges
//                    faster" without a measure; rewards here can be negative, so the way is
//                    measured from the start rather than as 90 % of the final value);
//   late variance    the variance of the training episodes' rewards over the last third;
//   sliding variance the variance of the training rewards over a trailing window (Fig. 5b).
#pragma once

#include <span>
#include <vector>

#include "launcher/figures/run_data.h"
#include "launcher/figures/run_table.h"

namespace skyweave {

double final_reward(std::span<const Point> evaluations);
double convergence_episode(std::span<const Point> evaluations);
double late_variance(std::span<const Point> training);
// (episode of the window's last point, variance over the `window` points ending there), for every
// full window.
std::vector<Point> sliding_variance(std::span<const Point> training, int window);

// Per x that every series has (matched exactly), the mean and the 95 % t interval over the
// series: rows `variant, x, n, mean, low, high` appended to `table`.
void add_band(TableWriter& table, const std::string& variant,
              const std::vector<std::vector<Point>>& per_seed);

// An empty band table: variant, X, n, mean, low, high.
TableWriter band_table(const std::string& x);

// A per-slot series as points (slot, value).
std::vector<Point> as_points(const std::vector<double>& per_slot);

}  // namespace skyweave
