#include "uav_agent/scripted_policy.h"

#include "common/model/fly.h"

namespace skyweave {
namespace {

class Hover final : public ScriptedPolicy {
 public:
  Action act(Vec2) override { return {}; }
};

class RandomActions final : public ScriptedPolicy {
 public:
  // Stream 100 + id: independent of the scenario's layout streams and of the other UAVs.
  RandomActions(std::uint64_t seed, int uav) : rng_(Rng::stream(seed, 100 + uav)) {}
  Action act(Vec2) override {
    const double ax = rng_.uniform(-1.0, 1.0);
    const double ay = rng_.uniform(-1.0, 1.0);
    return {ax, ay};
  }

 private:
  Rng rng_;
};

class Waypoints final : public ScriptedPolicy {
 public:
  Waypoints(const Scenario& s, std::vector<Vec2> points) : s_(s), points_(std::move(points)) {}
  void reset() override { next_ = 0; }
  Action act(Vec2 position) override {
    // A point counts as reached once the UAV stands on it; then head for the next one.
    while (next_ < points_.size() && points_[next_] == position) ++next_;
    if (next_ == points_.size()) return {};
    return action_towards(s_, position, points_[next_]);
  }

 private:
  const Scenario& s_;
  std::vector<Vec2> points_;
  std::size_t next_ = 0;
};

}  // namespace

const std::vector<std::string>& scripted_policy_names() {
  static const std::vector<std::string> names{"hover", "random", "waypoints"};
  return names;
}

std::unique_ptr<ScriptedPolicy> make_scripted_policy(const std::string& name, const Scenario& s,
                                                     int uav, std::vector<Vec2> waypoints) {
  if (name == "hover") return std::make_unique<Hover>();
  if (name == "random") return std::make_unique<RandomActions>(s.seed, uav);
  if (name == "waypoints") return std::make_unique<Waypoints>(s, std::move(waypoints));
  return nullptr;
}

}  // namespace skyweave
