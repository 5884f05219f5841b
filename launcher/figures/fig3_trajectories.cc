// Fig. 3 of the paper: the UAVs' trajectories of BO only, Layered-MADDPG and BO-MADDPG from
// random starts (case I) and BO-MADDPG from one start (case II), each from the run's last
// evaluation episode (a noise-free episode of the trained policies). The trajectories are those of
// each variant's first finished seed; the per-seed table gives the data sensed and delivered in
// that episode for every seed, so the picture can be read against the spread.
#include "launcher/figures/figures.h"
#include "launcher/figures/run_data.h"

namespace skyweave {

FigureOutput fig3_trajectories(const FigureInput& in) {
  FigureOutput out;
  TableWriter paths({"variant", "seed", "uav", "slot", "x", "y", "next_hop", "sensed_bits"});
  TableWriter scene({"variant", "kind", "id", "x", "y"});
  TableWriter metrics({"variant", "seed", "episode", "sensed_bits", "delivered_bits"});
  for (const std::string& v : in.variants) {
    const auto runs = in.of(v);
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const EpisodeTrace trace = final_episode(runs[k].dir);
      double sensed = 0, delivered = 0;
      for (double s : trace.sensed_per_slot()) sensed += s;
      for (double d : trace.delivered_per_slot()) delivered += d;
      metrics.add({v, cell(static_cast<long long>(runs[k].seed)), trace.source, cell(sensed),
                   cell(delivered)});
      if (k != 0) continue;
      for (const UavSlot& s : trace.rows) {
        paths.add({v, cell(static_cast<long long>(runs[k].seed)), cell(s.uav), cell(s.slot),
                   cell(s.x), cell(s.y), cell(s.next_hop), cell(s.sensed_bits)});
      }
      const Config config = run_config(runs[k].dir);
      const Scenario& sc = config.scenario;
      scene.add({v, "bs", "0", cell(sc.bs.position.x), cell(sc.bs.position.y)});
      for (std::size_t g = 0; g < sc.gus.size(); ++g) {
        scene.add({v, "gu", cell(static_cast<long long>(g + 1)), cell(sc.gus[g].position.x),
                   cell(sc.gus[g].position.y)});
      }
      for (int i = 0; i < sc.uavs.count; ++i) {
        scene.add({v, "start", cell(i + 1), cell(sc.uavs.start[i].x), cell(sc.uavs.start[i].y)});
      }
      scene.add({v, "area", "min", cell(sc.area.x_min_m), cell(sc.area.y_min_m)});
      scene.add({v, "area", "max", cell(sc.area.x_max_m), cell(sc.area.y_max_m)});
    }
  }
  paths.write(in.tables / "fig3_paths.csv");
  scene.write(in.tables / "fig3_scene.csv");
  metrics.write(in.tables / "fig3_metrics.csv");
  out.tables = {"fig3_paths.csv", "fig3_scene.csv", "fig3_metrics.csv"};
  return out;
}

}  // namespace skyweave
