#include "launcher/slot_floor_processes.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "common/io/run_directory.h"
#include "common/transport/topology.h"
#include "launcher/supervisor.h"
#include "launcher/swarm_run.h"

namespace skyweave {

namespace fs = std::filesystem;

namespace {

std::string last_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

}  // namespace

std::string share_to_json(const SlotFloorShare& s) {
  const nlohmann::json j{{"observations", s.observations},
                         {"observations_foreign", s.observations_foreign},
                         {"statuses", s.statuses},
                         {"actions", s.actions},
                         {"formations", s.formations},
                         {"experiences", s.experiences},
                         {"proposals", s.proposals},
                         {"policies", s.policies},
                         {"cpu_s", s.cpu_s},
                         {"took_us", s.took_us},
                         {"timed_s", s.timed_s}};
  return j.dump();
}

SlotFloorShare share_from_json(const std::string& text, const std::string& source) {
  try {
    const auto j = nlohmann::json::parse(text);
    SlotFloorShare s;
    s.observations = j.at("observations").get<long>();
    s.observations_foreign = j.at("observations_foreign").get<long>();
    s.statuses = j.at("statuses").get<long>();
    s.actions = j.at("actions").get<long>();
    s.formations = j.at("formations").get<long>();
    s.experiences = j.at("experiences").get<long>();
    s.proposals = j.at("proposals").get<long>();
    s.policies = j.at("policies").get<long>();
    s.cpu_s = j.at("cpu_s").get<double>();
    s.took_us = j.at("took_us").get<std::vector<double>>();
    s.timed_s = j.at("timed_s").get<double>();
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("slot-floor: " + source + " holds no share: " + e.what());
  }
}

SlotFloorResult measure_slot_floor_processes(const Config& config, int uavs, int slots,
                                             const std::string& program, bool training) {
  if (uavs < 1) throw std::invalid_argument("slot-floor: uavs must be >= 1");
  if (slots < 1) throw std::invalid_argument("slot-floor: slots must be >= 1");
  const fs::path dir = fs::temp_directory_path() / ("skyweave-floor-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const RunDirectory files(dir);
  // Discovery as a swarm's on this host (the floor's participants take no XML profile) and, for
  // hubs, a domain with the participants' ports free, held until the floor's processes are gone.
  Config floor = config;
  floor.dds.discovery = pick_discovery(floor.dds, dds::default_profile_discovery(""));
  const PickedDomain picked = floor.dds.discovery == "hubs"
                                  ? pick_domain(floor.dds.domain, uavs + 2, floor.dds.discovery,
                                                std::hash<std::string>{}(dir.string()))
                                  : PickedDomain{floor.dds.domain, std::nullopt};
  floor.dds.domain = picked.domain;
  files.write_file("config.yaml", to_yaml(floor));
  std::vector<std::string> roles = {"env", "bs"};
  for (int i = 1; i <= uavs; ++i) roles.push_back(uav_name(i));
  std::vector<ChildSpec> children;
  for (const std::string& role : roles) {
    const std::string stem = role_file_stem(role);
    children.push_back({role,
                        {program, "bench", "slot-floor", "--config", (dir / "config.yaml").string(),
                         "--uavs", std::to_string(uavs), "--slots", std::to_string(slots), "--flow",
                         training ? "training" : "scripted", "--role", role, "--share",
                         (dir / (stem + ".json")).string()},
                        {},
                        (dir / (stem + ".log")).string()});
  }
  std::vector<SlotFloorShare> shares;
  {
    Supervisor supervisor(children);
    supervisor.start();
    while (!supervisor.all_exited_ok()) {
      if (const auto failure = supervisor.poll()) {
        // The failure names its child first ("uav 2 was killed by ...").
        std::string said;
        for (const ChildSpec& c : children) {
          if (failure->compare(0, c.name.size() + 1, c.name + " ") == 0) {
            said = last_line(c.log_file);
          }
        }
        supervisor.stop_all();
        // The logs stay for a look at the whole story.
        throw std::runtime_error("slot-floor: " + *failure + (said.empty() ? "" : ": " + said) +
                                 " (every participant's log: " + dir.string() + ")");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  for (const std::string& role : roles) {
    const fs::path file = dir / (role_file_stem(role) + ".json");
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    shares.push_back(share_from_json(text.str(), file.string()));
  }
  fs::remove_all(dir);
  return combine_slot_floor(shares, slots);
}

}  // namespace skyweave
