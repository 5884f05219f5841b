#include "common/bo/gp.h"

#include <cassert>
#include <cmath>
#include <limits>

#include "common/math/elementary.h"
#include "common/util/eigen_blocking.h"

namespace skyweave::bo {

GaussianProcess::GaussianProcess(GpParams params)
    : params_(params), best_y_(-std::numeric_limits<double>::infinity()) {}

GaussianProcess::GaussianProcess(GpParams params, const Points& x, const Eigen::VectorXd& y)
    : params_(params), x_(x), y_(y), best_y_(-std::numeric_limits<double>::infinity()) {
  assert(x.rows() == y.size());
  assert(params.length_scale > 0.0 && params.noise >= 0.0);
  use_fixed_product_blocking();  // the blocked Cholesky of a wide window
  const Eigen::Index n = x.rows();
  Eigen::MatrixXd k(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j <= i; ++j) k(i, j) = k(j, i) = kernel(x.row(i), x.row(j));
  }
  k.diagonal().array() += params.noise;
  // Two visits of the same place with noise 0 make K singular; LLT then fails and we would
  // divide by zero. The caller's `bo.noise` should prevent it, so we only assert.
  const Eigen::LLT<Eigen::MatrixXd> llt(k);
  assert(llt.info() == Eigen::Success);
  l_ = llt.matrixL();
  alpha_ = l_.transpose().triangularView<Eigen::Upper>().solve(
      l_.triangularView<Eigen::Lower>().solve(y));
  if (n > 0) best_y_ = y.maxCoeff();
}

double GaussianProcess::kernel(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const double ls = params_.length_scale;
  return math::exp(-(a - b).squaredNorm() / (2.0 * ls * ls));
}

Prediction GaussianProcess::predict(const Eigen::Vector2d& query) const {
  const Eigen::Index n = x_.rows();
  if (n == 0) return {0.0, 1.0};
  Eigen::VectorXd k_star(n);
  for (Eigen::Index i = 0; i < n; ++i) k_star(i) = kernel(x_.row(i), query);
  const Eigen::VectorXd v = l_.triangularView<Eigen::Lower>().solve(k_star);
  // Rounding can push 1 - v^T v a hair below zero right at a training point.
  return {k_star.dot(alpha_), std::max(0.0, 1.0 - v.squaredNorm())};
}

GaussianProcess::BatchPrediction GaussianProcess::predict_batch(const Points& query) const {
  const Eigen::Index n = x_.rows(), m = query.rows();
  BatchPrediction out{Eigen::VectorXd::Zero(m), Eigen::VectorXd::Ones(m)};
  if (n == 0) return out;
  Eigen::MatrixXd k_star(n, m);  // column j = k(X, x*_j)
  for (Eigen::Index j = 0; j < m; ++j) {
    for (Eigen::Index i = 0; i < n; ++i) k_star(i, j) = kernel(x_.row(i), query.row(j));
  }
  out.mean = k_star.transpose() * alpha_;
  const Eigen::MatrixXd v = l_.triangularView<Eigen::Lower>().solve(k_star);
  out.var = (1.0 - v.colwise().squaredNorm().array()).max(0.0).matrix().transpose();
  return out;
}

}  // namespace skyweave::bo
