// Multilayer perceptron for the MADDPG actor pi_i(o_i | theta_i) and critic Q_i(o, a | w_i)
// (paper section IV-B, eq. 15-18; docs/learning.md: hidden 64-64 ReLU, tanh or linear output).
//
// Layout: one sample per COLUMN. A batch of B inputs is an (in_dim x B) matrix, the output is
// (out_dim x B). Eigen is column-major, so a sample is contiguous and a block of rows (one agent's
// observation inside the joint critic input) is a strided view usable without a copy.
//
// The network holds only its parameters, in one flat vector (layer l: W_l column-major
// (out_l x in_l), then b_l), so Adam, soft updates and serialization work on a single vector.
// Everything a forward/backward pass writes lives in a caller-owned Workspace (MuJoCo's
// model/data split): a const network can be evaluated by several workspaces, and no pass
// allocates once the workspace has the batch's size.
//
// Templated on the scalar: float in production, double for the finite-difference gradient checks.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "common/util/rng.h"

namespace skyweave::learn {

enum class Output : std::uint8_t { kLinear = 0, kTanh = 1 };

// Which rows of dL/dx a backward pass should produce: [begin, begin + count). The actor step of
// eq. 18 needs only dQ_i/da_i, a few rows of the critic's input, not all of them.
struct InputRows {
  int begin = 0;
  int count = 0;
};

template <typename T>
class MlpT {
 public:
  using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<T, Eigen::Dynamic, 1>;
  using MatrixMap = Eigen::Map<Matrix>;
  using ConstMatrixMap = Eigen::Map<const Matrix>;
  using ConstInput = Eigen::Ref<const Matrix>;

  struct Workspace {
    std::vector<Matrix> activation;  // activation[l]: output of layer l after its nonlinearity
    std::vector<Matrix> delta;       // delta[l]: dL/d(pre-activation of layer l)
    Matrix input_grad;               // the requested rows of dL/dx
  };

  // sizes = {in, hidden..., out}, at least two entries. Parameters start at zero; call
  // init_xavier.
  MlpT(std::vector<int> sizes, Output output);

  // Glorot & Bengio (2010) uniform: W ~ U(-r, r), r = sqrt(6 / (fan_in + fan_out)); b = 0.
  // Draws W_0 column by column, then W_1, ..., from rng.uniform() (a fixed, documented order).
  void init_xavier(Rng& rng);

  Workspace make_workspace(int batch) const;

  // Returns activation.back() (out_dim x B). Resizes the workspace only if B changed.
  const Matrix& forward(const ConstInput& x, Workspace& ws) const;

  // After forward(x, ws) with the same x: backpropagates dL/dy (out_dim x B).
  // grad != nullptr: writes dL/dtheta there (num_params(), overwritten, same layout as params).
  // rows.count > 0: writes those rows of dL/dx into ws.input_grad (rows.count x B).
  // output_delta != nullptr: added to dL/d(pre-activation of the output layer), for a loss term
  // on the pre-activation itself (out_dim x B). ws.delta is clobbered.
  void backward(const ConstInput& x, const ConstInput& dy, Workspace& ws, T* grad, InputRows rows,
                const Matrix* output_delta = nullptr) const;

  int num_layers() const { return static_cast<int>(sizes_.size()) - 1; }
  int input_dim() const { return sizes_.front(); }
  int output_dim() const { return sizes_.back(); }
  const std::vector<int>& sizes() const { return sizes_; }
  Output output() const { return output_; }
  Eigen::Index num_params() const { return params_.size(); }

  Vector& params() { return params_; }
  const Vector& params() const { return params_; }
  ConstMatrixMap weight(int l) const;
  Eigen::Map<const Vector> bias(int l) const;
  MatrixMap weight(int l);
  Eigen::Map<Vector> bias(int l);

  // Multiply-adds of one forward pass on a batch of B: sum_l out_l * in_l * B.
  double forward_macs(int batch) const;
  // Multiply-adds of backward(): dW_l = delta_l x_l^T for all l when with_param_grads, dx_l =
  // W_l^T delta_l for l > 0, and rows.count rows of dx_0.
  double backward_macs(int batch, bool with_param_grads, int input_rows) const;

 private:
  std::vector<int> sizes_;
  Output output_;
  std::vector<Eigen::Index> offset_;  // offset_[l]: start of W_l in params_
  Vector params_;
};

extern template class MlpT<float>;
extern template class MlpT<double>;

using Mlp = MlpT<float>;

}  // namespace skyweave::learn
