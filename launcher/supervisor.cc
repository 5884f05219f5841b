// How: fork + exec with everything the child needs prepared before fork(), because the launcher
// has DDS threads and after fork() only async-signal-safe calls are allowed (no malloc, setenv).
#include "launcher/supervisor.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace skyweave {
namespace {

// What the child writes into the CLOEXEC pipe when it cannot reach exec (or exec fails).
struct ExecError {
  int stage;  // index into kStageNames
  int error;  // errno
};
constexpr const char* kStageNames[] = {"setpgid", "prctl(PR_SET_PDEATHSIG)", "redirect", "exec"};

std::string errno_text(int error) { return std::strerror(error); }

// PATH lookup done in the parent: execvp may allocate in the child.
std::string resolve_program(const std::string& program) {
  if (program.find('/') != std::string::npos) return program;
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t begin = 0;
  while (begin <= dirs.size()) {
    std::size_t end = dirs.find(':', begin);
    if (end == std::string::npos) end = dirs.size();
    std::string dir = dirs.substr(begin, end - begin);
    std::string candidate = (dir.empty() ? "." : dir) + "/" + program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    begin = end + 1;
  }
  return program;  // exec then fails with ENOENT and the child reports it
}

std::vector<std::string> merged_environment(const ChildSpec& spec) {
  std::vector<std::string> out;
  for (char** e = environ; e && *e; ++e) {
    std::string entry = *e;
    bool overridden = false;
    for (const auto& [key, value] : spec.env) {
      if (entry.compare(0, key.size() + 1, key + "=") == 0) overridden = true;
    }
    if (!overridden) out.push_back(std::move(entry));
  }
  for (const auto& [key, value] : spec.env) out.push_back(key + "=" + value);
  return out;
}

std::vector<char*> c_strings(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (auto& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  ~Fd() { reset(); }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
};

[[noreturn]] void child_fail(int report_fd, int stage) {
  const ExecError e{stage, errno};
  [[maybe_unused]] ssize_t n = ::write(report_fd, &e, sizeof e);
  ::_exit(127);
}

// Runs in the forked child: async-signal-safe calls only.
[[noreturn]] void exec_child(pid_t launcher, int report_fd, int stdin_fd, int log_fd,
                             const char* program, char* const* argv, char* const* envp) {
  if (::setpgid(0, 0) != 0) child_fail(report_fd, 0);
  // SIGTERM, not SIGKILL: the role programs then end in order and leave no shared memory behind.
  if (::prctl(PR_SET_PDEATHSIG, SIGTERM) != 0) child_fail(report_fd, 1);
  // The launcher may have died between fork() and prctl(): then no signal would ever come.
  if (::getppid() != launcher) ::_exit(127);
  // Dispositions the launcher set (ignored SIGPIPE, our InterruptFlag handlers) and its blocked
  // signals would otherwise leak into the child.
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGCHLD})
    ::sigaction(sig, &dfl, nullptr);
  sigset_t none;
  ::sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  if (::dup2(stdin_fd, STDIN_FILENO) < 0) child_fail(report_fd, 2);
  if (log_fd >= 0) {
    if (::dup2(log_fd, STDOUT_FILENO) < 0 || ::dup2(log_fd, STDERR_FILENO) < 0) {
      child_fail(report_fd, 2);
    }
  }
  ::execve(program, argv, envp);
  child_fail(report_fd, 3);
}

}  // namespace

Supervisor::Supervisor(std::vector<ChildSpec> children, FailureHandler on_failure,
                       std::chrono::milliseconds restart_delay)
    : on_failure_(std::move(on_failure)), restart_delay_(restart_delay) {
  for (auto& spec : children) children_.push_back(Child{std::move(spec)});
}

Supervisor::~Supervisor() { stop_all(); }

void Supervisor::start() {
  for (auto& child : children_) {
    if (child.state != State::kNotStarted) continue;
    try {
      spawn(child);
    } catch (...) {
      stop_all();
      throw;
    }
  }
}

void Supervisor::spawn(Child& child) {
  const ChildSpec& spec = child.spec;
  if (spec.argv.empty()) throw std::runtime_error(spec.name + ": empty command line");
  // Children read nothing: in a background process group a read of the terminal would stop them.
  Fd stdin_fd(::open("/dev/null", O_RDONLY | O_CLOEXEC));
  Fd log_fd(spec.log_file.empty()
                ? -1
                : ::open(spec.log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644));
  if (!spec.log_file.empty() && log_fd.get() < 0) {
    throw std::runtime_error("cannot start " + spec.name + ": log file " + spec.log_file + ": " +
                             errno_text(errno));
  }
  std::string program = resolve_program(spec.argv.front());
  std::vector<std::string> argv_strings = spec.argv;
  std::vector<std::string> env_strings = merged_environment(spec);
  std::vector<char*> argv = c_strings(argv_strings);
  std::vector<char*> envp = c_strings(env_strings);

  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) {
    throw std::runtime_error("cannot start " + spec.name + ": pipe: " + errno_text(errno));
  }
  Fd report_read(report[0]);
  Fd report_write(report[1]);
  const pid_t launcher = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0)
    throw std::runtime_error("cannot start " + spec.name + ": fork: " + errno_text(errno));
  if (pid == 0) {
    exec_child(launcher, report_write.get(), stdin_fd.get(), log_fd.get(), program.c_str(),
               argv.data(), envp.data());
  }
  // Also from the parent, so the group exists before we might signal it (either call wins).
  ::setpgid(pid, pid);
  child.pid = pid;
  child.state = State::kRunning;
  report_write.reset();
  ExecError error{};
  ssize_t n;
  do {
    n = ::read(report_read.get(), &error, sizeof error);
  } while (n < 0 && errno == EINTR);
  if (n == 0) return;  // the pipe closed on exec: the program is running
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  child.state = State::kFailed;
  std::string reason = n == static_cast<ssize_t>(sizeof error)
                           ? std::string(kStageNames[error.stage]) + ": " + errno_text(error.error)
                           : "it died before exec";
  throw std::runtime_error("cannot start " + spec.name + " (" + spec.argv.front() + "): " + reason);
}

void Supervisor::record_exit(Child& child, int wait_status, bool stopping) {
  if (stopping) {
    child.state = State::kStopped;
    return;
  }
  if (WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0) {
    child.state = State::kDone;
    return;
  }
  std::string cause;
  if (WIFSIGNALED(wait_status)) {
    const int sig = WTERMSIG(wait_status);
    cause = "killed by signal " + std::to_string(sig) + " (" + signal_name(sig) + ")";
  } else {
    cause = "exited with status " + std::to_string(WEXITSTATUS(wait_status));
  }
  std::string own_verdict = child.spec.name + (WIFSIGNALED(wait_status) ? " was " : " ") + cause;
  std::optional<std::string> verdict = own_verdict;
  if (on_failure_ && !stopping_ && restarting_) {
    verdict = on_failure_(child.spec, cause);
    if (!verdict) {
      if (restart_delay_.count() > 0) {
        child.state = State::kRestarting;
        child.restart_at = std::chrono::steady_clock::now() + restart_delay_;
        child.failure = std::move(own_verdict);
        return;
      }
      return restart(child);
    }
  }
  child.state = State::kFailed;
  failures_.push_back(std::move(*verdict));
}

void Supervisor::stop_restarting() {
  restarting_ = false;
  for (auto& child : children_) {
    if (child.state != State::kRestarting) continue;
    child.state = State::kFailed;
    failures_.push_back(std::move(child.failure));
  }
}

void Supervisor::restart(Child& child) {
  try {
    spawn(child);
  } catch (const std::runtime_error& e) {
    child.state = State::kFailed;
    failures_.push_back(std::string("restart failed: ") + e.what());
  }
}

std::optional<std::string> Supervisor::poll() {
  const auto now = std::chrono::steady_clock::now();
  for (auto& child : children_) {
    if (child.state == State::kRestarting && now >= child.restart_at) restart(child);
    if (child.state != State::kRunning) continue;
    int status = 0;
    if (::waitpid(child.pid, &status, WNOHANG) == child.pid) record_exit(child, status, false);
  }
  if (failures_.empty()) return std::nullopt;
  return failures_.front();
}

bool Supervisor::all_exited_ok() const {
  for (const auto& child : children_) {
    if (child.state != State::kDone) return false;
  }
  return true;
}

bool Supervisor::all_exited() const {
  for (const auto& child : children_) {
    if (child.state != State::kDone && child.state != State::kFailed &&
        child.state != State::kStopped)
      return false;
  }
  return true;
}

void Supervisor::stop_all(std::chrono::milliseconds grace) {
  stopping_ = true;  // a child that ends now is not started again
  for (auto& child : children_) {
    if (child.state == State::kRestarting) child.state = State::kStopped;
  }
  poll();  // whoever already ended by itself is a result, not something we stopped
  auto signal_running = [&](int sig) {
    for (const auto& child : children_) {
      // The whole group, so whatever a child started goes too; the pid cannot have been reused
      // because the child is not reaped yet.
      if (child.state == State::kRunning && ::kill(-child.pid, sig) != 0) ::kill(child.pid, sig);
    }
  };
  auto reap_running = [&](int options) {
    bool any_left = false;
    for (auto& child : children_) {
      if (child.state != State::kRunning) continue;
      int status = 0;
      pid_t r;
      while ((r = ::waitpid(child.pid, &status, options)) < 0 && errno == EINTR) {
      }
      if (r == child.pid || (r < 0 && errno == ECHILD)) {
        record_exit(child, status, true);
      } else {
        any_left = true;
      }
    }
    return any_left;
  };
  signal_running(SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + grace;
  while (reap_running(WNOHANG) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  signal_running(SIGKILL);
  reap_running(0);
}

std::vector<pid_t> Supervisor::pids() const {
  std::vector<pid_t> out;
  for (const auto& child : children_) {
    if (child.pid > 0) out.push_back(child.pid);
  }
  return out;
}

std::string signal_name(int signal_number) {
  if (const char* abbrev = ::sigabbrev_np(signal_number)) return std::string("SIG") + abbrev;
  return "signal " + std::to_string(signal_number);
}

// ---- InterruptFlag ----

namespace {
volatile std::sig_atomic_t g_interrupt_signal = 0;
volatile std::sig_atomic_t g_interrupt_installed = 0;

extern "C" void on_interrupt(int sig) {
  if (g_interrupt_signal != 0) {
    ::signal(sig, SIG_DFL);
    ::raise(sig);
    return;
  }
  g_interrupt_signal = sig;
}
}  // namespace

InterruptFlag::InterruptFlag() {
  if (g_interrupt_installed) throw std::logic_error("an InterruptFlag is already installed");
  g_interrupt_installed = 1;
  g_interrupt_signal = 0;
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  ::sigemptyset(&action.sa_mask);
  // SA_RESTART: the launcher polls the flag; the DDS threads' blocking calls should not see EINTR.
  action.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &action, &old_int_);
  ::sigaction(SIGTERM, &action, &old_term_);
}

InterruptFlag::~InterruptFlag() {
  ::sigaction(SIGINT, &old_int_, nullptr);
  ::sigaction(SIGTERM, &old_term_, nullptr);
  g_interrupt_installed = 0;
}

bool InterruptFlag::requested() const { return g_interrupt_signal != 0; }

int InterruptFlag::signal_number() const { return g_interrupt_signal; }

}  // namespace skyweave
