# Fig. 8 under the other reading of the transmission reward: R_d counts only the bits a UAV sends
# straight to the BS (reward.transmission: bs) instead of the paper's bits sent to the BS or the
# next-hop UAV, which pays a relay ping-pong between co-located UAVs every slot
# (docs/results.md, "When network formation pays"). Otherwise fig8_strategies.yaml.
description: "Fig. 8 with R_d counting bits sent to the BS only: reward curves and max buffer"
config: ../configs/paper.yaml
set: [reward.transmission=bs]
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
