// Fast DDS XML profiles over real swarms (docs/protocol.md "XML profiles"): the default participant
// profile of `--dds-profile` or FASTRTPS_DEFAULT_PROFILES_FILE is what every process starts from,
// and the run's settings go on top of it.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "tests/launcher/cli_util.h"

extern char** environ;

namespace skyweave {
namespace {

namespace fs = std::filesystem;
namespace fdds = eprosima::fastdds::dds;
using testing::kPaper;
using testing::read_file;
using testing::run_skyweave;
using testing::scratch;
using testing::write_file;

const std::string kProfiles = std::string(SKYWEAVE_SOURCE_DIR) + "/configs/dds/";

// One lockstep episode of 20 slots with one UAV: four participants (env, bs, uav 1, launcher).
std::string short_run(const std::string& extra) {
  return "--config " + kPaper + " --episodes 1 --seed 3 --uavs 1 --policy random " +
         "--set episode.slots=20 --set clock.stall_s=20 " + extra;
}

bool is_fastdds_shm(const std::string& name) {
  for (const char* prefix : {"fastrtps_", "sem.fastrtps_", "fast_datasharing", "fastdds_"}) {
    if (name.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

// The Fast DDS files of /dev/shm that the processes whose command line contains `needle` map or
// hold open (what those processes created or use, whatever else runs on the machine), with their
// sizes in bytes.
using ShmFiles = std::map<std::string, std::uintmax_t>;
void add_fastdds_shm_of(const std::string& needle, ShmFiles& files) {
  auto add = [&](std::string path) {
    const auto at = path.find("/dev/shm/");
    if (at == std::string::npos) return;
    std::string name = path.substr(at + 9);
    if (const auto deleted = name.find(" (deleted)"); deleted != std::string::npos)
      name.resize(deleted);
    if (!is_fastdds_shm(name)) return;
    std::error_code size_error;
    const auto size = fs::file_size(fs::path("/dev/shm") / name, size_error);
    files[name] = std::max(files[name], size_error ? 0 : size);
  };
  std::error_code error;
  for (fs::directory_iterator it("/proc", error), end; !error && it != end; it.increment(error)) {
    const std::string pid = it->path().filename();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = read_file(it->path() / "cmdline");
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    if (cmdline.find(needle) == std::string::npos) continue;
    std::istringstream maps(read_file(it->path() / "maps"));
    for (std::string line; std::getline(maps, line);) add(line);
    std::error_code fd_error;
    for (fs::directory_iterator fd(it->path() / "fd", fd_error), fd_end; !fd_error && fd != fd_end;
         fd.increment(fd_error)) {
      std::error_code link_error;
      add(fs::read_symlink(fd->path(), link_error).string());
    }
  }
}

struct WatchedRun {
  testing::CommandResult result;
  ShmFiles shm;  // every Fast DDS file of /dev/shm the run's processes used
  int polls = 0;
};

// Runs `skyweave swarm ARGS --run-id RUN` and looks at its processes every 10 ms while it runs.
WatchedRun watch_swarm(const std::string& args, const std::string& run_id) {
  WatchedRun w;
  std::atomic<bool> done{false};
  std::thread swarm([&] {
    w.result = run_skyweave("swarm " + args + " --run-id " + run_id);
    done = true;
  });
  while (!done) {
    add_fastdds_shm_of("--run-id " + run_id, w.shm);
    ++w.polls;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  swarm.join();
  return w;
}

// The sizes of the participants' own shared-memory segments: fastrtps_ and 16 hex digits, with
// the `_el` lock file its participant holds while it lives. (A run's processes may also map a
// 1024-byte fastrtps_ file with no lock beside it: not a participant's segment.)
std::vector<std::uintmax_t> participant_segments(const ShmFiles& files) {
  const std::regex segment("fastrtps_[0-9a-f]{16}");
  std::vector<std::uintmax_t> sizes;
  for (const auto& [name, size] : files) {
    if (std::regex_match(name, segment) && files.count(name + "_el")) sizes.push_back(size);
  }
  return sizes;
}

std::string listed(const ShmFiles& files) {
  std::string s;
  for (const auto& [name, size] : files) s += name + " (" + std::to_string(size) + " B) ";
  return s;
}

std::string unique_run(const std::string& what) { return what + "-" + std::to_string(::getpid()); }

class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const std::string& value) : name_(name) {
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnvironment() { ::unsetenv(name_); }
  ScopedEnvironment(const ScopedEnvironment&) = delete;
  ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

 private:
  const char* name_;
};

TEST(XmlProfile, UdpOnlyProfileCreatesNoSharedMemory) {
  const fs::path dir = scratch("xml-udp-only");
  // The baseline shows the watch sees what it looks for: Fast DDS's builtin transports give each
  // of the four participants a segment of its own.
  const WatchedRun baseline = watch_swarm(
      short_run("--restart never --out " + (dir / "default").string()), unique_run("xml-default"));
  ASSERT_EQ(baseline.result.exit_code, 0) << baseline.result.output;
  EXPECT_GE(participant_segments(baseline.shm).size(), 4u) << listed(baseline.shm);

  const WatchedRun udp = watch_swarm(short_run("--restart never --dds-profile " + kProfiles +
                                               "udp_only.xml --out " + (dir / "udp").string()),
                                     unique_run("xml-udp"));
  ASSERT_EQ(udp.result.exit_code, 0) << udp.result.output;
  EXPECT_GT(udp.polls, 10);  // the run was watched while it ran, not only after
  EXPECT_TRUE(udp.shm.empty()) << listed(udp.shm);
}

TEST(XmlProfile, UdpOnlyProfileFromTheEnvironmentCreatesNoSharedMemory) {
  const fs::path dir = scratch("xml-udp-env");
  const ScopedEnvironment profile("FASTRTPS_DEFAULT_PROFILES_FILE", kProfiles + "udp_only.xml");
  const WatchedRun udp = watch_swarm(short_run("--restart never --out " + (dir / "udp").string()),
                                     unique_run("xml-udp-env"));
  ASSERT_EQ(udp.result.exit_code, 0) << udp.result.output;
  EXPECT_GT(udp.polls, 10);
  EXPECT_TRUE(udp.shm.empty()) << listed(udp.shm);
}

TEST(XmlProfile, UdpOnlySwarmEqualsSim) {
  const fs::path dir = scratch("xml-udp-sim");
  const std::string args = "--config " + kPaper +
                           " --episodes 2 --seed 11 --uavs 3 --policy random "
                           "--set episode.slots=20 --set clock.stall_s=20";
  const auto sim = run_skyweave("sim " + args + " --out " + (dir / "sim").string());
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  const auto swarm = run_skyweave("swarm " + args + " --restart never --dds-profile " + kProfiles +
                                  "udp_only.xml --out " + (dir / "swarm").string());
  ASSERT_EQ(swarm.exit_code, 0) << swarm.output;
  for (const char* f : {"episodes.csv", "slots.csv"}) {
    const std::string a = read_file(dir / "sim" / f), b = read_file(dir / "swarm" / f);
    // 2 episodes x 20 slots x 3 UAVs rows and a header.
    if (std::string(f) == "slots.csv") {
      EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 121);
    }
    EXPECT_TRUE(a == b) << f << " differs";
  }
}

TEST(XmlProfile, LargeMessagesProfileEnlargesTheSegmentsAndTrainsLikeSim) {
  const fs::path dir = scratch("xml-large");
  const std::string args = "--config " + kPaper +
                           " --episodes 2 --seed 4 --uavs 2 --algo layered "
                           "--set episode.slots=20 --set clock.stall_s=20";
  const auto sim = run_skyweave("sim " + args + " --out " + (dir / "sim").string());
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  // --restart never: a restartable swarm runs over UDP alone, whatever the profile's transports.
  const WatchedRun swarm = watch_swarm(args + " --restart never --dds-profile " + kProfiles +
                                           "large_messages.xml --out " + (dir / "swarm").string(),
                                       unique_run("xml-large"));
  ASSERT_EQ(swarm.result.exit_code, 0) << swarm.result.output;
  // The profile's 4 MiB segment (4194304 B and Fast DDS's bookkeeping) in each of the five
  // participants, where Fast DDS's default is 549408 B.
  const auto segments = participant_segments(swarm.shm);
  EXPECT_GE(segments.size(), 5u) << listed(swarm.shm);
  for (const auto size : segments) EXPECT_GT(size, 4194304u) << listed(swarm.shm);
  for (const char* f : {"episodes.csv", "slots.csv"}) {
    EXPECT_TRUE(read_file(dir / "sim" / f) == read_file(dir / "swarm" / f)) << f << " differs";
  }
  const auto summary = nlohmann::json::parse(read_file(dir / "swarm" / "summary.json"));
  EXPECT_GT(summary["topics"]["skyweave/policy"]["messages"].get<long>(), 0) << summary.dump();
}

// Collects the names of the participants it discovers on its domain.
class NameListener : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(
      fdds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status != eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT)
      return;
    std::lock_guard lock(mutex_);
    names_.insert(info.info.m_participantName.to_string());
  }
  std::set<std::string> names() const {
    std::lock_guard lock(mutex_);
    return names_;
  }

 private:
  mutable std::mutex mutex_;
  std::set<std::string> names_;
};

TEST(XmlProfile, ParticipantNameOfTheProfileIsDiscovered) {
  const fs::path dir = scratch("xml-name");
  const std::string fleet = "fleet-" + std::to_string(::getpid());
  write_file(dir / "named.xml",
             "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n"
             "<dds xmlns=\"http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles\"><profiles>\n"
             "  <participant profile_name=\"named\" is_default_profile=\"true\">\n"
             "    <rtps><name>" +
                 fleet +
                 "</name></rtps>\n"
                 "  </participant>\n"
                 "</profiles></dds>\n");
  // Simple discovery on a domain of the test's own: hub runs announce themselves to their peers
  // only, and a listener would never hear of them.
  const int domain = 150 + ::getpid() % 50;
  NameListener listener;
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* watcher =
      factory->create_participant(domain, fdds::PARTICIPANT_QOS_DEFAULT, &listener);
  ASSERT_NE(watcher, nullptr);
  const auto run = run_skyweave(
      "swarm " + short_run("--set dds.discovery=simple --set dds.domain=" + std::to_string(domain) +
                           " --dds-profile " + (dir / "named.xml").string() + " --out " +
                           (dir / "run").string() + " --run-id " + unique_run("xml-name")));
  factory->delete_participant(watcher);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::set<std::string> names = listener.names();
  for (const char* self : {"env", "bs", "uav 1", "launcher"}) {
    EXPECT_EQ(names.count(fleet + " " + self), 1u) << self << " not among: " << [&] {
      std::string s;
      for (const auto& n : names) s += "'" + n + "' ";
      return s;
    }();
  }
}

// Starts `fast-discovery-server -i 0` on 127.0.0.1:port; stops it when destroyed.
class DiscoveryServer {
 public:
  explicit DiscoveryServer(int port) {
    const std::string p = std::to_string(port);
    std::vector<std::string> args{"fast-discovery-server", "-i", "0", "-l", "127.0.0.1", "-p", p};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    if (::posix_spawnp(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid_ = 0;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~DiscoveryServer() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGTERM);
    ::waitpid(pid_, nullptr, 0);
  }
  DiscoveryServer(const DiscoveryServer&) = delete;
  DiscoveryServer& operator=(const DiscoveryServer&) = delete;
  bool started() const { return pid_ > 0; }

 private:
  pid_t pid_ = 0;
};

TEST(XmlProfile, DiscoveryClientProfileFindsThePeersThroughTheServer) {
  const fs::path dir = scratch("xml-client");
  // The shipped profile, pointed at a port of the test's own.
  const int port = 21000 + ::getpid() % 5000;
  std::string profile = read_file(kProfiles + "discovery_client.xml");
  const auto at = profile.find("<port>11811</port>");
  ASSERT_NE(at, std::string::npos);
  profile.replace(at, std::string("<port>11811</port>").size(),
                  "<port>" + std::to_string(port) + "</port>");
  write_file(dir / "client.xml", profile);
  const std::string with_profile = "--dds-profile " + (dir / "client.xml").string();

  // Without the server nobody finds anybody: the run's discovery is the profile's, not hubs.
  const auto alone = run_skyweave("swarm " + short_run(with_profile + " --discovery-timeout 3") +
                                  " --out " + (dir / "alone").string());
  EXPECT_NE(alone.exit_code, 0) << alone.output;
  EXPECT_NE(alone.output.find("discovery"), std::string::npos) << alone.output;

  const DiscoveryServer server(port);
  ASSERT_TRUE(server.started());
  const auto run =
      run_skyweave("swarm " + short_run(with_profile) + " --out " + (dir / "run").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string slots = read_file(dir / "run" / "slots.csv");
  EXPECT_EQ(std::count(slots.begin(), slots.end(), '\n'), 1 + 20);
}

}  // namespace
}  // namespace skyweave
