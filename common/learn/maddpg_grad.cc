// Eq. 17 and eq. 18 gradients (see maddpg_grad.h), instantiated for float (training) and
// double (finite-difference checks).
#include "common/learn/maddpg_grad.h"

namespace skyweave::learn {
namespace {

template <typename T>
void fill_dq(GradScratch<T>& scratch, Eigen::Index batch) {
  if (scratch.dq.cols() != batch) scratch.dq.resize(1, batch);
}

}  // namespace

template <typename T>
T critic_td_gradient(const MlpT<T>& critic, const typename MlpT<T>::ConstInput& critic_input,
                     const typename MlpT<T>::ConstInput& y, typename MlpT<T>::Workspace& critic_ws,
                     GradScratch<T>& scratch, T* grad) {
  const Eigen::Index batch = critic_input.cols();
  fill_dq(scratch, batch);
  const auto& q = critic.forward(critic_input, critic_ws);
  // d/dQ mean (Q - y)^2 = 2 (Q - y) / B.
  scratch.dq = (T(2) / static_cast<T>(batch)) * (q - y);
  const T loss = (q - y).squaredNorm() / static_cast<T>(batch);
  critic.backward(critic_input, scratch.dq, critic_ws, grad, InputRows{});
  return loss;
}

template <typename T>
T actor_gradient(const MlpT<T>& actor, const MlpT<T>& critic,
                 const typename MlpT<T>::ConstInput& obs_i,
                 Eigen::Ref<typename MlpT<T>::Matrix> critic_input, int action_row,
                 typename MlpT<T>::Workspace& actor_ws, typename MlpT<T>::Workspace& critic_ws,
                 GradScratch<T>& scratch, T* grad, T preact_reg) {
  const Eigen::Index batch = critic_input.cols();
  const int act_dim = actor.output_dim();
  fill_dq(scratch, batch);
  critic_input.middleRows(action_row, act_dim) = actor.forward(obs_i, actor_ws);
  const auto& q = critic.forward(critic_input, critic_ws);
  T loss = -q.sum() / static_cast<T>(batch);
  scratch.dq.setConstant(T(-1) / static_cast<T>(batch));
  // dL/da_i only: the critic's own parameters are not trained by this step.
  critic.backward(critic_input, scratch.dq, critic_ws, nullptr, InputRows{action_row, act_dim});
  if (preact_reg == T(0)) {
    actor.backward(obs_i, critic_ws.input_grad, actor_ws, grad, InputRows{});
    return loss;
  }
  // The output layer's pre-activation z = W x + b, recomputed from the stored activations (the
  // forward pass keeps only tanh(z)); d/dz c mean z^2 = 2 c z / (B act_dim).
  const int last = actor.num_layers() - 1;
  if (scratch.dz.rows() != act_dim || scratch.dz.cols() != batch) scratch.dz.resize(act_dim, batch);
  scratch.dz.colwise() = actor.bias(last);
  if (last == 0) {
    scratch.dz.noalias() += actor.weight(0) * obs_i;
  } else {
    scratch.dz.noalias() += actor.weight(last) * actor_ws.activation[last - 1];
  }
  const T n = static_cast<T>(batch) * static_cast<T>(act_dim);
  loss += preact_reg * scratch.dz.squaredNorm() / n;
  scratch.dz *= T(2) * preact_reg / n;
  actor.backward(obs_i, critic_ws.input_grad, actor_ws, grad, InputRows{}, &scratch.dz);
  return loss;
}

template float critic_td_gradient<float>(const Mlp&, const Mlp::ConstInput&, const Mlp::ConstInput&,
                                         Mlp::Workspace&, GradScratch<float>&, float*);
template double critic_td_gradient<double>(const MlpT<double>&, const MlpT<double>::ConstInput&,
                                           const MlpT<double>::ConstInput&,
                                           MlpT<double>::Workspace&, GradScratch<double>&, double*);
template float actor_gradient<float>(const Mlp&, const Mlp&, const Mlp::ConstInput&,
                                     Eigen::Ref<Mlp::Matrix>, int, Mlp::Workspace&, Mlp::Workspace&,
                                     GradScratch<float>&, float*, float);
template double actor_gradient<double>(const MlpT<double>&, const MlpT<double>&,
                                       const MlpT<double>::ConstInput&,
                                       Eigen::Ref<MlpT<double>::Matrix>, int,
                                       MlpT<double>::Workspace&, MlpT<double>::Workspace&,
                                       GradScratch<double>&, double*, double);

}  // namespace skyweave::learn
