#include "common/bo/ei_maximizer.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <stdexcept>

#include "common/bo/expected_improvement.h"
#include "common/math/elementary.h"

namespace skyweave::bo {

Eigen::Vector2d Box::clamp(const Eigen::Vector2d& p) const {
  return {std::clamp(p.x(), x_min, x_max), std::clamp(p.y(), y_min, y_max)};
}

Eigen::Vector2d Disk::project(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d d = p - centre;
  const double dist = d.norm();
  if (dist <= radius) return p;
  return centre + (radius / dist) * d;
}

namespace {

enum class Parameterization { kCartesian, kPolar };

struct Algorithm {
  nlopt::algorithm id;
  Parameterization param;
  bool disk_constraint;  // COBYLA: the disk as an inequality constraint
  bool global;           // DIRECT-L: no start point
};

Algorithm parse_algorithm(const std::string& name) {
  using P = Parameterization;
  if (name == "cobyla") return {nlopt::LN_COBYLA, P::kCartesian, true, false};
  if (name == "bobyqa") return {nlopt::LN_BOBYQA, P::kCartesian, false, false};
  if (name == "sbplx") return {nlopt::LN_SBPLX, P::kCartesian, false, false};
  if (name == "bobyqa_polar") return {nlopt::LN_BOBYQA, P::kPolar, false, false};
  if (name == "sbplx_polar") return {nlopt::LN_SBPLX, P::kPolar, false, false};
  if (name == "direct_l") return {nlopt::GN_DIRECT_L, P::kCartesian, false, true};
  throw std::invalid_argument("bo.optimizer.algorithm: unknown algorithm '" + name +
                              "' (cobyla, bobyqa, sbplx, bobyqa_polar, sbplx_polar, direct_l)");
}

// One maximization: the objective behind the parameter map, and the best point seen so far.
class Search {
 public:
  Search(const Objective2d& f, const Disk& disk, const Box& box, Parameterization param)
      : f_(f), disk_(disk), box_(box), param_(param) {
    best_.value = -std::numeric_limits<double>::infinity();
  }

  // Parameters -> a point of disk ∩ box. Pull onto the disk, then clamp to the box: clamping
  // moves each coordinate towards the centre's, so the point stays in the disk.
  Eigen::Vector2d to_point(const double* x) const {
    Eigen::Vector2d p;
    if (param_ == Parameterization::kCartesian) {
      p = disk_.project({x[0], x[1]});
    } else {
      const double rho = disk_.radius * x[0];
      p = disk_.centre + rho * Eigen::Vector2d(math::cos(x[1]), math::sin(x[1]));
    }
    return box_.clamp(p);
  }

  std::vector<double> to_parameters(const Eigen::Vector2d& p) const {
    if (param_ == Parameterization::kCartesian) return {p.x(), p.y()};
    const Eigen::Vector2d d = p - disk_.centre;
    const double rho = std::min(1.0, d.norm() / disk_.radius);
    return {rho, rho > 0.0 ? math::atan2(d.y(), d.x()) : 0.0};
  }

  double evaluate(const double* x) { return evaluate_point(to_point(x)); }

  double evaluate_point(const Eigen::Vector2d& p) {
    const double v = f_(p);
    ++best_.evaluations;
    if (v > best_.value) best_.point = p, best_.value = v;
    return v;
  }

  // (|l - c|^2 - r^2) / r^2 <= 0, scaled so that COBYLA's tolerances do not depend on r.
  double disk_violation(const double* x) const {
    const Eigen::Vector2d d = Eigen::Vector2d(x[0], x[1]) - disk_.centre;
    return d.squaredNorm() / (disk_.radius * disk_.radius) - 1.0;
  }

  const Maximum& best() const { return best_; }

 private:
  const Objective2d& f_;
  const Disk& disk_;
  const Box& box_;
  Parameterization param_;
  Maximum best_;
};

double objective_thunk(unsigned, const double* x, double*, void* data) {
  return static_cast<Search*>(data)->evaluate(x);
}

double constraint_thunk(unsigned, const double* x, double*, void* data) {
  return static_cast<Search*>(data)->disk_violation(x);
}

bool feasible(const Eigen::Vector2d& p, const Disk& disk, const Box& box) {
  return disk.contains(p) && box.contains(p);
}

// A point uniform in the disk (two draws, always), clamped to the box.
Eigen::Vector2d random_point(const Disk& disk, const Box& box, Rng& rng) {
  const double rho = disk.radius * std::sqrt(rng.uniform());
  const double theta = 2.0 * M_PI * rng.uniform();
  return box.clamp(disk.centre + rho * Eigen::Vector2d(math::cos(theta), math::sin(theta)));
}

void run_nlopt(const Algorithm& algo, const Disk& disk, const Box& box,
               const EiMaximizerSettings& settings, int max_evaluations,
               const Eigen::Vector2d& start, Search& search) {
  nlopt::opt opt(algo.id, 2);
  const double r = disk.radius;
  std::vector<double> lower, upper, step;
  double xtol = settings.xtol;
  if (algo.param == Parameterization::kCartesian) {
    lower = {std::max(box.x_min, disk.centre.x() - r), std::max(box.y_min, disk.centre.y() - r)};
    upper = {std::min(box.x_max, disk.centre.x() + r), std::min(box.y_max, disk.centre.y() + r)};
    step = {0.25 * (upper[0] - lower[0]), 0.25 * (upper[1] - lower[1])};
  } else {
    // Theta spans two turns so that a start near +-pi can cross over instead of stopping at a
    // bound.
    lower = {0.0, -2.0 * M_PI};
    upper = {1.0, 2.0 * M_PI};
    step = {0.25, 0.5};
    xtol /= r;  // a parameter step of xtol / r moves the point by at most xtol
  }
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_max_objective(objective_thunk, &search);
  if (algo.disk_constraint) opt.add_inequality_constraint(constraint_thunk, &search, 0.0);
  opt.set_xtol_abs(xtol);
  opt.set_maxeval(max_evaluations);
  std::vector<double> x = search.to_parameters(start);
  if (!algo.global) opt.set_initial_step(step);
  for (int i = 0; i < 2; ++i) x[i] = std::clamp(x[i], lower[i], upper[i]);
  double value = 0.0;
  try {
    opt.optimize(x, value);
  } catch (const std::runtime_error&) {
    // Round-off limited and the like: the best point evaluated so far stands.
  }
}

}  // namespace

Maximum maximize_in_reach(const Objective2d& f, const Disk& disk, const Box& box,
                          const std::vector<Eigen::Vector2d>& extra_starts,
                          const EiMaximizerSettings& settings, Rng& rng) {
  assert(box.contains(disk.centre) && disk.radius >= 0.0);
  const Algorithm algo = parse_algorithm(settings.algorithm);
  // Starts are drawn before anything can return early, so the generator always advances by the
  // same number of draws whatever the disk: a UAV's stream does not depend on where it flew.
  std::vector<Eigen::Vector2d> starts{disk.centre};
  for (const Eigen::Vector2d& p : extra_starts) {
    if (feasible(p, disk, box)) starts.push_back(p);
  }
  for (int i = 0; i < settings.random_starts; ++i) starts.push_back(random_point(disk, box, rng));

  Search search(f, disk, box, algo.param);
  if (disk.radius <= 0.0) {
    search.evaluate_point(disk.centre);
    return search.best();
  }
  if (algo.global) {
    const int budget = settings.max_evaluations * static_cast<int>(starts.size());
    run_nlopt(algo, disk, box, settings, budget, disk.centre, search);
  } else {
    for (const Eigen::Vector2d& start : starts) {
      run_nlopt(algo, disk, box, settings, settings.max_evaluations, start, search);
    }
  }
  Maximum best = search.best();
  // Already in F by construction; this only guards the last rounding of the projection, and
  // re-evaluates so that the value reported is the value at the point returned.
  const Eigen::Vector2d safe = box.clamp(disk.project(best.point));
  if (safe != best.point) best.point = safe, best.value = f(safe), ++best.evaluations;
  assert(disk.contains(best.point, 1e-12) && box.contains(best.point));
  return best;
}

Maximum maximize_ei(const GaussianProcess& gp, const Disk& disk, const Box& box,
                    const EiMaximizerSettings& settings, Rng& rng) {
  assert(gp.size() > 0);
  std::vector<Eigen::Vector2d> extra;
  int best_index = -1;
  for (int i = 0; i < gp.size(); ++i) {
    const Eigen::Vector2d p = gp.x().row(i);
    if (feasible(p, disk, box) && (best_index < 0 || gp.y()(i) > gp.y()(best_index))) {
      best_index = i;
    }
  }
  if (best_index >= 0) extra.push_back(gp.x().row(best_index));
  const double xi = settings.xi;
  return maximize_in_reach(
      [&gp, xi](const Eigen::Vector2d& p) { return expected_improvement(gp, p, xi); }, disk, box,
      extra, settings, rng);
}

}  // namespace skyweave::bo
