#include "common/transport/dds/pingpong.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "common/transport/dds/dds_session.h"
#include "common/transport/dds/intraprocess.h"

namespace skyweave {

namespace {

using dds::DdsSession;
using Clock = std::chrono::steady_clock;
constexpr int kWarmUp = 10;
constexpr auto kMatchTimeout = std::chrono::seconds(10);
constexpr auto kPongTimeout = std::chrono::seconds(5);

double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const auto rank = static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1) + 0.5);
  return sorted[std::min(rank, sorted.size() - 1)];
}

}  // namespace

PingPongResult measure_pingpong(const DdsConfig& dds, int round_trips) {
  if (round_trips < 1) throw std::invalid_argument("pingpong: round_trips must be >= 1");
  const dds::ScopedIntraprocessOff intraprocess_off;
  const std::string ping_topic = "skyweave/bench/ping", pong_topic = "skyweave/bench/pong";

  std::mutex mutex;
  std::condition_variable arrived;
  long last_pong = -1;

  // Declared in this order so the echo side (whose listener writes) goes first on the way out.
  DdsSession pinger(dds, "", {"pingpong", "pinger"});
  DdsSession echo(dds, "", {"pingpong", "echo"});
  const int ping_out = pinger.add_writer(Topic::kSlot, ping_topic);
  const int pong_in = pinger.add_reader(Topic::kSlot, pong_topic, [&](Message&& m) {
    {
      std::lock_guard lock(mutex);
      last_pong = std::get<msg::SlotStart>(m).slot();
    }
    arrived.notify_one();
  });
  const int pong_out = echo.add_writer(Topic::kSlot, pong_topic);
  const int ping_in =
      echo.add_reader(Topic::kSlot, ping_topic, [&](Message&& m) { echo.write(pong_out, m); });

  const auto give_up = Clock::now() + kMatchTimeout;
  while (pinger.matched_readers(ping_out) < 1 || pinger.matched_writers(pong_in) < 1 ||
         echo.matched_readers(pong_out) < 1 || echo.matched_writers(ping_in) < 1) {
    if (Clock::now() > give_up) {
      throw std::runtime_error("pingpong: the two participants did not match within 10 s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }

  std::vector<double> rtt_us;
  rtt_us.reserve(static_cast<std::size_t>(round_trips));
  msg::SlotStart ping;
  ping.run_id("pingpong");
  for (int i = 0; i < kWarmUp + round_trips; ++i) {
    ping.slot(static_cast<std::uint32_t>(i));
    const auto start = Clock::now();
    pinger.write(ping_out, Message(ping));
    std::unique_lock lock(mutex);
    if (!arrived.wait_for(lock, kPongTimeout, [&] { return last_pong == i; })) {
      throw std::runtime_error("pingpong: no pong for round trip " + std::to_string(i) +
                               " within 5 s");
    }
    const auto took = std::chrono::duration<double, std::micro>(Clock::now() - start).count();
    if (i >= kWarmUp) rtt_us.push_back(took);
  }
  std::sort(rtt_us.begin(), rtt_us.end());
  return {percentile(rtt_us, 0.50), percentile(rtt_us, 0.99), static_cast<int>(rtt_us.size())};
}

}  // namespace skyweave
