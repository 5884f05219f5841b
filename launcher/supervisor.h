// The process supervisor of `skyweave swarm` (README.md): starts the env, UAV and BS
// executables as children, restarts or reports the first one that fails, and makes sure none
// outlives the launcher. Knows nothing of DDS.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <csignal>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace skyweave {

struct ChildSpec {
  std::string name;               // "env", "uav 2", "bs": names the child in every message
  std::vector<std::string> argv;  // argv[0] is looked up in PATH when it has no '/'
  std::vector<std::pair<std::string, std::string>> env;  // added to (or overriding) ours
  std::string log_file;  // stdout and stderr are appended here; empty = inherit ours
};

// Each child runs in a process group of its own, so the terminal's Ctrl-C reaches only the
// launcher, which then decides the order of shutdown; and with PR_SET_PDEATHSIG(SIGTERM), so that
// a launcher killed by SIGKILL takes its children with it: the role programs end in order on
// SIGTERM (common/app/termination.h), a child that ignores it outlives the launcher. start() must
// therefore be called from a thread that lives as long as the children (the kernel ties
// PDEATHSIG to the forking thread).
class Supervisor {
 public:
  // Asked by poll() about a child that failed (`cause`: "killed by signal 9 (SIGKILL)",
  // "exited with status 1"): nullopt starts it again from the same ChildSpec instead of reporting
  // the failure; a text is reported as the failure instead of the default one.
  using FailureHandler =
      std::function<std::optional<std::string>(const ChildSpec&, const std::string& cause)>;

  // `restart_delay`: how long a failed child the handler restarts stays down first (swarm
  // --restart-delay; 0: at once). The wait is the poll()s': nothing blocks meanwhile.
  explicit Supervisor(std::vector<ChildSpec> children, FailureHandler on_failure = {},
                      std::chrono::milliseconds restart_delay = std::chrono::milliseconds(0));
  ~Supervisor();  // stop_all(): no child is left running, whatever the exit path
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  // Forks and execs every child in order. If one cannot be started (log file, exec), stops the
  // ones already running and throws std::runtime_error naming it and the reason.
  void start();

  // Non-blocking: reaps the children that have exited. Returns the first failure seen so far (a
  // child that exited non-zero or by a signal, and that the FailureHandler did not restart), e.g.
  // "uav 2 was killed by signal 9 (SIGKILL)" or "bs exited with status 3"; it stays reported on
  // later calls. Exit status 0 counts as done. A restart that cannot exec is a failure too.
  std::optional<std::string> poll();

  // From now on a child that fails is reported as a failure (poll, failures), without asking
  // the FailureHandler, and one waiting out its restart delay is not started again but reported
  // as the failure it was: the launcher calls it once the run's results are all in, when a restart
  // could only rejoin a run that is over.
  void stop_restarting();

  // True when every child has exited by itself with status 0.
  bool all_exited_ok() const;
  // True when no child runs or waits for its restart any more: each exited, well or not, or was
  // stopped.
  bool all_exited() const;

  // Every failure seen so far, in the order poll() or stop_all() saw them.
  const std::vector<std::string>& failures() const { return failures_; }

  // SIGTERM to every running child's process group, up to `grace` for them to exit, SIGKILL to the
  // rest, then reaps them all. Children ended this way are "stopped", not failures. Idempotent.
  void stop_all(std::chrono::milliseconds grace = std::chrono::milliseconds(2000));

  // The pid of every child started, in ChildSpec order (kept after reaping, for diagnostics).
  std::vector<pid_t> pids() const;

 private:
  // kRestarting: failed, to be started again at restart_at.
  enum class State { kNotStarted, kRunning, kRestarting, kDone, kFailed, kStopped };
  struct Child {
    ChildSpec spec;
    pid_t pid = 0;
    State state = State::kNotStarted;
    std::chrono::steady_clock::time_point restart_at{};
    std::string failure{};  // kRestarting: what poll() would have reported without the restart
  };

  void spawn(Child& child);
  // Starts `child` again; a restart that cannot exec is a failure.
  void restart(Child& child);
  // Records the wait status of a reaped child; `stopping` = we asked it to end.
  void record_exit(Child& child, int wait_status, bool stopping);

  std::vector<Child> children_;
  std::vector<std::string> failures_;
  FailureHandler on_failure_;
  std::chrono::milliseconds restart_delay_;
  bool stopping_ = false;
  bool restarting_ = true;  // the FailureHandler is asked (stop_restarting)
};

// Turns SIGINT and SIGTERM into a flag the launcher's loop polls, so that Ctrl-C leads to an
// orderly stop_all() instead of killing the launcher mid-write. A signal handler gets no context
// pointer, so the flag has to be process-wide: this is the one piece of global mutable state, and
// only one InterruptFlag may exist at a time. A second signal restores the default action and
// re-raises it, so a hung shutdown can still be interrupted (the children then get PDEATHSIG).
class InterruptFlag {
 public:
  InterruptFlag();   // installs the handlers; throws std::logic_error if one is already installed
  ~InterruptFlag();  // restores the previous handlers
  InterruptFlag(const InterruptFlag&) = delete;
  InterruptFlag& operator=(const InterruptFlag&) = delete;

  bool requested() const;
  int signal_number() const;  // the signal received, 0 if none

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

// "SIGKILL" for 9; "signal 99" style fallback for unknown numbers.
std::string signal_name(int signal_number);

}  // namespace skyweave
