# What report latency does over real processes (docs/results.md, "Latency and overhead"): the
# UAVs' status and experience reports held back latency.u2b_ms by the DDS adapter, in realtime
# with 100 ms slots (so 1000 ms is ten slots), each case in a real `skyweave swarm` and in sim's
# virtual realtime clock (same seed, same config), so that the difference is what the processes
# add. BO-MADDPG trains 20 episodes (fewer than Fig. 5: a realtime run cannot go faster than its
# clock: 25 episodes of 200 slots, 8 min per run); EDA-NF flies the fixed nearest-GU tour from random starts at 20 Mbit per
# GU for one episode of up to 200 slots, with the BS on the area's corner and 2.1 km beyond it
# (where it relays more, docs/results.md's regime sweep). An entry ENTRY_sim is ENTRY in sim; entry
# names hold no '-' (the figure reads the entry from the variant name before its grid part).
# Realtime swarms wait on the clock, not the CPU: five at a time.
description: "Report latency in realtime: BO-MADDPG reward and EDA-NF completion against u2b latency, swarm and sim"
config: ../configs/paper.yaml
set: [clock.mode=realtime, clock.slot_ms=100]
episodes: 20
eval_every: 4
seeds: 3
jobs: 5
figures: [latency_study]
grid:
  latency.u2b_ms: [0, 50, 100, 300, 1000]
quick:
  episodes: 1
  seeds: 2
  eval_every: 1
  set: [episode.slots=10, clock.slot_ms=50]
  grid:
    latency.u2b_ms: [100]
runs:
  - {name: bo_maddpg, command: swarm, algo: bo_maddpg}
  - name: eda_nf
    command: swarm
    policy: nearest_gu
    episodes: 1
    set: [uavs.start=random, gus.data_bits=20e6, formation.strategy=eda_nf]
  - name: eda_nf_bs2500
    command: swarm
    policy: nearest_gu
    episodes: 1
    set: [uavs.start=random, gus.data_bits=20e6, formation.strategy=eda_nf, "bs.position=[2500, 2500]"]
  - {name: bo_maddpg_sim, algo: bo_maddpg}
  - name: eda_nf_sim
    policy: nearest_gu
    episodes: 1
    set: [uavs.start=random, gus.data_bits=20e6, formation.strategy=eda_nf]
  - name: eda_nf_bs2500_sim
    policy: nearest_gu
    episodes: 1
    set: [uavs.start=random, gus.data_bits=20e6, formation.strategy=eda_nf, "bs.position=[2500, 2500]"]
