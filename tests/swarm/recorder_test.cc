// Readers from outside a run (docs/protocol.md, "Extra readers"): `skyweave record` and a
// subscriber of another DDS vendor (Eclipse Cyclone DDS, built here from Debian's package) join a
// real hub swarm started with dds.extra_readers 1 and must see every slot from the first on. What
// they should have seen is computed from the run's own slots.csv and summary.json, not from the
// recorder's code.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include "tests/launcher/cli_util.h"

namespace skyweave {
namespace {

using testing::kPaper;
using testing::read_file;
using testing::run_skyweave;
using testing::scratch;
namespace fs = std::filesystem;

constexpr int kUavs = 3;

// 2 episodes of 30 slots, 3 UAVs, random flights: every topic of a scripted run is busy.
std::string swarm_args(const fs::path& out, const std::string& run_id) {
  return "swarm --config " + kPaper + " --episodes 2 --seed 4 --uavs " + std::to_string(kUavs) +
         " --policy random --set episode.slots=30 --set clock.stall_s=20 "
         "--set dds.extra_readers=1 --restart never --run-id " +
         run_id + " --out " + out.string();
}

// A shell command in the background: its exit code and output once joined.
class Background {
 public:
  explicit Background(std::string command)
      : thread_([this, command = std::move(command)] { result_ = testing::run_shell(command); }) {}
  ~Background() {
    if (thread_.joinable()) thread_.join();
  }
  int join() {
    thread_.join();
    return result_.exit_code;
  }
  const std::string& output() const { return result_.output; }

 private:
  testing::CommandResult result_;
  std::thread thread_;
};

using SlotKey = std::pair<int, int>;           // episode, slot
using UavSlotKey = std::tuple<int, int, int>;  // episode, slot, uav

// The (episode, slot, uav) rows of slots.csv: what every UAV did in every slot of the run.
std::set<UavSlotKey> slot_rows(const fs::path& run) {
  std::istringstream in(read_file(run / "slots.csv"));
  std::string line;
  std::getline(in, line);  // header: episode,slot,uav,...
  std::set<UavSlotKey> rows;
  while (std::getline(in, line)) {
    int e = 0, s = 0, u = 0;
    EXPECT_EQ(std::sscanf(line.c_str(), "%d,%d,%d,", &e, &s, &u), 3) << line;
    rows.insert({e, s, u});
  }
  return rows;
}

// Waits (at most 30 s) for the swarm's run.json; its DDS domain.
// What a reader saw of a run: the slots it was told of, the (episode, slot, uav) keys of the
// per-UAV topics by their short name (status, action, observation), the processes whose final
// metrics came, and the run ends.
struct Seen {
  std::set<SlotKey> slots;
  std::map<std::string, std::set<UavSlotKey>> keyed;
  std::set<std::string> finals;
  int run_ends = 0;
};

// Against slots.csv's rows of a lockstep run: every UAV's observation, status and action in every
// slot (the env observes once more at an episode's end), no slot start but one run end (a lockstep
// slot begins with its observations), the final metrics of every process.
void expect_every_slot(Seen seen, const std::set<UavSlotKey>& rows) {
  EXPECT_TRUE(std::includes(seen.keyed["observation"].begin(), seen.keyed["observation"].end(),
                            rows.begin(), rows.end()));
  EXPECT_TRUE(seen.slots.empty());
  EXPECT_EQ(seen.run_ends, 1);
  EXPECT_EQ(seen.keyed["status"], rows);
  EXPECT_EQ(seen.keyed["action"], rows);
  EXPECT_EQ(seen.finals, (std::set<std::string>{"env", "bs", "uav 1", "uav 2", "uav 3"}));
}

int domain_of_run(const fs::path& run) {
  for (int i = 0; i < 600 && !fs::exists(run / "run.json"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const auto j = nlohmann::json::parse(read_file(run / "run.json"), nullptr, false);
  return j.is_object() ? j["dds"].value("domain", -1) : -1;
}

TEST(Recorder, RecordsEverySampleOfAHubSwarmFromItsFirstSlot) {
  const fs::path dir = scratch("recorder-record");
  const std::string run_id = "record-" + std::to_string(::getpid());
  Background swarm(std::string(SKYWEAVE_BINARY) + " " + swarm_args(dir / "swarm", run_id));
  const auto record = run_skyweave("record --run " + (dir / "swarm").string() + " --out " +
                                   (dir / "samples.jsonl").string());
  ASSERT_EQ(swarm.join(), 0) << swarm.output();
  ASSERT_EQ(record.exit_code, 0) << record.output;

  // The swarm says on stderr where it runs: the domain of run.json, hub discovery.
  const auto run_json = nlohmann::json::parse(read_file(dir / "swarm" / "run.json"));
  const std::string where = "swarm: run " + run_id + " on DDS domain " +
                            std::to_string(run_json["dds"]["domain"].get<int>()) +
                            ", discovery hubs, waiting for 1 extra reader(s)";
  EXPECT_NE(swarm.output().find(where), std::string::npos) << swarm.output();

  std::map<std::string, long> per_topic;
  Seen seen;
  long slot_metric_rows = 0;
  std::istringstream in(read_file(dir / "samples.jsonl"));
  for (std::string line; std::getline(in, line);) {
    const auto j = nlohmann::json::parse(line);
    const std::string topic = j["topic"];
    const auto& d = j["data"];
    ASSERT_EQ(d["run_id"], run_id) << line;
    EXPECT_GT(j["source_ns"].get<long>(), 0) << line;
    per_topic[topic] += 1;
    if (topic == "skyweave/slot") {
      if (d["run_end"].get<bool>()) {
        ++seen.run_ends;
      } else {
        EXPECT_TRUE(seen.slots.insert({d["episode"].get<int>(), d["slot"].get<int>()}).second)
            << "twice: " << line;
      }
    } else if (topic == "skyweave/observation" || topic == "skyweave/action" ||
               topic == "skyweave/status") {
      const UavSlotKey key{d["episode"].get<int>(), d["slot"].get<int>(), d["uav"].get<int>()};
      const std::string name = topic.substr(std::string("skyweave/").size());
      EXPECT_TRUE(seen.keyed[name].insert(key).second) << "twice: " << line;
      if (name != "action") {
        EXPECT_TRUE(d.contains("x") && d["x"].is_number()) << line;
      }
    } else if (topic == "skyweave/metrics") {
      if (d["kind"] == "SLOT") slot_metric_rows += static_cast<long>(d["rows"].size());
      if (d["kind"] == "FINAL") seen.finals.insert(d["source"]);
    }
  }
  const auto rows = slot_rows(dir / "swarm");
  ASSERT_EQ(rows.size(), 2u * 30u * kUavs);
  expect_every_slot(seen, rows);
  // The metrics' slot rows are the rows of slots.csv.
  EXPECT_EQ(slot_metric_rows, static_cast<long>(rows.size()));
  // As many samples as the run's writers counted, topic by topic. The env's counters are taken
  // before it sends the run's end, the one slot sample of a lockstep run: none on skyweave/slot.
  const auto summary = nlohmann::json::parse(read_file(dir / "swarm" / "summary.json"));
  EXPECT_EQ(per_topic["skyweave/slot"], 1);
  EXPECT_FALSE(summary["topics"].contains("skyweave/slot")) << summary["topics"].dump();
  for (const char* topic :
       {"skyweave/observation", "skyweave/action", "skyweave/status", "skyweave/formation"}) {
    EXPECT_EQ(per_topic[topic], summary["topics"][topic]["messages"].get<long>()) << topic;
  }
}

TEST(Recorder, SwarmWaitsForTheExtraReaderAndNamesItWhenNoneComes) {
  const fs::path dir = scratch("recorder-none");
  const auto swarm = run_skyweave(
      swarm_args(dir / "swarm", "lonely-" + std::to_string(::getpid())) + " --discovery-timeout 3");
  EXPECT_EQ(swarm.exit_code, 1) << swarm.output;
  // No process announced itself: each waits for the reader that is not there, the launcher too,
  // which says so among its unmatched endpoints (on a slow machine others may still be listed
  // before it: the roles' own endpoints are not all matched after 3 s).
  const auto launcher = swarm.output.find("launcher unmatched: ");
  ASSERT_NE(launcher, std::string::npos) << swarm.output;
  const std::string unmatched =
      swarm.output.substr(launcher, swarm.output.find(" (logs in", launcher) - launcher);
  EXPECT_NE(unmatched.find("skyweave/ready has 0 of 1 extra readers"), std::string::npos)
      << swarm.output;
  EXPECT_FALSE(fs::exists(dir / "swarm" / "slots.csv") &&
               read_file(dir / "swarm" / "slots.csv").find("\n0,0,") != std::string::npos)
      << "a slot ran without the extra reader";
}

// Static endpoint discovery tells no participant outside the run of the run's endpoints: the
// recorder says so instead of waiting for samples that cannot come.
TEST(Recorder, RefusesARunWithStaticEndpointDiscovery) {
  const fs::path dir = scratch("recorder-static");
  const auto record =
      run_skyweave("record --config " + kPaper + " --run-id static-run " +
                   "--set dds.endpoint_discovery=static --out " + (dir / "r.jsonl").string());
  EXPECT_EQ(record.exit_code, 2) << record.output;
  EXPECT_NE(record.output.find("record: run static-run has dds.endpoint_discovery static"),
            std::string::npos)
      << record.output;
  EXPECT_FALSE(fs::exists(dir / "r.jsonl"));
  EXPECT_FALSE(fs::exists(dir / "r.jsonl.tmp"));
}

// Debian's Cyclone DDS (cyclonedds-dev for the library and headers, cyclonedds-tools for idlc),
// installed when missing: the suite runs as root on a fresh machine.
bool cyclone_installed() {
  return std::system("command -v idlc >/dev/null && test -f /usr/include/dds/dds.h") == 0;
}

TEST(Recorder, CycloneSubscriberSeesEverySlotOfALockstepSwarm) {
  if (!cyclone_installed()) {
    ASSERT_EQ(::geteuid(), 0u) << "Cyclone DDS is missing and installing it needs root: "
                                  "apt-get install cyclonedds-dev cyclonedds-tools";
    ASSERT_EQ(std::system("DEBIAN_FRONTEND=noninteractive apt-get install -y -q cyclonedds-dev "
                          "cyclonedds-tools >/tmp/skyweave-cyclone-apt.log 2>&1 || "
                          "(apt-get update -q >>/tmp/skyweave-cyclone-apt.log 2>&1 && "
                          "DEBIAN_FRONTEND=noninteractive apt-get install -y -q cyclonedds-dev "
                          "cyclonedds-tools >>/tmp/skyweave-cyclone-apt.log 2>&1)"),
              0)
        << "see /tmp/skyweave-cyclone-apt.log";
  }
  const fs::path dir = scratch("recorder-cyclone");
  const fs::path gen = dir / "gen";
  fs::create_directories(gen);
  const std::string src = SKYWEAVE_SOURCE_DIR;
  // Cyclone's own C types of every IDL file, then the subscriber against them.
  const std::string build = "cd " + gen.string() + " && for f in " + src +
                            "/idl/*.idl; do idlc -l c \"$f\" || exit 1; done && cc -O1 -I. -o " +
                            (dir / "cyclone_reader").string() + " " + src +
                            "/tests/tools/cyclone_reader.c *.c -lddsc > " +
                            (dir / "build.log").string() + " 2>&1";
  ASSERT_EQ(std::system(build.c_str()), 0) << read_file(dir / "build.log");

  const std::string run_id = "cyclone-" + std::to_string(::getpid());
  Background swarm(std::string(SKYWEAVE_BINARY) + " " + swarm_args(dir / "swarm", run_id));
  const int domain = domain_of_run(dir / "swarm");
  ASSERT_GT(domain, 0) << swarm.output();
  // The shipped configuration: loopback and the host's interface, the hubs' ports as peers.
  Background reader("CYCLONEDDS_URI=file://" + src + "/configs/dds/cyclone_join.xml " +
                    (dir / "cyclone_reader").string() + " " + std::to_string(domain) + " " +
                    run_id + " " + std::to_string(kUavs) + " 90");
  ASSERT_EQ(swarm.join(), 0) << swarm.output();
  ASSERT_EQ(reader.join(), 0) << reader.output();

  Seen seen;
  std::istringstream in(reader.output());
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string what;
    words >> what;
    int e = -1, s = -1, u = -1;
    if (what == "slot") {
      words >> e >> s >> u;  // u: run_end
      if (u == 1) {
        ++seen.run_ends;
      } else {
        EXPECT_TRUE(seen.slots.insert({e, s}).second) << "twice: " << line;
      }
    } else if (what == "observation" || what == "action" || what == "status") {
      words >> e >> s >> u;
      seen.keyed[what].insert({e, s, u});
    } else if (what == "metrics") {
      std::string kind, source;
      words >> kind;
      std::getline(words >> std::ws, source);
      if (kind == "FINAL") seen.finals.insert(source);
    }
  }
  const auto rows = slot_rows(dir / "swarm");
  ASSERT_EQ(rows.size(), 2u * 30u * kUavs);
  expect_every_slot(seen, rows);
}

}  // namespace
}  // namespace skyweave
