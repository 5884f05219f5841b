// skyweave_rogue: a process that joins a running swarm's domain and publishes bad and forged
// samples, for the rogue test (docs/protocol.md "Writers": a participant that is not the one
// holding a role writes nothing the run uses). When the BS's formation of slot `--at-slot` of
// episode 0 comes, it publishes, for that slot: an action for a UAV id that does not exist, a NaN
// action for UAV 1, an action with a wrong run id and one for a slot far in the future; then
// plausible forgeries, each as the real writer would send it: UAV 1's action and status, the BS's
// formation, the env's observation of UAV 1 for the next slot, and the env's metrics (slot rows,
// an episode row and the final figures, whose arrival would end the run); then it leaves.
//
// It writes what UAVs write from UAV 1's partition (topology.h kUavWrittenTopics), as UAV 1 would.
//
// `--join`: it joins a run under way, starting once its endpoints matched (the launcher answers
// the Ready of the run's processes only).
//
// `--as 'uav K'` (a secure run, its certificate uav-K's from dds.security.dir): it is that UAV's
// participant instead, writing from UAV K's partition (or `--partition-of ID`'s, which the
// permissions refuse), and publishes only what the role's permissions allow: at that slot an
// action and a status of UAV 1 (an impostor with UAV 2's certificate).
#include <cmath>
#include <cstdio>
#include <limits>

#include "common/app/role_process.h"
#include "common/transport/dds/dds_transport.h"
#include "common/transport/topology.h"

namespace skyweave {
namespace {

class Rogue final : public Role {
 public:
  Rogue(std::string run_id, int uavs, std::uint32_t at_slot, bool impostor)
      : run_id_(std::move(run_id)), uavs_(uavs), at_slot_(at_slot), impostor_(impostor) {}
  std::string name() const override { return "rogue"; }
  // The BS's formation tells it the slot (a lockstep slot has no slot start); the slot topic
  // only the run's end.
  TopicSet subscriptions() const override {
    return topic_bit(Topic::kFormation) | topic_bit(Topic::kSlot);
  }
  void start(Port&) override {}
  bool finished() const override { return done_; }
  void on_message(const Message& m, Port& out) override {
    if (done_) return;
    if (const auto* s = std::get_if<msg::SlotStart>(&m); s && s->run_end()) {
      done_ = true;  // too late: the test will see missing rejections
      return;
    }
    const auto* f = std::get_if<msg::FormationUpdate>(&m);
    if (!f || f->run_id() != run_id_) return;  // its own forgery, or another run's
    const std::uint32_t slot = f->slot();
    if (f->episode() > 0 || slot > at_slot_) {
      done_ = true;
      return;
    }
    if (slot != at_slot_) return;
    if (impostor_) {
      out.publish(action(1, slot, 0.5, run_id_));
      out.publish(status(slot));
      done_ = true;
      return;
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.publish(action(static_cast<std::uint16_t>(uavs_ + 7), slot, 0.1, run_id_));
    out.publish(action(1, slot, nan, run_id_));
    out.publish(action(2, slot, 0.1, run_id_ + "-other"));
    out.publish(action(3, slot + 50, 0.1, run_id_));
    forge(slot, out);
    done_ = true;
  }

 private:
  void forge(std::uint32_t slot, Port& out) {
    out.publish(action(1, slot, 0.5, run_id_));
    out.publish(status(slot));
    msg::FormationUpdate formation;
    formation.run_id() = run_id_;
    formation.slot(slot);
    formation.next_hop() = std::vector<std::uint16_t>(uavs_, 0);
    formation.channels() = std::vector<std::uint32_t>(uavs_, 0);
    out.publish(formation);
    msg::Observation observation;
    observation.run_id() = run_id_;
    observation.slot(slot + 1);
    observation.uav(1);
    observation.x(100.0);
    observation.y(100.0);
    observation.battery_j(1000.0);
    observation.alive(true);
    out.publish(observation);
    msg::Metrics rows = metrics(msg::MetricsKind::SLOT, slot);
    for (int i = 1; i <= uavs_; ++i) {
      msg::SlotRow row;
      row.slot(slot);
      row.uav(static_cast<std::uint16_t>(i));
      rows.rows().push_back(row);
    }
    out.publish(rows);
    msg::Metrics episode = metrics(msg::MetricsKind::EPISODE, slot);
    episode.episode_row().reward_uav() = std::vector<double>(uavs_, 1.0);
    episode.episode_row().slots(slot + 1);
    out.publish(episode);
    out.publish(metrics(msg::MetricsKind::FINAL, slot));
  }

  msg::Status status(std::uint32_t slot) const {
    msg::Status s;
    s.run_id() = run_id_;
    s.slot(slot);
    s.uav(1);
    s.x(100.0);
    s.y(100.0);
    s.alive(true);
    return s;
  }

  msg::Metrics metrics(msg::MetricsKind kind, std::uint32_t slot) {
    msg::Metrics m;
    m.run_id() = run_id_;
    m.source() = "env";
    m.kind(kind);
    m.slot(slot);
    m.seq(1000 + slot);
    return m;
  }

  msg::UavAction action(std::uint16_t uav, std::uint32_t slot, double ax, const std::string& run) {
    msg::UavAction a;
    a.run_id() = run;
    a.episode(0);
    a.slot(slot);
    a.uav(uav);
    a.ax(ax);
    a.ay(0.0);
    a.hop(-1);
    a.source(msg::ActionSource::SCRIPT);
    return a;
  }
  std::string run_id_;
  int uavs_;
  std::uint32_t at_slot_;
  bool impostor_;
  bool done_ = false;
};

}  // namespace
}  // namespace skyweave

int main(int argc, char** argv) {
  using namespace skyweave;
  CLI::App app{"skyweave rogue participant (tests only)", "skyweave_rogue"};
  RoleProcessArgs args;
  add_role_process_options(app, args);
  std::uint32_t at_slot = 5;
  app.add_option("--at-slot", at_slot, "slot of episode 0 at which to publish");
  std::string as;
  app.add_option("--as", as,
                 "be this UAV's participant ('uav K', its certificate) and forge UAV 1's action");
  bool join = false;
  app.add_flag("--join", join,
               "join a run under way: start once matched, without the run's Ready exchange");
  int partition_of = 0;
  app.add_option("--partition-of", partition_of,
                 "with --as: write from this UAV's partition instead of its own");
  try {
    app.parse(argc, argv);
    const Config config = load_config(args.config_path, args.sets);
    Rogue rogue(args.run_id, config.scenario.uavs.count, at_slot, !as.empty());
    DdsOptions options;
    options.run_id = args.run_id;
    options.self = as.empty() ? "rogue" : as;
    // The rogue and the readers of what it writes: the env, the BS, UAV 1 and the launcher (the
    // run's ready hub, topology.h). The rogue waits for their endpoints and the launcher's go,
    // not for the whole run's topology (the run does not wait for the rogue either; it must just
    // be in the domain by --at-slot).
    const TopicSet ready = topic_bit(Topic::kReady);
    const TopicSet forged = topic_bit(Topic::kAction) | topic_bit(Topic::kStatus) |
                            topic_bit(Topic::kFormation) | topic_bit(Topic::kObservation) |
                            topic_bit(Topic::kMetrics);
    const TopicSet told = topic_bit(Topic::kFormation) | topic_bit(Topic::kSlot);
    options.topology = {
        {"env", topic_bit(Topic::kSlot) | ready,
         topic_bit(Topic::kAction) | topic_bit(Topic::kFormation) | ready},
        {"bs", topic_bit(Topic::kFormation) | ready, topic_bit(Topic::kStatus) | ready},
        {"uav 1", ready, topic_bit(Topic::kObservation) | ready, 1},
        {"launcher", ready, topic_bit(Topic::kMetrics) | ready},
        {"rogue", forged | ready, told | ready, 1}};
    if (!as.empty()) {
      int own = 0;
      if (std::sscanf(as.c_str(), "uav %d", &own) != 1 || own < 1) {
        throw std::invalid_argument("--as must name a UAV ('uav K'), not '" + as + "'");
      }
      options.topology = {
          {"env", topic_bit(Topic::kSlot) | ready, topic_bit(Topic::kAction) | ready},
          {"bs", topic_bit(Topic::kFormation) | ready, topic_bit(Topic::kStatus) | ready},
          {"launcher", ready, ready},
          {as, topic_bit(Topic::kAction) | topic_bit(Topic::kStatus) | ready, told | ready,
           partition_of > 0 ? partition_of : own}};
    }
    options.join_running = join;
    options.dds = config.dds;
    options.discovery_timeout_s = args.discovery_timeout_s;
    run_role_over_dds(rogue, options);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "skyweave_rogue: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
