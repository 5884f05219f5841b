#include "common/io/config_resolve.h"

#include <algorithm>
#include <string>
#include <utility>

#include "common/formation/strategy.h"
#include "common/util/streams.h"

namespace skyweave {
namespace {

std::string count_text(std::size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

void check_area(const ConfigDraft& d) {
  const Area& a = d.config.scenario.area;
  if (!(a.x_max_m > a.x_min_m)) {
    config_fail(d.origins.at("area.x_max_m"), "area.x_max_m",
                format_number(a.x_max_m) + " is not greater than area.x_min_m",
                "> " + format_number(a.x_min_m));
  }
  if (!(a.y_max_m > a.y_min_m)) {
    config_fail(d.origins.at("area.y_max_m"), "area.y_max_m",
                format_number(a.y_max_m) + " is not greater than area.y_min_m",
                "> " + format_number(a.y_min_m));
  }
}

void check_inside(const Area& a, const LocatedPoint& p) {
  if (a.contains(p.point)) return;
  config_fail(p.origin, p.key,
              std::string(p.origin.is_default ? "the default " : "") + format_point(p.point) +
                  " is outside the area",
              "x in [" + format_number(a.x_min_m) + ", " + format_number(a.x_max_m) + "], y in [" +
                  format_number(a.y_min_m) + ", " + format_number(a.y_max_m) + "]");
}

Vec2 uniform_point(const Area& a, Rng& rng) {
  const double x = rng.uniform(a.x_min_m, a.x_max_m);
  const double y = rng.uniform(a.y_min_m, a.y_max_m);
  return {x, y};
}

std::vector<Vec2> resolve_uav_start(const ConfigDraft& d) {
  const Scenario& s = d.config.scenario;
  const auto count = static_cast<std::size_t>(s.uavs.count);
  if (d.uav_start_mode == "same") {
    // A BS away from the service area (section VI: "far away ... in the upper right corner"): the
    // UAVs take off from the area's point nearest it, since they fly inside the area only.
    const Vec2 bs = d.bs_position.point;
    const Vec2 nearest{std::clamp(bs.x, s.area.x_min_m, s.area.x_max_m),
                       std::clamp(bs.y, s.area.y_min_m, s.area.y_max_m)};
    return std::vector<Vec2>(count, nearest);
  }
  std::vector<Vec2> start;
  if (d.uav_start_mode == "random") {
    Rng rng = streams::uav_starts(s.seed);
    for (std::size_t i = 0; i < count; ++i) start.push_back(uniform_point(s.area, rng));
    return start;
  }
  if (d.uav_start.size() != count) {
    config_fail(d.origins.at("uavs.start"), "uavs.start",
                count_text(d.uav_start.size(), "point") + " for " + count_text(count, "UAV"),
                "a list of uavs.count = " + std::to_string(count) + " [x, y] points, same, random");
  }
  for (const auto& p : d.uav_start) {
    check_inside(s.area, p);
    start.push_back(p.point);
  }
  return start;
}

std::vector<Vec2> resolve_gu_positions(const ConfigDraft& d) {
  const Scenario& s = d.config.scenario;
  std::vector<Vec2> positions;
  if (!d.given("gus.positions")) {
    Rng rng = streams::gu_layout(s.seed);
    for (int i = 0; i < d.gu_count; ++i) positions.push_back(uniform_point(s.area, rng));
    return positions;
  }
  const std::size_t n = d.gu_positions.size();
  if (d.given("gus.layout")) {
    config_fail(d.origins.at("gus.layout"), "gus.layout", "given together with gus.positions",
                "only one of gus.layout and gus.positions");
  }
  if (n < 1 || n > static_cast<std::size_t>(kMaxGroundUsers)) {
    config_fail(d.origins.at("gus.positions"), "gus.positions",
                "a list of " + count_text(n, "point"),
                "a list of 1 to " + std::to_string(kMaxGroundUsers) + " [x, y] points");
  }
  if (d.given("gus.count") && static_cast<std::size_t>(d.gu_count) != n) {
    config_fail(d.origins.at("gus.count"), "gus.count",
                std::to_string(d.gu_count) + " does not match the " + count_text(n, "point") +
                    " of gus.positions",
                "absent or " + std::to_string(n));
  }
  for (const auto& p : d.gu_positions) {
    check_inside(s.area, p);
    positions.push_back(p.point);
  }
  return positions;
}

std::vector<GroundUser> resolve_gus(const ConfigDraft& d) {
  const std::vector<Vec2> positions = resolve_gu_positions(d);
  if (d.gu_data_bits_is_list && d.gu_data_bits.size() != positions.size()) {
    config_fail(
        d.origins.at("gus.data_bits"), "gus.data_bits",
        "a list of " + count_text(d.gu_data_bits.size(), "value") + " for " +
            count_text(positions.size(), "GU"),
        "one integer > 0, or a list of " + std::to_string(positions.size()) + " integers > 0");
  }
  std::vector<GroundUser> gus;
  for (std::size_t m = 0; m < positions.size(); ++m) {
    gus.push_back({positions[m], d.gu_data_bits[d.gu_data_bits_is_list ? m : 0]});
  }
  return gus;
}

std::vector<std::vector<Vec2>> resolve_waypoints(const ConfigDraft& d) {
  const Scenario& s = d.config.scenario;
  const auto count = static_cast<std::size_t>(s.uavs.count);
  if (d.waypoints.size() > count) {
    config_fail(d.origins.at("policy.waypoints"), "policy.waypoints",
                count_text(d.waypoints.size(), "list") + " for " + count_text(count, "UAV"),
                "at most uavs.count = " + std::to_string(count) + " lists");
  }
  std::vector<std::vector<Vec2>> waypoints;
  for (const auto& list : d.waypoints) {
    waypoints.emplace_back();
    for (const auto& p : list) {
      check_inside(s.area, p);
      waypoints.back().push_back(p.point);
    }
  }
  return waypoints;
}

// Joint-MADDPG's actor picks the hops (formation.strategy learned); no other algorithm has hops to
// give. learn.algo joint switches the strategy, also over a scenario file's (configs/paper.yaml
// names eda_nf); only an override (`--set formation.strategy=...`) naming another is an error.
void resolve_learned_formation(ConfigDraft& d) {
  std::string& strategy = d.config.scenario.formation.strategy;
  const bool joint = d.config.learn.algo == Algo::kJoint;
  const Origin& origin = d.origins.at("formation.strategy");
  if (joint && strategy != "learned") {
    if (d.given("formation.strategy") && origin.file == "--set") {
      config_fail(origin, "formation.strategy", strategy + " does not go with learn.algo joint",
                  "learned");
    }
    strategy = "learned";
  }
  if (!joint && strategy == "learned") {
    std::string others;  // every registered strategy but `learned`
    for (const std::string& name : formation_strategy_names()) {
      if (name != "learned") others += (others.empty() ? "" : ", ") + name;
    }
    config_fail(origin, "formation.strategy", "learned needs learn.algo joint", others);
  }
}

// Hub discovery announces over UDP loopback to fixed ports: it needs UDP, one host and no server.
void check_discovery(const ConfigDraft& d) {
  const DdsConfig& dds = d.config.dds;
  if (dds.discovery != "hubs") return;
  if (dds.transport == "shm") {
    config_fail(d.origins.at("dds.discovery"), "dds.discovery",
                "hubs announces over UDP loopback, which dds.transport shm leaves out", "simple");
  }
  if (!dds.discovery_server.empty()) {
    config_fail(d.origins.at("dds.discovery"), "dds.discovery",
                "hubs does not go with dds.discovery_server", "simple");
  }
}

// Static endpoint discovery tells the run's own participants, and no other, of each other's
// endpoints: it rides on hub discovery's fixed participants, and whatever joins from outside or
// must authenticate its endpoints (a recorder, extra readers, DDS Security) would never match.
void check_endpoint_discovery(const ConfigDraft& d) {
  const DdsConfig& dds = d.config.dds;
  if (dds.endpoint_discovery != "static") return;
  const Origin& origin = d.origins.at("dds.endpoint_discovery");
  const auto fail = [&](const std::string& why) {
    config_fail(origin, "dds.endpoint_discovery", "static " + why, "auto or simple");
  };
  if (dds.discovery == "simple") fail("needs dds.discovery hubs (or auto), not simple");
  if (dds.transport == "shm") fail("needs dds.discovery hubs, which dds.transport shm leaves out");
  if (!dds.discovery_server.empty()) fail("does not go with dds.discovery_server");
  if (dds.extra_readers > 0) fail("leaves out the dds.extra_readers: they would never match");
  if (!dds.security_dir.empty()) fail("does not go with dds.security.dir (DDS Security)");
}

// Fast DDS refuses a UDP transport whose receive buffer is smaller than its largest message
// (65500 bytes): the participant would not start.
void check_udp_receive_buffer(const ConfigDraft& d) {
  const int kb = d.config.dds.udp_receive_buffer_kb;
  if (kb == 0 || kb >= 64) return;
  config_fail(d.origins.at("dds.udp_receive_buffer_kb"), "dds.udp_receive_buffer_kb",
              std::to_string(kb) + " KiB is less than a UDP message of Fast DDS (64 KiB)",
              "0 (auto) or [64, 1048576]");
}

// Below 1 ms a period would only spend CPU on heartbeats (0 is auto).
void check_heartbeat(const ConfigDraft& d) {
  const double ms = d.config.dds.heartbeat_ms;
  if (ms == 0 || ms >= 1) return;
  config_fail(d.origins.at("dds.heartbeat_ms"), "dds.heartbeat_ms",
              format_number(ms) + " ms is less than 1 ms", "0 (auto) or [1, 10000]");
}

// A UAV is lost after ceil(lost_ms / slot_ms) missed slots: below one slot the rule would mark a
// UAV lost for the very first action it misses, whatever lost_ms says.
void check_lost(const ConfigDraft& d) {
  const ClockConfig& clock = d.config.clock;
  if (clock.mode != ClockMode::kRealtime || clock.lost_ms >= clock.slot_ms) return;
  const Origin& origin = d.origins.at("clock.lost_ms");
  config_fail(origin, "clock.lost_ms",
              std::string(origin.is_default ? "the default " : "") + format_number(clock.lost_ms) +
                  " is less than clock.slot_ms in realtime mode",
              ">= " + format_number(clock.slot_ms));
}

}  // namespace

Config resolve_config(ConfigDraft draft) {
  check_area(draft);
  check_discovery(draft);
  check_endpoint_discovery(draft);
  check_udp_receive_buffer(draft);
  check_heartbeat(draft);
  check_lost(draft);
  resolve_learned_formation(draft);
  std::vector<Vec2> start = resolve_uav_start(draft);
  std::vector<GroundUser> gus = resolve_gus(draft);
  std::vector<std::vector<Vec2>> waypoints = resolve_waypoints(draft);
  Config config = std::move(draft.config);
  config.scenario.bs.position = draft.bs_position.point;
  config.scenario.uavs.start = std::move(start);
  config.scenario.gus = std::move(gus);
  config.waypoints = std::move(waypoints);
  return config;
}

}  // namespace skyweave
