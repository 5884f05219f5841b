// skyweave-bs: the base station's role as a process of a swarm (docs/protocol.md).
#include "bs_agent/bs_role.h"
#include "bs_agent/checkpoint_files.h"
#include "bs_agent/shm_segment.h"
#include "common/app/role_process.h"
#include "common/learn/checkpoint.h"

int main(int argc, char** argv) {
  using namespace skyweave;
  CLI::App app{"skyweave BS: network formation and centralized training for a swarm run",
               "skyweave-bs"};
  RoleProcessArgs args;
  add_role_process_options(app, args);
  int episodes = 1;
  std::string checkpoints, resume;
  app.add_option("--episodes", episodes, "training episodes of the run")
      ->check(CLI::PositiveNumber);
  app.add_option("--checkpoint-dir", checkpoints,
                 "where checkpoints go (learning runs; empty: none)");
  app.add_option("--resume", resume, "checkpoint file to continue training from");
  return run_role_process(argc, argv, app, args, [&](const Config& c) {
    std::vector<std::uint8_t> payload;
    if (!resume.empty()) payload = learn::read_framed_file(resume);
    auto bs = std::make_unique<BsRole>(
        c, args.run_id, episodes,
        checkpoints.empty() ? BsRole::CheckpointSink{} : checkpoint_sink(checkpoints), payload);
    args.shm_segment_kb = shm_segment_kb_for(bs->policy_broadcast_bytes());
    return bs;
  });
}
