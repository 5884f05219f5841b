# Fig. 5 of the paper: convergence of BO-MADDPG against Layered-MADDPG and Joint-MADDPG on the
# paper's scenario, a noise-free evaluation after every 5 training episodes. 100 training
# episodes per run (the paper trains longer): `skyweave experiment list` gives the wall time.
description: "Fig. 5 convergence: BO-MADDPG vs Layered-MADDPG vs Joint-MADDPG, eval every 5 episodes"
config: ../configs/paper.yaml
episodes: 100
eval_every: 5
eval_episodes: 1
seeds: 5
figures: [fig5_convergence]
quick:
  episodes: 4
  eval_every: 2
  seeds: 2
  set: [episode.slots=40]
runs:
  - name: bo_maddpg
    algo: bo_maddpg
  - name: layered
    algo: layered
  - name: joint
    algo: joint
