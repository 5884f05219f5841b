// Central finite differences in double for the learning tests' gradient checks.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <functional>

namespace skyweave::learn::testing {

// dL/dp by (L(p + h e_k) - L(p - h e_k)) / 2h for every k; p is restored on return.
inline Eigen::VectorXd numeric_gradient(Eigen::VectorXd& p, const std::function<double()>& loss,
                                        double h = 1e-6) {
  Eigen::VectorXd g(p.size());
  for (Eigen::Index k = 0; k < p.size(); ++k) {
    const double saved = p[k];
    p[k] = saved + h;
    const double up = loss();
    p[k] = saved - h;
    const double down = loss();
    p[k] = saved;
    g[k] = (up - down) / (2 * h);
  }
  return g;
}

// |a - b| / (|a| + |b|): scale-free, and not fooled by single tiny components.
inline double relative_error(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / std::max(a.norm() + b.norm(), 1e-300);
}

}  // namespace skyweave::learn::testing
