#include "common/util/eigen_blocking.h"

#include <Eigen/Core>
#include <mutex>

namespace skyweave {

void use_fixed_product_blocking() {
  static std::once_flag once;
  std::call_once(once, [] { Eigen::setCpuCacheSizes(32 * 1024, 1024 * 1024, 8 * 1024 * 1024); });
}

}  // namespace skyweave
