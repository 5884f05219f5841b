#include "common/formation/strategy.h"

#include "common/formation/buffer.h"
#include "common/formation/dynamic_nf.h"
#include "common/formation/eda_nf.h"
#include "common/formation/non_coop.h"

namespace skyweave {

const std::vector<std::string>& formation_strategy_names() {
  // Immutable after its first use. `learned` is not here: learned.h, from the actions' hops.
  static const std::vector<std::string> names = {"eda_nf", "non_coop", "buffer", "dynamic_nf"};
  return names;
}

std::unique_ptr<FormationStrategy> make_formation_strategy(const std::string& name) {
  if (name == "eda_nf") return std::make_unique<EdaNf>();
  if (name == "non_coop") return std::make_unique<NonCoop>();
  if (name == "buffer") return std::make_unique<BufferFormation>();
  if (name == "dynamic_nf") return std::make_unique<DynamicNf>();
  return nullptr;
}

}  // namespace skyweave
