// skyweave-bs: the base station's role as a process of a swarm (SPEC section 6).
#include "bs_agent/bs_role.h"
#include "common/app/role_process.h"

int main(int argc, char** argv) {
  using namespace skyweave;
  CLI::App app{"skyweave BS: network formation for a swarm run", "skyweave-bs"};
  RoleProcessArgs args;
  add_role_process_options(app, args);
  return run_role_process(argc, argv, app, args, [&](const Config& c) {
    return std::make_unique<BsRole>(c, args.run_id);
  });
}
