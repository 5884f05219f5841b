// Forward and backward passes of the MLP (mlp.h), the building block of eq. 15-18.
// Backward is ordinary reverse-mode: with z_l = W_l x_l + b_l and x_{l+1} = f_l(z_l),
//   delta_l = dL/dz_l = (W_{l+1}^T delta_{l+1}) .* f_l'(z_l),  dL/dW_l = delta_l x_l^T,
//   dL/db_l = sum over the batch of delta_l,                    dL/dx_0 = W_0^T delta_0.
// f' is taken from the stored activation (ReLU: x > 0; tanh: 1 - x^2), so z is never kept.
#include "common/learn/mlp.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "common/math/elementary.h"
#include "common/util/eigen_blocking.h"

namespace skyweave::learn {

template <typename T>
MlpT<T>::MlpT(std::vector<int> sizes, Output output) : sizes_(std::move(sizes)), output_(output) {
  use_fixed_product_blocking();
  if (sizes_.size() < 2) throw std::invalid_argument("Mlp: need at least {in, out} layer sizes");
  Eigen::Index total = 0;
  for (std::size_t l = 0; l + 1 < sizes_.size(); ++l) {
    if (sizes_[l] <= 0 || sizes_[l + 1] <= 0) {
      throw std::invalid_argument("Mlp: layer sizes must be positive, got " +
                                  std::to_string(sizes_[l]) + " -> " +
                                  std::to_string(sizes_[l + 1]));
    }
    offset_.push_back(total);
    total += Eigen::Index{sizes_[l + 1]} * sizes_[l] + sizes_[l + 1];
  }
  params_ = Vector::Zero(total);
}

template <typename T>
void MlpT<T>::init_xavier(Rng& rng) {
  for (int l = 0; l < num_layers(); ++l) {
    const double r = std::sqrt(6.0 / (sizes_[l] + sizes_[l + 1]));
    // A draw per entry in storage order: the generator has no bulk interface, and the order
    // must be fixed for runs to be reproducible.
    const Eigen::Index n = Eigen::Index{sizes_[l + 1]} * sizes_[l];
    for (Eigen::Index k = 0; k < n; ++k)
      params_[offset_[l] + k] = static_cast<T>(rng.uniform(-r, r));
    bias(l).setZero();
  }
}

template <typename T>
typename MlpT<T>::ConstMatrixMap MlpT<T>::weight(int l) const {
  return ConstMatrixMap(params_.data() + offset_[l], sizes_[l + 1], sizes_[l]);
}

template <typename T>
Eigen::Map<const typename MlpT<T>::Vector> MlpT<T>::bias(int l) const {
  return Eigen::Map<const Vector>(
      params_.data() + offset_[l] + Eigen::Index{sizes_[l + 1]} * sizes_[l], sizes_[l + 1]);
}

template <typename T>
typename MlpT<T>::MatrixMap MlpT<T>::weight(int l) {
  return MatrixMap(params_.data() + offset_[l], sizes_[l + 1], sizes_[l]);
}

template <typename T>
Eigen::Map<typename MlpT<T>::Vector> MlpT<T>::bias(int l) {
  return Eigen::Map<Vector>(params_.data() + offset_[l] + Eigen::Index{sizes_[l + 1]} * sizes_[l],
                            sizes_[l + 1]);
}

template <typename T>
typename MlpT<T>::Workspace MlpT<T>::make_workspace(int batch) const {
  Workspace ws;
  for (int l = 0; l < num_layers(); ++l) {
    ws.activation.emplace_back(sizes_[l + 1], batch);
    ws.delta.emplace_back(sizes_[l + 1], batch);
  }
  return ws;
}

template <typename T>
const typename MlpT<T>::Matrix& MlpT<T>::forward(const ConstInput& x, Workspace& ws) const {
  if (x.rows() != input_dim()) {
    throw std::invalid_argument("Mlp::forward: input has " + std::to_string(x.rows()) +
                                " rows, the network takes " + std::to_string(input_dim()));
  }
  const Eigen::Index batch = x.cols();
  const int last = num_layers() - 1;
  for (int l = 0; l <= last; ++l) {
    Matrix& a = ws.activation[l];
    if (a.cols() != batch) a.resize(sizes_[l + 1], batch);
    a.colwise() = bias(l);
    if (l == 0) {
      a.noalias() += weight(0) * x;
    } else {
      a.noalias() += weight(l) * ws.activation[l - 1];
    }
    if (l < last) {
      a = a.cwiseMax(T(0));
    } else if (output_ == Output::kTanh) {
      // float: Eigen's own rational tanh; double (the gradient checks): the C library's would
      // depend on the CPU (common/math/elementary.h).
      if constexpr (std::is_same_v<T, double>) {
        a = a.unaryExpr([](double v) { return math::tanh(v); });
      } else {
        a = a.array().tanh();
      }
    }
  }
  return ws.activation[last];
}

template <typename T>
void MlpT<T>::backward(const ConstInput& x, const ConstInput& dy, Workspace& ws, T* grad,
                       InputRows rows, const Matrix* output_delta) const {
  const Eigen::Index batch = x.cols();
  const int last = num_layers() - 1;
  for (auto& d : ws.delta) {
    if (d.cols() != batch) d.resize(d.rows(), batch);
  }
  if (output_ == Output::kTanh) {
    ws.delta[last] = dy.array() * (T(1) - ws.activation[last].array().square());
  } else {
    ws.delta[last] = dy;
  }
  if (output_delta != nullptr) ws.delta[last] += *output_delta;
  for (int l = last; l >= 0; --l) {
    const Matrix& delta = ws.delta[l];
    if (grad != nullptr) {
      MatrixMap dw(grad + offset_[l], sizes_[l + 1], sizes_[l]);
      if (l == 0) {
        dw.noalias() = delta * x.transpose();
      } else {
        dw.noalias() = delta * ws.activation[l - 1].transpose();
      }
      Eigen::Map<Vector>(grad + offset_[l] + dw.size(), sizes_[l + 1]) = delta.rowwise().sum();
    }
    if (l > 0) {
      Matrix& below = ws.delta[l - 1];
      below.noalias() = weight(l).transpose() * delta;
      below = (ws.activation[l - 1].array() > T(0)).select(below, T(0));
    } else if (rows.count > 0) {
      if (ws.input_grad.rows() != rows.count || ws.input_grad.cols() != batch) {
        ws.input_grad.resize(rows.count, batch);
      }
      ws.input_grad.noalias() = weight(0).middleCols(rows.begin, rows.count).transpose() * delta;
    }
  }
}

template <typename T>
double MlpT<T>::forward_macs(int batch) const {
  double macs = 0;
  for (int l = 0; l < num_layers(); ++l)
    macs += static_cast<double>(sizes_[l + 1]) * sizes_[l] * batch;
  return macs;
}

template <typename T>
double MlpT<T>::backward_macs(int batch, bool with_param_grads, int input_rows) const {
  double macs = 0;
  for (int l = 0; l < num_layers(); ++l) {
    const double weights = static_cast<double>(sizes_[l + 1]) * sizes_[l];
    if (with_param_grads) macs += weights * batch;
    if (l > 0) macs += weights * batch;
  }
  return macs + static_cast<double>(sizes_[1]) * input_rows * batch;
}

template class MlpT<float>;
template class MlpT<double>;

}  // namespace skyweave::learn
