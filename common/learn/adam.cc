// Adam update (Kingma & Ba 2015, Algorithm 1), the textbook form with explicit bias correction,
// as one fused Eigen array expression over the whole parameter vector.
#include "common/learn/adam.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/math/elementary.h"

namespace skyweave::learn {

template <typename T>
AdamT<T>::AdamT(Eigen::Index num_params, AdamConfig config)
    : config_(config), m_(Vector::Zero(num_params)), v_(Vector::Zero(num_params)) {}

template <typename T>
void AdamT<T>::step(Eigen::Ref<Vector> params, const Eigen::Ref<const Vector>& grad) {
  if (params.size() != m_.size() || grad.size() != m_.size()) {
    throw std::invalid_argument("Adam::step: " + std::to_string(params.size()) + " params and " +
                                std::to_string(grad.size()) + " gradients, optimizer has " +
                                std::to_string(m_.size()));
  }
  step(params, grad.data());
}

template <typename T>
void AdamT<T>::step(Eigen::Ref<Vector> params, const T* grad_data) {
  const Eigen::Map<const Vector> g(grad_data, m_.size());
  ++t_;
  const T b1 = static_cast<T>(config_.beta1);
  const T b2 = static_cast<T>(config_.beta2);
  // Bias corrections in double: b^t for large t underflows gracefully to 0 there.
  const T c1 = static_cast<T>(1.0 - math::pow(config_.beta1, static_cast<double>(t_)));
  const T c2 = static_cast<T>(1.0 - math::pow(config_.beta2, static_cast<double>(t_)));
  const T lr = static_cast<T>(config_.lr);
  const T eps = static_cast<T>(config_.eps);
  m_ = b1 * m_ + (T(1) - b1) * g;
  v_ = b2 * v_ + (T(1) - b2) * g.cwiseAbs2();
  // Not Eigen's .sqrt(): for float vectors it takes the CPU's approximate reciprocal square root
  // (vrsqrtps) and a Newton step, and that approximation differs between CPU makers, so training
  // would too. std::sqrt is the exact IEEE square root on every CPU; as a plain loop (and without
  // errno, common/CMakeLists.txt) GCC vectorizes it, where Eigen's unaryExpr stays scalar.
  T* p = params.data();
  const T* m = m_.data();
  const T* v = v_.data();
  for (Eigen::Index i = 0; i < params.size(); ++i) {
    p[i] -= lr * (m[i] / c1) / (std::sqrt(v[i] / c2) + eps);
  }
}

template class AdamT<float>;
template class AdamT<double>;

}  // namespace skyweave::learn
