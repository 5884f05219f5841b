# The paper's scenario (docs/model.md): every key at its default, so loading this file equals
# loading `{}`. Key reference: `skyweave config keys`. SI units unless a key's name says otherwise.

# Scenario seed: draws the random GU layout and random UAV starts.
seed: 1

# Service area, m (2 x 2 km; normalized coordinates are x/1000, y/1000).
area:
  x_min_m: -1000
  x_max_m: 1000
  y_min_m: -1000
  y_max_m: 1000

# UAVs: count N; start = same (all at the BS's ground position) | random | list of [x, y] in m;
# altitude H in m, v_max in m/s, buffer D_max in bit, battery E_0 in J, transmit power in dBm.
uavs:
  count: 3
  start: same
  altitude_m: 100
  v_max_mps: 20
  buffer_bits: 40e6
  battery_j: 300000
  tx_power_dbm: 23

# Ground users: count M placed uniformly at random in the area from the seed (or give
# `positions: [[x, y], ...]` in m instead of layout); initial data W_m(0) in bit; power in dBm.
gus:
  count: 10
  layout: random
  data_bits: 10e6
  tx_power_dbm: 23

# Base station: ground position [x, y] in m (upper right corner), antenna height H_b in m.
bs:
  position: [1000, 1000]
  height: 25

# Radio: K sub-channels of bandwidth B in Hz, path-loss exponent alpha, carrier f_c in Hz,
# noise power per sub-channel in dBm; near_field_m: distances below it count as it in the path
# gain beta0 d^-alpha (beta0 is the gain at 1 m; co-located UAVs would get an infinite gain).
radio:
  subchannels: 3
  bandwidth_hz: 1e6
  path_loss_exponent: 2
  carrier_hz: 2e9
  noise_dbm: -90
  near_field_m: 1

# GU coverage of a UAV: horizontal radius in m and minimum G2U SNR in dB.
coverage:
  radius_m: 250
  min_snr_db: 0

# Slot phases in s: fly t_f, sense t_s, offload t_o (slot tau = 5 s).
slot:
  fly_s: 2.5
  sense_s: 1.5
  offload_s: 1.0

# Rotary-wing propulsion (Zeng, Xu, Zhang 2019): P0, Pi in W; U_tip, v0 in m/s; d0, s unitless;
# rho in kg/m^3; A in m^2.
energy:
  blade_profile_w: 79.86
  induced_w: 88.63
  tip_speed_mps: 120
  hover_induced_velocity_mps: 4.03
  fuselage_drag_ratio: 0.6
  air_density_kgpm3: 1.225
  rotor_solidity: 0.05
  rotor_disc_area_m2: 0.503

# Safety distance d_min in m and penalty mu per violating pair of UAVs.
safety:
  d_min_m: 20
  penalty: 1.0

# Reward weights of the energy, delivered and sensed terms (unitless); transmission: what the
# delivered term counts, hop (bits sent to the BS or the next-hop UAV, the paper) | bs.
reward:
  g1: 0.1
  g2: 1.0
  g3: 1.0
  transmission: hop

# Episode length T in slots.
episode:
  slots: 200

# Network formation (docs/model.md): strategy eda_nf | non_coop | buffer | dynamic_nf;
# b_o in s, d_k in m, r_min in bit/s, lambda unitless, buffer threshold in bit, margin unitless;
# hold: what eda_nf keeps between re-formings, links (hops and sub-channels) | hops; relay: whom
# eda_nf and dynamic_nf may relay through, any | closer (nearer the BS than the sender).
formation:
  strategy: eda_nf
  b_o: 5
  d_k: 500
  r_min: 1e6
  lambda: 1.0
  buffer_threshold_bits: 20e6
  dynamic_margin: 0.1
  hold: links
  relay: any

# Scripted routes: list i holds UAV i's [x, y] points in m; a UAV without a list hovers.
policy:
  waypoints: []

# Slot clock: lockstep | realtime; realtime slot length in ms; lockstep watchdog in s.
clock:
  mode: lockstep
  slot_ms: 100
  stall_s: 30

# Added message delays and jitter in ms.
latency:
  u2b_ms: 0
  u2u_ms: 0
  jitter_ms: 0

# DDS: domain id, transport default | shm | udp, discovery server HOST:PORT (empty: simple).
dds:
  domain: 0
  transport: default
  discovery_server: ""

# Learning (docs/model.md, docs/learning.md): the algorithm (also --algo) and MADDPG's hyperparameters.
learn:
  algo: none
  actor_lr: 1e-3
  critic_lr: 1e-4
  gamma: 0.95
  tau: 0.01
  batch: 256
  replay_capacity: 1e6
  actor_hidden: [64, 64]
  critic_hidden: [64, 64]
  noise_sigma: 0.1
  epsilon: 0.1
  sync_every: 10
  checkpoint_every: 10

# BO action estimator: window of samples, RBF length scale (normalized), noise (Mbit^2).
bo:
  window: 20
  length_scale: 1
  noise: 1e-2
