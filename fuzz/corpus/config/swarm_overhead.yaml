# What the distribution moves and what a UAV computes (docs/results.md, "Latency and overhead"):
# realtime swarms (100 ms slots) of N = 3, 8 and 16 UAVs, BO-MADDPG (centralized training:
# experience up, policies down, proposals between the UAVs) against BO alone (nothing learns, no
# proposals); bytes and messages per slot by topic, and the wall time of a UAV's decision. Two
# training episodes and one evaluation: enough slots for the policy syncs to reach their steady
# rate. One run at a time, so that the decision times are not another run's. The quick version
# steps in lockstep, where every UAV acts in every slot whatever the machine's load.
description: "Bytes and messages per slot by topic and a UAV's decision cost in realtime swarms of 3, 8 and 16 UAVs"
config: ../configs/paper.yaml
set: [clock.mode=realtime, clock.slot_ms=100]
episodes: 2
eval_every: 2
seeds: 2
jobs: 1
figures: [swarm_overhead]
grid:
  uavs.count: [3, 8, 16]
quick:
  episodes: 1
  eval_every: 1
  set: [episode.slots=10, clock.mode=lockstep]
  grid:
    uavs.count: [2]
runs:
  - {name: bo_maddpg, command: swarm, algo: bo_maddpg}
  - {name: bo, command: swarm, algo: bo}
