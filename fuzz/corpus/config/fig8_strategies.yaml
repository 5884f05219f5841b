# Fig. 8 of the paper: BO-MADDPG's learning with each formation strategy (EDA-NF, non-coop,
# buffer-based, dynamic-NF): the evaluation reward and the UAVs' largest buffer. The variants are
# named after formation.strategy (the figure's claims look them up by those names).
description: "Fig. 8 learning with each formation strategy: reward curves and max buffer"
config: ../configs/paper.yaml
episodes: 100
eval_every: 5
eval_episodes: 1
seeds: 5
figures: [fig8_strategies]
quick:
  episodes: 2
  eval_every: 1
  seeds: 2
  set: [episode.slots=30]
runs:
  - name: eda_nf
    algo: bo_maddpg
    set: [formation.strategy=eda_nf]
  - name: non_coop
    algo: bo_maddpg
    set: [formation.strategy=non_coop]
  - name: buffer
    algo: bo_maddpg
    set: [formation.strategy=buffer]
  - name: dynamic_nf
    algo: bo_maddpg
    set: [formation.strategy=dynamic_nf]
