# Figs. 3 and 4 of the paper: the trajectories and the data sensed per slot of BO only,
# Layered-MADDPG and BO-MADDPG, from random starts (case I: variants bo, layered, bo_maddpg) and
# from one start (case II: the *_same variants; the paper draws BO-MADDPG's, Fig. 4b compares all
# three). Each run trains, then its last evaluation episode (noise-free, trained policies) is the
# one drawn. BO only does not learn: its episodes are all alike.
description: "Figs. 3-4 trajectories and sensed data: BO vs Layered vs BO-MADDPG, random and same start"
config: ../configs/paper.yaml
episodes: 100
eval_every: 20
eval_episodes: 1
seeds: 5
figures: [fig3_trajectories, fig4_sensed]
quick:
  episodes: 2
  eval_every: 1
  seeds: 2
  set: [episode.slots=30]
runs:
  - name: bo
    algo: bo
    set: [uavs.start=random]
  - name: layered
    algo: layered
    set: [uavs.start=random]
  - name: bo_maddpg
    algo: bo_maddpg
    set: [uavs.start=random]
  - name: bo_same
    algo: bo
  - name: layered_same
    algo: layered
  - name: bo_maddpg_same
    algo: bo_maddpg
