#include "common/io/run_state.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace skyweave {
namespace {

constexpr const char* kStateFile = "state.json";
constexpr const char* kLockFile = "state.lock";
constexpr std::array<RunStatus, 4> kRecorded = {RunStatus::kRunning, RunStatus::kComplete,
                                                RunStatus::kFailed, RunStatus::kInterrupted};

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

std::string text_of(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

std::string_view status_name(RunStatus status) {
  switch (status) {
    case RunStatus::kUnmarked:
      return "unmarked";
    case RunStatus::kRunning:
      return "running";
    case RunStatus::kComplete:
      return "complete";
    case RunStatus::kFailed:
      return "failed";
    case RunStatus::kInterrupted:
      return "interrupted";
  }
  return "unmarked";
}

RunStateRecord parse_run_state(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(source + ": not JSON: " + e.what());
  }
  if (!j.is_object()) throw std::runtime_error(source + ": not a JSON object");
  RunStateRecord s;
  const std::string state = text_of(j, "state");
  bool known = false;
  for (RunStatus status : kRecorded) {
    if (state == status_name(status)) {
      s.status = status;
      known = true;
    }
  }
  if (!known) {
    throw std::runtime_error(source + ": state '" + state +
                             "' is none of running, complete, failed, interrupted");
  }
  s.command = text_of(j, "command");
  if (const auto it = j.find("pid"); it != j.end() && it->is_number_integer()) {
    s.pid = it->get<long long>();
  }
  s.host = text_of(j, "host");
  s.started = text_of(j, "started");
  s.ended = text_of(j, "ended");
  s.error = text_of(j, "error");
  return s;
}

RunStatus effective_status(RunStatus recorded, bool lock_held) {
  return recorded == RunStatus::kRunning && !lock_held ? RunStatus::kInterrupted : recorded;
}

bool run_lock_held(const std::filesystem::path& dir) {
  const int fd = ::open((dir / kLockFile).c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;  // never taken: no process runs the directory's run
  // A shared lock conflicts with the runner's exclusive one only; it is let go at once.
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  return held;
}

RunStateRecord read_run_state(const std::filesystem::path& dir) {
  const bool held = run_lock_held(dir);
  const std::filesystem::path file = dir / kStateFile;
  std::ifstream in(file);
  if (!in) return RunStateRecord{};
  std::ostringstream text;
  text << in.rdbuf();
  RunStateRecord s = parse_run_state(text.str(), file.string());
  s.status = effective_status(s.status, held);
  return s;
}

std::string describe_run_state(const std::filesystem::path& dir, const RunStateRecord& s) {
  std::string text = dir.string() + " is " + std::string(status_name(s.status));
  if (s.status == RunStatus::kUnmarked) return text + " (it has no " + kStateFile + ")";
  std::string who = s.command.empty() ? std::string() : "skyweave " + s.command + ", ";
  who += "pid " + std::to_string(s.pid) + " on host " + (s.host.empty() ? "?" : s.host);
  if (!s.started.empty()) who += ", started " + s.started;
  text += " (" + who;
  if (!s.ended.empty()) text += ", ended " + s.ended;
  if (!s.error.empty()) text += ": " + s.error;
  if (s.status == RunStatus::kInterrupted && s.ended.empty()) {
    text += "; its process ended without recording the run's end";
  }
  return text + ")";
}

RunStateMarker::RunStateMarker(const RunDirectory& run, std::string command) : run_(run) {
  const std::filesystem::path lock = run_.path() / kLockFile;
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) {
    throw std::runtime_error("cannot open " + lock.string() + ": " + std::strerror(errno));
  }
  // A reader's probe holds a shared lock for an instant: only a lock held longer is a run.
  bool locked = false;
  for (int attempt = 0; attempt < 50 && !locked; ++attempt) {
    locked = ::flock(lock_fd_, LOCK_EX | LOCK_NB) == 0;
    if (!locked) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (!locked) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    RunStateRecord other;
    try {
      other = read_run_state(run_.path());
    } catch (const std::runtime_error&) {
      other.status = RunStatus::kRunning;
    }
    throw std::invalid_argument(describe_run_state(run_.path(), other) +
                                ": another process runs it now");
  }
  state_.command = std::move(command);
  state_.pid = ::getpid();
  state_.host = host_name();
  state_.started = utc_now();
  try {
    record(RunStatus::kRunning, "");
  } catch (...) {
    ::close(lock_fd_);
    throw;
  }
}

RunStateMarker::~RunStateMarker() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void RunStateMarker::complete() { record(RunStatus::kComplete, ""); }

void RunStateMarker::fail(const std::string& error) { record(RunStatus::kFailed, error); }

void RunStateMarker::interrupt(const std::string& reason) {
  record(RunStatus::kInterrupted, reason);
}

void RunStateMarker::record(RunStatus status, const std::string& error) {
  state_.status = status;
  state_.error = error;
  state_.ended = status == RunStatus::kRunning ? std::string() : utc_now();
  nlohmann::ordered_json j;
  j["state"] = std::string(status_name(status));
  j["command"] = state_.command;
  j["pid"] = state_.pid;
  j["host"] = state_.host;
  j["started"] = state_.started;
  if (!state_.ended.empty()) j["ended"] = state_.ended;
  if (!error.empty()) j["error"] = error;
  run_.write_file(kStateFile, j.dump() + "\n");
}

}  // namespace skyweave
