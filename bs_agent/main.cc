// skyweave-bs: the base station's role as a process of a swarm (docs/protocol.md).
#include <algorithm>

#include "bs_agent/bs_role.h"
#include "bs_agent/checkpoint_files.h"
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
    // Room for two policy broadcasts in flight besides Fast DDS's own 512 KiB, in whole MiB (at
    // most 256): a broadcast that finds the segment full waits for the next heartbeat.
    if (const std::size_t bytes = bs->policy_broadcast_bytes(); bytes > 0) {
      const std::size_t mib = (2 * bytes + (512U << 10) + (1U << 20) - 1) >> 20;
      args.shm_segment_kb = static_cast<int>(std::min<std::size_t>(mib, 256) << 10);
    }
    return bs;
  });
}
