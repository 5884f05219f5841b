#include "common/bo/bo_planner.h"

#include <cassert>
#include <cmath>
#include <utility>

#include "common/bo/expected_improvement.h"
#include "common/math/elementary.h"

namespace skyweave::bo {

BoPlanner::BoPlanner(BoSettings settings, Rng rng) : settings_(std::move(settings)), rng_(rng) {
  assert(settings_.window > 0);
}

BoPlanner::BoPlanner(BoSettings settings, BoPlannerState state)
    : BoPlanner(std::move(settings), Rng(0)) {
  restore(state);
}

void BoPlanner::restore(const BoPlannerState& state) {
  window_ = state.window;
  rng_.set_state(state.rng);
}

void BoPlanner::observe(const Eigen::Vector2d& position, double sensed_bits) {
  // The window is at most a few dozen samples: shifting a vector is cheaper than a deque's
  // bookkeeping and keeps the state a flat vector.
  if (static_cast<int>(window_.size()) >= settings_.window) {
    window_.erase(window_.begin(), window_.end() - (settings_.window - 1));
  }
  window_.push_back({position, sensed_bits});
}

GaussianProcess BoPlanner::fit() const {
  const Eigen::Index n = static_cast<Eigen::Index>(window_.size());
  Points x(n, 2);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    x.row(i) = window_[i].position;
    y(i) = window_[i].sensed_bits / kBitsPerGpUnit;
  }
  return GaussianProcess(settings_.gp, x, y);
}

BoProposal BoPlanner::propose(const Eigen::Vector2d& current, double reach_radius,
                              const Box& area) {
  // fly_to keeps UAVs inside the area, but metres / 1000 can round a border position a hair out.
  const Disk disk{area.clamp(current), std::max(reach_radius, 0.0)};
  if (window_.empty()) {
    const double rho = disk.radius * std::sqrt(rng_.uniform());
    const double theta = 2.0 * M_PI * rng_.uniform();
    const Eigen::Vector2d p =
        disk.centre + rho * Eigen::Vector2d(math::cos(theta), math::sin(theta));
    return {area.clamp(p), 0.0, 0};
  }
  const Maximum best = maximize_ei(fit(), disk, area, settings_.optimizer, rng_);
  return {best.point, best.value, best.evaluations};
}

}  // namespace skyweave::bo
