# Figs. 6 and 7 of the paper: EDA-NF's network formation along BO-MADDPG's trajectories (which
# UAVs relay, and the buffers), and the costs c_i(t) and load-balance coefficients b_i(t) that
# drive it, from the last evaluation episode of trained policies.
description: "Figs. 6-7 EDA-NF formation, buffers, costs and load balance along BO-MADDPG trajectories"
config: ../configs/paper.yaml
episodes: 100
eval_every: 20
eval_episodes: 1
seeds: 5
figures: [fig6_formation, fig7_costs]
quick:
  episodes: 2
  eval_every: 1
  seeds: 2
  set: [episode.slots=30]
runs:
  - name: bo_maddpg
    algo: bo_maddpg
