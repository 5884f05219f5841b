#include "common/io/config_schema.h"

#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>

#include "common/formation/strategy.h"
#include "common/io/config_schema_fields.h"

namespace skyweave {
namespace {

using namespace schema_fields;

YAML::Node point_node(Vec2 p) {
  YAML::Node node(YAML::NodeType::Sequence);
  node.push_back(number_node(p.x));
  node.push_back(number_node(p.y));
  node.SetStyle(YAML::EmitterStyle::Flow);
  return node;
}

YAML::Node points_node(const std::vector<Vec2>& points) {
  YAML::Node node(YAML::NodeType::Sequence);
  for (const Vec2& p : points) node.push_back(point_node(p));
  if (points.empty()) node.SetStyle(YAML::EmitterStyle::Flow);
  return node;
}

std::vector<LocatedPoint> read_points(const ConfigValue& v, const std::string& allowed) {
  require_list(v, allowed);
  std::vector<LocatedPoint> points;
  for (std::size_t i = 0; i < v.node.size(); ++i) {
    const ConfigValue element = element_value(v, i);
    points.push_back({read_point(element, "[x, y] in m"), element.key, element.origin});
  }
  return points;
}

// `uavs.start`: a named rule or an explicit list; which one is known only after uavs.count.
void read_uav_start(const ConfigValue& v, ConfigDraft& d) {
  const std::string allowed = "same, random, or a list of uavs.count [x, y] points";
  if (v.node.IsScalar()) {
    d.uav_start_mode = read_string(v, allowed);
    if (d.uav_start_mode != "same" && d.uav_start_mode != "random") {
      config_fail(v.origin, v.key, d.uav_start_mode + " is not an allowed value", allowed);
    }
    return;
  }
  if (!v.node.IsSequence()) {
    config_fail(v.origin, v.key, describe_node(v.node) + " is not a list or a name", allowed);
  }
  d.uav_start_mode = "list";
  d.uav_start = read_points(v, allowed);
}

// `gus.data_bits`: one workload for every GU or one per GU (matched against the GU count later).
void read_gu_data_bits(const ConfigValue& v, ConfigDraft& d) {
  const Range range = Range::positive();
  d.gu_data_bits.clear();
  d.gu_data_bits_is_list = v.node.IsSequence();
  if (!d.gu_data_bits_is_list) {
    d.gu_data_bits.push_back(read_integer(v, range));
    return;
  }
  for (std::size_t i = 0; i < v.node.size(); ++i) {
    d.gu_data_bits.push_back(read_integer(element_value(v, i), range));
  }
}

YAML::Node write_gu_data_bits(const Config& c) {
  const auto& gus = c.scenario.gus;
  if (gus.empty()) return YAML::Node(YAML::NodeType::Undefined);
  const bool all_equal = std::all_of(gus.begin(), gus.end(), [&](const GroundUser& gu) {
    return gu.data_bits == gus.front().data_bits;
  });
  if (all_equal) return text_node(std::to_string(gus.front().data_bits));
  YAML::Node node(YAML::NodeType::Sequence);
  for (const auto& gu : gus) node.push_back(text_node(std::to_string(gu.data_bits)));
  node.SetStyle(YAML::EmitterStyle::Flow);
  return node;
}

void read_waypoints(const ConfigValue& v, ConfigDraft& d) {
  const std::string allowed = "a list of at most uavs.count lists of [x, y] points";
  require_list(v, allowed);
  d.waypoints.clear();
  for (std::size_t i = 0; i < v.node.size(); ++i) {
    d.waypoints.push_back(read_points(element_value(v, i), allowed));
  }
}

YAML::Node write_waypoints(const Config& c) {
  YAML::Node node(YAML::NodeType::Sequence);
  for (const auto& list : c.waypoints) {
    YAML::Node points = points_node(list);
    points.SetStyle(YAML::EmitterStyle::Flow);
    node.push_back(points);
  }
  if (c.waypoints.empty()) node.SetStyle(YAML::EmitterStyle::Flow);
  return node;
}

void read_discovery_server(const ConfigValue& v, ConfigDraft& d) {
  const std::string allowed = "HOST:PORT with PORT in [1, 65535], or empty";
  const std::string text = read_string(v, allowed);
  if (!text.empty()) {
    const auto colon = text.rfind(':');
    const std::string port = colon == std::string::npos ? "" : text.substr(colon + 1);
    const bool digits =
        !port.empty() && port.size() <= 5 &&
        std::all_of(port.begin(), port.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
    if (colon == 0 || !digits || std::stoi(port) < 1 || std::stoi(port) > 65535) {
      config_fail(v.origin, v.key, text + " is not HOST:PORT", allowed);
    }
  }
  d.config.dds.discovery_server = text;
}

// A folder with what every participant of a secure run needs: its CA and governance (each role's
// own files are checked when its process starts).
void read_security_dir(const ConfigValue& v, ConfigDraft& d) {
  const std::string allowed = "a folder made by scripts/make-certs.sh, or empty";
  const std::string dir = read_string(v, allowed);
  if (!dir.empty()) {
    for (const char* file : {"ca.pem", "governance.p7s"}) {
      if (!std::filesystem::is_regular_file(std::filesystem::path(dir) / file)) {
        config_fail(v.origin, v.key, dir + " has no " + file, allowed);
      }
    }
  }
  d.config.dds.security_dir = dir;
}

std::vector<SchemaEntry> build_schema() {
  const Range any = Range::any(), positive = Range::positive(),
              non_negative = Range::non_negative();
  const std::string inside = "[x, y] inside the area";
  const Range gu_count_range = Range::closed(1, kMaxGroundUsers);
  std::vector<SchemaEntry> schema = {
      {"seed", "integer", "1", "", "an integer in [0, 18446744073709551615]",
       "scenario seed: GU layout and random UAV starts",
       [](const ConfigValue& v, ConfigDraft& d) { d.config.scenario.seed = read_unsigned(v); },
       [](const Config& c) { return text_node(std::to_string(c.scenario.seed)); }},
      number("area.x_min_m", SKYWEAVE_FIELD(scenario.area.x_min_m), "-1000", "m", any,
             "west edge of the service area"),
      number("area.x_max_m", SKYWEAVE_FIELD(scenario.area.x_max_m), "1000", "m", any,
             "east edge (> area.x_min_m)"),
      number("area.y_min_m", SKYWEAVE_FIELD(scenario.area.y_min_m), "-1000", "m", any,
             "south edge of the service area"),
      number("area.y_max_m", SKYWEAVE_FIELD(scenario.area.y_max_m), "1000", "m", any,
             "north edge (> area.y_min_m)"),
      integer("uavs.count", SKYWEAVE_FIELD(scenario.uavs.count), "3", "", Range::closed(1, 1024),
              "number of UAVs N"),
      {"uavs.start", "[x, y] list or name", "same", "m",
       "same, random, or a list of uavs.count [x, y] points",
       "start positions: same = all at the BS's ground position, random = uniform in the area from "
       "the seed",
       read_uav_start, [](const Config& c) { return points_node(c.scenario.uavs.start); }},
      number("uavs.altitude_m", SKYWEAVE_FIELD(scenario.uavs.altitude_m), "100", "m", positive,
             "flying altitude H"),
      number("uavs.v_max_mps", SKYWEAVE_FIELD(scenario.uavs.v_max_mps), "20", "m/s", positive,
             "maximum speed v_max"),
      integer("uavs.buffer_bits", SKYWEAVE_FIELD(scenario.uavs.buffer_bits), "40e6", "bit",
              positive, "buffer size D_max"),
      number("uavs.battery_j", SKYWEAVE_FIELD(scenario.uavs.battery_j), "300000", "J", positive,
             "battery energy E_0"),
      number("uavs.tx_power_dbm", SKYWEAVE_FIELD(scenario.uavs.tx_power_dbm), "23", "dBm", any,
             "total UAV transmit power, split over the sub-channels in use"),
      {"gus.count", "integer", "10", "", gu_count_range.describe(),
       "number of GUs M (absent or equal to the length of gus.positions)",
       [gu_count_range](const ConfigValue& v, ConfigDraft& d) {
         d.gu_count = static_cast<int>(read_integer(v, gu_count_range));
       },
       [](const Config& c) { return text_node(std::to_string(c.scenario.gus.size())); }},
      {"gus.layout", "string", "random", "", "random",
       "GU placement: uniform in the area from the seed (absent when gus.positions is given)",
       [](const ConfigValue& v, ConfigDraft&) {
         if (read_string(v, "random") != "random")
           config_fail(v.origin, v.key, v.node.Scalar() + " is not an allowed value", "random");
       },
       [](const Config&) { return YAML::Node(YAML::NodeType::Undefined); }},
      {"gus.positions", "list of [x, y]", "", "m", "a list of [x, y] points inside the area",
       "explicit GU positions (instead of gus.layout)",
       [](const ConfigValue& v, ConfigDraft& d) {
         d.gu_positions = read_points(v, "a list of [x, y] points inside the area");
       },
       [](const Config& c) {
         std::vector<Vec2> points;
         for (const auto& gu : c.scenario.gus) points.push_back(gu.position);
         return points_node(points);
       }},
      {"gus.data_bits", "integer or list", "10e6", "bit", "an integer > 0, or a list of one per GU",
       "initial data W_m(0): one value for every GU or one per GU", read_gu_data_bits,
       write_gu_data_bits},
      number("gus.tx_power_dbm", SKYWEAVE_FIELD(scenario.radio.gu_tx_power_dbm), "23", "dBm", any,
             "GU transmit power q"),
      {"bs.position", "[x, y]", "[1000, 1000]", "m", "[x, y], inside the area or not",
       "ground position of the base station",
       [](const ConfigValue& v, ConfigDraft& d) {
         d.bs_position = {read_point(v, "[x, y], inside the area or not"), v.key, v.origin};
       },
       [](const Config& c) { return point_node(c.scenario.bs.position); }},
      number("bs.height", SKYWEAVE_FIELD(scenario.bs.height_m), "25", "m", non_negative,
             "antenna height H_b"),
      integer("radio.subchannels", SKYWEAVE_FIELD(scenario.radio.subchannels), "3", "",
              Range::closed(1, 32), "number of sub-channels K"),
      number("radio.bandwidth_hz", SKYWEAVE_FIELD(scenario.radio.bandwidth_hz), "1e6", "Hz",
             positive, "bandwidth B of one sub-channel"),
      number("radio.path_loss_exponent", SKYWEAVE_FIELD(scenario.radio.path_loss_exponent), "2", "",
             positive, "path-loss exponent alpha"),
      number("radio.carrier_hz", SKYWEAVE_FIELD(scenario.radio.carrier_hz), "2e9", "Hz", positive,
             "carrier frequency f_c (sets beta0)"),
      number("radio.noise_dbm", SKYWEAVE_FIELD(scenario.radio.noise_dbm), "-90", "dBm", any,
             "noise power per sub-channel"),
      number("radio.near_field_m", SKYWEAVE_FIELD(scenario.radio.near_field_m), "1", "m", positive,
             "distances below it count as it in the path gain (co-located UAVs)"),
      number("coverage.radius_m", SKYWEAVE_FIELD(scenario.coverage.radius_m), "250", "m",
             non_negative, "horizontal reach of a UAV over GUs"),
      number("coverage.min_snr_db", SKYWEAVE_FIELD(scenario.coverage.min_snr_db), "0", "dB", any,
             "minimum G2U SNR of a covered GU"),
      number("slot.fly_s", SKYWEAVE_FIELD(scenario.slot.fly_s), "2.5", "s", non_negative,
             "flying time t_f"),
      number("slot.sense_s", SKYWEAVE_FIELD(scenario.slot.sense_s), "1.5", "s", positive,
             "sensing time t_s"),
      number("slot.offload_s", SKYWEAVE_FIELD(scenario.slot.offload_s), "1", "s", positive,
             "offloading time t_o"),
      number("energy.blade_profile_w", SKYWEAVE_FIELD(scenario.propulsion.blade_profile_w), "79.86",
             "W", positive, "blade profile power P0"),
      number("energy.induced_w", SKYWEAVE_FIELD(scenario.propulsion.induced_w), "88.63", "W",
             positive, "induced power Pi"),
      number("energy.tip_speed_mps", SKYWEAVE_FIELD(scenario.propulsion.tip_speed_mps), "120",
             "m/s", positive, "rotor tip speed U_tip"),
      number("energy.hover_induced_velocity_mps",
             SKYWEAVE_FIELD(scenario.propulsion.hover_induced_velocity_mps), "4.03", "m/s",
             positive, "mean induced velocity in hover v0"),
      number("energy.fuselage_drag_ratio", SKYWEAVE_FIELD(scenario.propulsion.fuselage_drag_ratio),
             "0.6", "", positive, "fuselage drag ratio d0"),
      number("energy.air_density_kgpm3", SKYWEAVE_FIELD(scenario.propulsion.air_density_kgpm3),
             "1.225", "kg/m^3", positive, "air density rho"),
      number("energy.rotor_solidity", SKYWEAVE_FIELD(scenario.propulsion.rotor_solidity), "0.05",
             "", positive, "rotor solidity s"),
      number("energy.rotor_disc_area_m2", SKYWEAVE_FIELD(scenario.propulsion.rotor_disc_area_m2),
             "0.503", "m^2", positive, "rotor disc area A"),
      number("safety.d_min_m", SKYWEAVE_FIELD(scenario.safety.d_min_m), "20", "m", non_negative,
             "safety distance d_min between UAVs"),
      number("safety.penalty", SKYWEAVE_FIELD(scenario.safety.penalty), "1", "per pair",
             non_negative, "penalty mu per violating pair"),
      number("reward.g1", SKYWEAVE_FIELD(scenario.reward.g1), "0.1", "", any,
             "weight of the energy term R_e"),
      number("reward.g2", SKYWEAVE_FIELD(scenario.reward.g2), "1", "", any,
             "weight of the delivered-data term R_d"),
      number("reward.g3", SKYWEAVE_FIELD(scenario.reward.g3), "1", "", any,
             "weight of the sensed-data term R_s"),
      choice(
          "reward.transmission", SKYWEAVE_FIELD(scenario.reward.transmission), "hop",
          std::vector<std::pair<std::string, RewardWeights::Transmission>>{
              {"hop", RewardWeights::Transmission::kHop}, {"bs", RewardWeights::Transmission::kBs}},
          "what R_d counts: hop = bits sent to the BS or the next-hop UAV (the paper), bs = "
          "bits sent to the BS only"),
      integer("episode.slots", SKYWEAVE_FIELD(scenario.episode_slots), "200", "slots",
              Range::closed(1, 1e6), "episode length T"),
      choice("formation.strategy", SKYWEAVE_FIELD(scenario.formation.strategy), "eda_nf",
             names(formation_strategy_names()),
             "network formation strategy; learned = the hops of Joint-MADDPG's actions"),
      number("formation.b_o", SKYWEAVE_FIELD(scenario.formation.b_o), "5", "s", non_negative,
             "load-balance threshold b_o of eq. (12)"),
      number("formation.d_k", SKYWEAVE_FIELD(scenario.formation.d_k), "500", "m", positive,
             "U2U range d_k"),
      number("formation.r_min", SKYWEAVE_FIELD(scenario.formation.r_min), "1e6", "bit/s",
             non_negative, "minimum U2U rate r_min"),
      number("formation.lambda", SKYWEAVE_FIELD(scenario.formation.lambda), "1", "", non_negative,
             "weight of the buffer in the cost of eq. (13)"),
      integer("formation.buffer_threshold_bits",
              SKYWEAVE_FIELD(scenario.formation.buffer_threshold_bits), "20e6", "bit", non_negative,
              "buffer threshold D_thr of `buffer`"),
      number("formation.dynamic_margin", SKYWEAVE_FIELD(scenario.formation.dynamic_margin), "0.1",
             "", non_negative, "cost margin of `dynamic_nf`"),
      choice("formation.hold", SKYWEAVE_FIELD(scenario.formation.hold), "links",
             std::vector<std::pair<std::string, FormationParams::Hold>>{
                 {"links", FormationParams::Hold::kLinks}, {"hops", FormationParams::Hold::kHops}},
             "what eda_nf keeps between re-formings: links = hops and sub-channels, hops = the "
             "sub-channels reassigned every slot"),
      choice(
          "formation.relay", SKYWEAVE_FIELD(scenario.formation.relay), "any",
          std::vector<std::pair<std::string, FormationParams::Relay>>{
              {"any", FormationParams::Relay::kAny}, {"closer", FormationParams::Relay::kCloser}},
          "whom eda_nf and dynamic_nf may relay through: any UAV, or only one nearer the BS "
          "than the sender"),
      {"policy.waypoints", "list of lists of [x, y]", "[]", "m",
       "a list of at most uavs.count lists of [x, y] points inside the area",
       "scripted route of each UAV (UAV i follows list i-1; a UAV without a list hovers)",
       read_waypoints, write_waypoints},
      choice("clock.mode", SKYWEAVE_FIELD(clock.mode), "lockstep",
             std::vector<std::pair<std::string, ClockMode>>{{"lockstep", ClockMode::kLockstep},
                                                            {"realtime", ClockMode::kRealtime}},
             "lockstep: a slot ends when every role reported; realtime: on a timer"),
      number("clock.slot_ms", SKYWEAVE_FIELD(clock.slot_ms), "100", "ms", positive,
             "slot length in realtime mode"),
      number("clock.stall_s", SKYWEAVE_FIELD(clock.stall_s), "30", "s", positive,
             "lockstep watchdog: a slot longer than this is a stall"),
      number("clock.lost_ms", SKYWEAVE_FIELD(clock.lost_ms), "1000", "ms", positive,
             "realtime: a UAV that missed ceil(lost_ms / slot_ms) slots in a row is lost"),
      number("latency.u2b_ms", SKYWEAVE_FIELD(latency.u2b_ms), "0", "ms", non_negative,
             "added UAV-to-BS message delay"),
      number("latency.u2u_ms", SKYWEAVE_FIELD(latency.u2u_ms), "0", "ms", non_negative,
             "added UAV-to-UAV message delay"),
      number("latency.jitter_ms", SKYWEAVE_FIELD(latency.jitter_ms), "0", "ms", non_negative,
             "uniform jitter on the added delays"),
      integer("dds.domain", SKYWEAVE_FIELD(dds.domain), "0", "", Range::closed(0, 232),
              "DDS domain id; 0 = skyweave swarm picks one per run"),
      choice("dds.transport", SKYWEAVE_FIELD(dds.transport), "default",
             names({"default", "shm", "udp"}),
             "Fast DDS transport; default: the XML profile's (else shared memory + UDP)"),
      number("dds.heartbeat_ms", SKYWEAVE_FIELD(dds.heartbeat_ms), "0", "ms",
             Range{.lo = 0.0, .hi = 10000.0},
             "writers' heartbeat period: how soon a reader learns of a lost sample and asks for "
             "it again; 0 = auto (100 ms up to 16 UAVs, 100 x N / 16 above)"),
      number("dds.nack_delay_ms", SKYWEAVE_FIELD(dds.nack_delay_ms), "0", "ms",
             Range{.lo = 0.0, .hi = 10000.0},
             "how long a writer waits before it resends what a "
             "reader asked for again"),
      number("dds.nack_suppression_ms", SKYWEAVE_FIELD(dds.nack_suppression_ms), "0", "ms",
             Range{.lo = 0.0, .hi = 10000.0},
             "how long a writer ignores a reader's request for a sample it has just sent; 0 = "
             "auto (a quarter of the heartbeat period)"),
      integer("dds.shm_segment_kb", SKYWEAVE_FIELD(dds.shm_segment_kb), "0", "KiB",
              Range::closed(0, 4194303),
              "each participant's shared-memory segment; 0 = auto (Fast DDS's 512 KiB, the BS of "
              "a training run room for two policy broadcasts)"),
      integer("dds.udp_receive_buffer_kb", SKYWEAVE_FIELD(dds.udp_receive_buffer_kb), "0", "KiB",
              Range::closed(0, 1048576),
              "each UDP socket's receive buffer; 0 = auto (the kernel's net.core.rmem_max): what "
              "arrives at a full one is dropped and waits for a heartbeat"),
      choice("dds.discovery", SKYWEAVE_FIELD(dds.discovery), "auto",
             names({"auto", "simple", "hubs"}),
             "simple: multicast (or the XML profile's), any hosts; hubs: one host, each process "
             "finds only its peers; auto: hubs in skyweave swarm unless shm, a discovery server "
             "or a profile's own discovery, else simple"),
      choice("dds.endpoint_discovery", SKYWEAVE_FIELD(dds.endpoint_discovery), "auto",
             names({"auto", "simple", "static"}),
             "simple: participants announce their readers and writers to each other; static: "
             "each derives its peers' from the run's topology (hubs only: starts hundreds of "
             "processes in seconds; no recorder, extra readers or DDS Security); auto: static "
             "in skyweave swarm with hub discovery and none of those, else simple"),
      {"dds.discovery_server", "string", "\"\"", "", "HOST:PORT with PORT in [1, 65535], or empty",
       "Fast DDS discovery server; empty = simple discovery", read_discovery_server,
       [](const Config& c) { return text_node(c.dds.discovery_server); }},
      integer("dds.extra_readers", SKYWEAVE_FIELD(dds.extra_readers), "0", "participants",
              Range::closed(0, 64),
              "participants besides the run's processes (recorders, other DDS programs) whose "
              "readers every writer of the run waits for before the first slot"),
      {"dds.security.dir", "string", "\"\"", "", "a folder made by scripts/make-certs.sh, or empty",
       "DDS Security: PKI-DH authentication, access control and AES-GCM-GMAC encryption with "
       "the certificates and permissions in this folder; empty = off",
       read_security_dir, [](const Config& c) { return text_node(c.dds.security_dir); }},
  };
  for (SchemaEntry& entry : learn_schema()) schema.push_back(std::move(entry));
  return schema;
}

}  // namespace

const std::vector<SchemaEntry>& config_schema() {
  static const std::vector<SchemaEntry> schema = build_schema();
  return schema;
}

const std::vector<std::string>& config_reserved_sections() {
  static const std::vector<std::string> sections;
  return sections;
}

const SchemaEntry* find_schema_entry(const std::string& key) {
  for (const auto& entry : config_schema()) {
    if (entry.key == key) return &entry;
  }
  return nullptr;
}

}  // namespace skyweave
