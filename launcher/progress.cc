#include "launcher/progress.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>

namespace skyweave {

Progress::Progress(int total_episodes)
    : Progress(total_episodes, stderr, ::isatty(STDERR_FILENO)) {}

Progress::Progress(int total_episodes, std::FILE* out, bool terminal)
    : total_(total_episodes), out_(out), tty_(terminal), start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
  if (tty_) std::fputc('\n', out_);
}

void Progress::episode_done(int done, long long slots, double last_reward) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(slots) / elapsed : 0.0;
  const double eta = done > 0 ? elapsed / done * (total_ - done) : 0.0;
  if (tty_) {
    const int width = 30, filled = total_ > 0 ? width * done / total_ : width;
    // ESC[K clears the rest of the line: a shorter line (a reward of fewer digits) leaves no
    // characters of the longer one before it.
    std::fprintf(out_, "\r[%.*s%*s] episode %d/%d  %.0f slots/s  ETA %02d:%02d  reward %.2f\x1b[K",
                 filled, "##############################", width - filled, "", done, total_, rate,
                 static_cast<int>(eta) / 60, static_cast<int>(eta) % 60, last_reward);
    std::fflush(out_);
  } else {
    spdlog::info("episode {}/{}: reward {:.3f}, {:.0f} slots/s, ETA {:.0f} s", done, total_,
                 last_reward, rate, eta);
  }
}

}  // namespace skyweave
