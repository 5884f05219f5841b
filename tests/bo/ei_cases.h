// Random EI-maximization cases shared by the maximizer's tests and bench/bo_ei_measure.cc (which
// chose the algorithm on them), so both judge the maximizer on the same situations.
#pragma once

#include <cmath>

#include "common/bo/ei_maximizer.h"
#include "common/bo/gp.h"
#include "common/util/rng.h"

namespace skyweave::bo {

// A random BO situation: up to 20 training points scattered around the disk, y a smooth field
// plus noise, a disk of random radius whose centre is anywhere in the area (so many disks cross
// the border, and some centres sit on it), a random length scale.
struct Case {
  GaussianProcess gp;
  Disk disk;
  Box box;
};

inline Case random_case(Rng& rng) {
  const Box box{-1.0, 1.0, -1.0, 1.0};
  Disk disk;
  disk.radius = rng.uniform() < 0.5 ? rng.uniform(0.01, 0.1) : rng.uniform(0.1, 1.0);
  disk.centre = {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
  if (rng.uniform() < 0.1) disk.centre.x() = 1.0;  // on the border
  const int n = 1 + static_cast<int>(rng.below(20));
  Points x(n, 2);
  Eigen::VectorXd y(n);
  const Eigen::Vector2d peak(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
  for (int i = 0; i < n; ++i) {
    x.row(i) =
        box.clamp(disk.centre + 1.5 * disk.radius * Eigen::Vector2d(rng.normal(), rng.normal()))
            .transpose();
    y(i) = 3.0 * std::exp(-(x.row(i).transpose() - peak).squaredNorm() / 0.2) + 0.1 * rng.normal();
  }
  const GpParams params{rng.uniform(0.05, 1.0), 1e-4};
  return {GaussianProcess(params, x, y), disk, box};
}

}  // namespace skyweave::bo
