// DIR/state.json and DIR/state.lock (docs/outputs.md#statejson): whether the run of a run
// directory is running, complete, failed or interrupted. The process that runs it (sim, swarm,
// collect) holds an flock on state.lock from its start to its end and replaces state.json whole
// when the run starts and when it ends. A run whose process was killed never records its end, but
// the kernel drops the flock of a dead process, so a reader tells a live run from a dead one
// without trusting pids (which the next process may have reused): `running` with no holder of
// the lock is interrupted.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "common/io/run_directory.h"

namespace skyweave {

// kUnmarked: no state.json, a directory written before run directories had one (or no run
// directory at all); readers then decide by its other files, as they did.
enum class RunStatus { kUnmarked, kRunning, kComplete, kFailed, kInterrupted };

// "running", "complete", "failed", "interrupted"; "unmarked".
std::string_view status_name(RunStatus status);

struct RunStateRecord {
  RunStatus status = RunStatus::kUnmarked;
  std::string command;  // sim, swarm, collect
  long long pid = 0;    // the process that ran it, on `host`
  std::string host;
  std::string started;  // UTC, 2026-12-16T20:30:31Z
  std::string ended;    // empty while running and when it was killed
  std::string error;    // why a failed or interrupted run stopped, when it could say
};

// state.json's text, with the status as recorded. Throws std::runtime_error naming `source` when
// the text is no run state.
RunStateRecord parse_run_state(const std::string& text, const std::string& source);

// What a reader concludes from the recorded status and whether a process holds the lock: a run
// recorded as running whose lock nobody holds ended without saying so.
RunStatus effective_status(RunStatus recorded, bool lock_held);

// Whether a process holds DIR/state.lock.
bool run_lock_held(const std::filesystem::path& dir);

// DIR's state as a reader should take it (effective_status). The lock is probed before the file
// is read, and a run records its end before it lets go of the lock, so a run that ends meanwhile
// reads complete, not interrupted. Throws std::runtime_error for a state.json that is no run state.
RunStateRecord read_run_state(const std::filesystem::path& dir);

// "runs/a is interrupted (skyweave swarm, pid 4242 on host h, started 2026-12-16T20:30:31Z; it
// ended without recording its end)": for the messages of commands that refuse such a directory.
std::string describe_run_state(const std::filesystem::path& dir, const RunStateRecord& state);

// Held by the process that runs the run of `run`, from its start to its end.
class RunStateMarker {
 public:
  // Takes DIR/state.lock and records the run as running. Throws std::invalid_argument naming the
  // directory and its state when another process holds the lock (its run is running).
  RunStateMarker(const RunDirectory& run, std::string command);
  // Lets go of the lock: a run whose end was not recorded then reads as interrupted.
  ~RunStateMarker();
  RunStateMarker(const RunStateMarker&) = delete;
  RunStateMarker& operator=(const RunStateMarker&) = delete;

  void complete();
  void fail(const std::string& error);
  // Stopped on request (Ctrl-C): resumable, like a killed run.
  void interrupt(const std::string& reason);

 private:
  void record(RunStatus status, const std::string& error);

  RunDirectory run_;
  RunStateRecord state_;
  int lock_fd_ = -1;
};

}  // namespace skyweave
