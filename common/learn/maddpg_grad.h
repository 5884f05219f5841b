// The two gradients of one MADDPG update for agent i (paper section IV-B), kept apart from the
// training loop so that the finite-difference tests check exactly the code that trains:
//   eq. 17 (critic, TD):  L(w_i) = mean_B (y - Q_i(o, a | w_i))^2,
//                         y = r_i + gamma (1 - done) Q'_i(o', a'_1..a'_N),  a'_j = pi'_j(o'_j);
//   eq. 18 (actor, DPG):  grad J(theta_i) = mean_B dQ_i(o, a_1..pi_i(o_i)..a_N)/da_i
//                                           * dpi_i(o_i | theta_i)/dtheta_i,
// the latter as the gradient of the loss -J, so both steps descend. With preact_reg = c > 0 the
// actor's loss is -J + c mean_{B, k} z_k^2, z the actor's output before its tanh (the
// pre-activation penalty of the reference MADDPG implementation; learn.actor_reg, default 0 =
// the plain eq. 18 step).
// The critic's input is the joint column [o_1; ..; o_N; a_1; ..; a_N].
#pragma once

#include <Eigen/Core>

#include "common/learn/mlp.h"

namespace skyweave::learn {

// y = r + gamma (1 - done) .* q_next, every argument a 1 x B row (any Eigen expression, so a row
// of the batch's reward matrix is read in place).
template <typename R, typename D, typename Q, typename Y>
void td_target(const Eigen::MatrixBase<R>& reward, const Eigen::MatrixBase<D>& done,
               const Eigen::MatrixBase<Q>& q_next, typename Y::Scalar gamma,
               Eigen::MatrixBase<Y>& y) {
  using T = typename Y::Scalar;
  y.array() = reward.array() + gamma * (T(1) - done.array()) * q_next.array();
}

// Preallocated scratch shared by both gradients.
template <typename T>
struct GradScratch {
  typename MlpT<T>::Matrix dq;  // 1 x B: dL/dQ
  typename MlpT<T>::Matrix dz;  // act_dim x B: dL/dz of the pre-activation penalty
};

// Eq. 17: forward Q_i on critic_input, write dL/dw_i into grad (critic.num_params()),
// return L. y is held constant (it comes from the target networks).
template <typename T>
T critic_td_gradient(const MlpT<T>& critic, const typename MlpT<T>::ConstInput& critic_input,
                     const typename MlpT<T>::ConstInput& y, typename MlpT<T>::Workspace& critic_ws,
                     GradScratch<T>& scratch, T* grad);

// Eq. 18: write pi_i(o_i) into rows [action_row, action_row + act_dim) of critic_input (the
// other rows hold o and the replayed a_-i), forward Q_i, backpropagate dL/dQ = -1/B to dQ/da_i
// only (no critic parameter gradient), then through the actor into grad (actor.num_params()).
// Returns L = -mean Q_i (+ the penalty). critic_input keeps pi_i(o_i) in those rows on return.
template <typename T>
T actor_gradient(const MlpT<T>& actor, const MlpT<T>& critic,
                 const typename MlpT<T>::ConstInput& obs_i,
                 Eigen::Ref<typename MlpT<T>::Matrix> critic_input, int action_row,
                 typename MlpT<T>::Workspace& actor_ws, typename MlpT<T>::Workspace& critic_ws,
                 GradScratch<T>& scratch, T* grad, T preact_reg = T(0));

}  // namespace skyweave::learn
