# When network formation pays, and why (docs/results.md, "When network formation pays"): every
# formation strategy on fixed trajectories (the nearest_gu tour from random starts, so that the
# formation alone differs between strategies), crossed with the regimes the relay bound points to:
# the BS's distance from the service area (on its corner, 2.1 km and 7.1 km beyond it), the GUs'
# workload (5, 20 and 80 Mbit per GU), N against K (3 and 6 UAVs on K = 3 sub-channels), and
# what EDA-NF keeps between re-formings (formation.hold: links or hops; the other strategies
# re-form every slot and ignore it), and whom EDA-NF and dynamic-NF may relay through
# (formation.relay: any, or only a UAV nearer the BS; buffer always requires that).
# Episodes of 400 slots so that most regimes complete; one episode per run (nothing learns).
description: "When formation pays: strategies x BS distance x workload x N, on fixed nearest-GU tours"
config: ../configs/paper.yaml
set: [uavs.start=random, episode.slots=400]
episodes: 1
seeds: 5
figures: [regime_map]
grid:
  bs.position: [[1000, 1000], [2500, 2500], [6000, 6000]]
  gus.data_bits: [5e6, 20e6, 80e6]
  uavs.count: [3, 6]
  formation.hold: [links, hops]
  formation.relay: [any, closer]
  formation.strategy: [eda_nf, non_coop, buffer, dynamic_nf]
quick:
  seeds: 2
  set: [episode.slots=30]
  grid:
    bs.position: [[1000, 1000], [6000, 6000]]
    gus.data_bits: [20e6]
    uavs.count: [3]
    formation.hold: [links]
    formation.relay: [any, closer]
    formation.strategy: [eda_nf, non_coop, buffer, dynamic_nf]
runs:
  - name: tour
    policy: nearest_gu
