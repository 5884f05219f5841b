// How a role program ends when it is told to: SIGTERM (the launcher's stop_all, or, through
// PR_SET_PDEATHSIG, the launcher's death: launcher/supervisor.h) or SIGINT. Dying at once would
// leave the process's Fast DDS shared-memory files in /dev/shm; so the signal only sets a flag,
// the DDS loop sees it through DdsOptions::watchdog within 100 ms and unwinds, deleting the
// participant (which removes its own files), and end() removes what the run's killed processes
// left before the process dies of the signal it got, so that its exit status still says why.
// A second SIGINT kills at once (a second SIGTERM does not: PR_SET_PDEATHSIG comes once per
// thread of the dying launcher); SIGALRM `fallback` after the first signal kills a process that
// hung before it could end, after a line on stderr that names it (`who`: its log says where it
// stopped).
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

#include "common/transport/dds/shm_cleanup.h"

namespace skyweave {

class TerminationSignal {
 public:
  // Installs the handlers of SIGTERM and SIGINT. A signal handler gets no context pointer, so the
  // flag is process-wide: one TerminationSignal at a time (std::logic_error otherwise).
  // `who` names the process in the line written when SIGALRM kills it.
  explicit TerminationSignal(std::chrono::seconds fallback = std::chrono::seconds(3),
                             const std::string& who = "this process");
  ~TerminationSignal();  // restores the previous handlers (of SIGALRM too)
  TerminationSignal(const TerminationSignal&) = delete;
  TerminationSignal& operator=(const TerminationSignal&) = delete;

  bool requested() const;
  int signal_number() const;  // 0 before a signal
  // For DdsOptions::watchdog: "stopped by SIGTERM" once a signal came.
  std::optional<std::string> stop_reason() const;

  // Called once the participant is gone. Every process of a run gets the signal at about the same
  // time, and a file of the run can only go once no process maps it, so the processes leave one
  // after the other: each waits until the role programs of run `run_id` on this host with a lower
  // pid are gone (at most until those that hung died of SIGALRM), then removes the Fast DDS files
  // no living process uses (remove_stale_fastdds_shm) and dies of the signal. The last one out
  // thus finds nothing of the run in use. A process whose parent is a living `skyweave` launcher
  // does not wait: the launcher cleans up after its children. `role` names the process in the log.
  [[noreturn]] void end(const std::string& role, const std::string& run_id,
                        const std::filesystem::path& shm_dir = kShmDir) const;
};

}  // namespace skyweave
