// Gaussian noise plus epsilon-uniform exploration (see exploration.h).
#include "common/learn/exploration.h"

namespace skyweave::learn {

void explore(Rng& rng, Eigen::Ref<Eigen::VectorXf> action, double sigma, double epsilon) {
  const bool uniform = rng.uniform() < epsilon;
  // One generator draw per component: the Rng has no bulk interface.
  for (Eigen::Index k = 0; k < action.size(); ++k) {
    action[k] = uniform ? static_cast<float>(rng.uniform(-1.0, 1.0))
                        : action[k] + static_cast<float>(sigma * rng.normal());
  }
  action = action.cwiseMax(-1.0f).cwiseMin(1.0f);
}

}  // namespace skyweave::learn
