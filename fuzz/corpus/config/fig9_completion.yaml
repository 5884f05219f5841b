# Fig. 9 of the paper: the data remaining in the system along the last evaluation episode per
# formation strategy (at 10 Mbit per GU, Table I), and the workload completion slot as the GUs'
# workload grows (2.5 to 20 Mbit per GU), BO-MADDPG trained with each strategy. The figure reads
# each run's strategy and workload from its config.yaml.
description: "Fig. 9 remaining data and completion slot against the GUs' workload, per strategy"
config: ../configs/paper.yaml
episodes: 60
eval_every: 20
eval_episodes: 1
seeds: 5
figures: [fig9_completion]
quick:
  episodes: 2
  eval_every: 1
  seeds: 2
  set: [episode.slots=30]
runs:
  - name: eda_nf-w2.5
    algo: bo_maddpg
    set: [formation.strategy=eda_nf, gus.data_bits=2.5e6]
  - name: eda_nf-w5
    algo: bo_maddpg
    set: [formation.strategy=eda_nf, gus.data_bits=5e6]
  - name: eda_nf-w10
    algo: bo_maddpg
    set: [formation.strategy=eda_nf, gus.data_bits=10e6]
  - name: eda_nf-w20
    algo: bo_maddpg
    set: [formation.strategy=eda_nf, gus.data_bits=20e6]
  - name: non_coop-w2.5
    algo: bo_maddpg
    set: [formation.strategy=non_coop, gus.data_bits=2.5e6]
  - name: non_coop-w5
    algo: bo_maddpg
    set: [formation.strategy=non_coop, gus.data_bits=5e6]
  - name: non_coop-w10
    algo: bo_maddpg
    set: [formation.strategy=non_coop, gus.data_bits=10e6]
  - name: non_coop-w20
    algo: bo_maddpg
    set: [formation.strategy=non_coop, gus.data_bits=20e6]
  - name: buffer-w2.5
    algo: bo_maddpg
    set: [formation.strategy=buffer, gus.data_bits=2.5e6]
  - name: buffer-w5
    algo: bo_maddpg
    set: [formation.strategy=buffer, gus.data_bits=5e6]
  - name: buffer-w10
    algo: bo_maddpg
    set: [formation.strategy=buffer, gus.data_bits=10e6]
  - name: buffer-w20
    algo: bo_maddpg
    set: [formation.strategy=buffer, gus.data_bits=20e6]
  - name: dynamic_nf-w2.5
    algo: bo_maddpg
    set: [formation.strategy=dynamic_nf, gus.data_bits=2.5e6]
  - name: dynamic_nf-w5
    algo: bo_maddpg
    set: [formation.strategy=dynamic_nf, gus.data_bits=5e6]
  - name: dynamic_nf-w10
    algo: bo_maddpg
    set: [formation.strategy=dynamic_nf, gus.data_bits=10e6]
  - name: dynamic_nf-w20
    algo: bo_maddpg
    set: [formation.strategy=dynamic_nf, gus.data_bits=20e6]
