#include "common/app/termination.h"

#include <signal.h>
#include <spdlog/spdlog.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <thread>
#include <vector>

namespace skyweave {
namespace {

using Clock = std::chrono::steady_clock;

// A process that hung is dead this long after its SIGALRM was due: then waiting for it is over.
constexpr auto kAfterFallback = std::chrono::milliseconds(500);
constexpr auto kPeerPoll = std::chrono::milliseconds(20);

// The handler's state: a handler gets no context pointer. Lock-free atomics are safe there.
volatile std::sig_atomic_t g_signal = 0;
volatile std::sig_atomic_t g_installed = 0;
volatile std::sig_atomic_t g_fallback_s = 3;
std::atomic<long long> g_signal_at_ns{0};  // CLOCK_MONOTONIC, the steady clock's on Linux
struct sigaction g_old_term {};
struct sigaction g_old_int {};
struct sigaction g_old_alrm {};
// What SIGALRM writes before it kills: formatted beforehand, a handler may only write(2) it.
char g_hung_line[256] = {};
std::size_t g_hung_length = 0;

extern "C" void on_termination(int sig) {
  if (g_signal != 0) {
    // The kernel sends PR_SET_PDEATHSIG again each time an orphan is handed to the next thread of
    // its dying parent: more SIGTERMs mean nothing more. A second Ctrl-C means "now".
    if (sig == SIGTERM) return;
    ::signal(sig, SIG_DFL);
    ::raise(sig);
    return;
  }
  timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  g_signal_at_ns.store(now.tv_sec * 1000000000LL + now.tv_nsec);
  g_signal = sig;
  ::alarm(static_cast<unsigned>(g_fallback_s));
}

// The fallback: the process did not get to end() in time. It says so and dies of SIGALRM, so
// that its exit status still says it hung.
extern "C" void on_fallback(int sig) {
  if (g_hung_length > 0) (void)!::write(STDERR_FILENO, g_hung_line, g_hung_length);
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

std::vector<std::string> command_line(const std::filesystem::path& proc_entry) {
  std::ifstream in(proc_entry / "cmdline", std::ios::binary);
  std::vector<std::string> args;
  for (std::string arg; std::getline(in, arg, '\0');) args.push_back(arg);
  return args;
}

bool is_role_of_run(const std::vector<std::string>& args, const std::string& run_id) {
  if (args.empty()) return false;  // a zombie: its files are closed and unmapped
  if (std::filesystem::path(args[0]).filename().string().rfind("skyweave-", 0) != 0) return false;
  for (std::size_t k = 1; k < args.size(); ++k) {
    if (args[k] == "--run-id=" + run_id) return true;
    if (args[k] == "--run-id" && k + 1 < args.size() && args[k + 1] == run_id) return true;
  }
  return false;
}

// Whether a role program of run `run_id` with a pid below ours is alive on this host.
bool lower_peer_alive(const std::string& run_id) {
  const pid_t self = ::getpid();
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename();
    if (name.empty() || !std::all_of(name.begin(), name.end(), ::isdigit)) continue;
    const long pid = std::stol(name);
    if (pid < self && is_role_of_run(command_line(entry.path()), run_id)) return true;
  }
  return false;
}

// A `skyweave` launcher that stops its children removes what they leave once they are all gone
// (launcher/swarm_run.cc): its children need not wait for each other.
bool parent_is_launcher() {
  const auto args = command_line("/proc/" + std::to_string(::getppid()));
  return !args.empty() && std::filesystem::path(args[0]).filename() == "skyweave";
}

Clock::time_point signal_time() {
  return Clock::time_point(std::chrono::nanoseconds(g_signal_at_ns.load()));
}

}  // namespace

TerminationSignal::TerminationSignal(std::chrono::seconds fallback, const std::string& who) {
  if (g_installed) throw std::logic_error("a TerminationSignal is already installed");
  g_installed = 1;
  g_signal = 0;
  g_fallback_s = static_cast<std::sig_atomic_t>(std::max<long long>(1, fallback.count()));
  const std::string line = who + ": still running " + std::to_string(g_fallback_s) +
                           " s after the signal to stop: it hung; killed by SIGALRM\n";
  g_hung_length = std::min(line.size(), sizeof g_hung_line);
  std::copy_n(line.begin(), g_hung_length, g_hung_line);
  struct sigaction action {};
  action.sa_handler = on_termination;
  ::sigemptyset(&action.sa_mask);
  // The loop polls the flag; Fast DDS's blocking calls should not see EINTR.
  action.sa_flags = SA_RESTART;
  ::sigaction(SIGTERM, &action, &g_old_term);
  ::sigaction(SIGINT, &action, &g_old_int);
  struct sigaction fallback_action {};
  fallback_action.sa_handler = on_fallback;
  ::sigemptyset(&fallback_action.sa_mask);
  ::sigaction(SIGALRM, &fallback_action, &g_old_alrm);
}

TerminationSignal::~TerminationSignal() {
  ::sigaction(SIGTERM, &g_old_term, nullptr);
  ::sigaction(SIGINT, &g_old_int, nullptr);
  ::sigaction(SIGALRM, &g_old_alrm, nullptr);
  g_installed = 0;
}

bool TerminationSignal::requested() const { return g_signal != 0; }

int TerminationSignal::signal_number() const { return g_signal; }

std::optional<std::string> TerminationSignal::stop_reason() const {
  if (!requested()) return std::nullopt;
  return std::string("stopped by ") + (g_signal == SIGINT ? "SIGINT" : "SIGTERM");
}

void TerminationSignal::end(const std::string& role, const std::string& run_id,
                            const std::filesystem::path& shm_dir) const {
  const int sig = signal_number() != 0 ? signal_number() : SIGTERM;
  const auto wait_until = (requested() ? signal_time() : Clock::now()) +
                          std::chrono::seconds(g_fallback_s) + kAfterFallback;
  // Our own SIGALRM moves past the wait: this process is not the hung one.
  const auto budget = std::chrono::duration_cast<std::chrono::microseconds>(
      std::max(wait_until - Clock::now(), Clock::duration::zero()) + kAfterFallback);
  itimerval timer{};
  timer.it_value.tv_sec = budget.count() / 1000000;
  timer.it_value.tv_usec = budget.count() % 1000000;
  ::setitimer(ITIMER_REAL, &timer, nullptr);
  spdlog::info("{}: {}; its DDS participant is deleted", role,
               stop_reason().value_or("stopped by SIGTERM"));
  const bool wait = !parent_is_launcher();
  while (wait && lower_peer_alive(run_id) && Clock::now() < wait_until) {
    std::this_thread::sleep_for(kPeerPoll);
  }
  const int removed = remove_stale_fastdds_shm(shm_dir);
  if (removed > 0) spdlog::info("{}: removed {} Fast DDS files of dead processes", role, removed);
  spdlog::default_logger()->flush();
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  ::sigaction(sig, &dfl, nullptr);
  sigset_t only;
  ::sigemptyset(&only);
  ::sigaddset(&only, sig);
  ::sigprocmask(SIG_UNBLOCK, &only, nullptr);
  ::raise(sig);
  // Reached only as the init of a container (docker/role.sh execs the role), whose own signals
  // with the default action the kernel ignores: the exit status of a shell's killed command.
  ::_exit(128 + sig);
}

}  // namespace skyweave
