// The scenario: everything that stays constant while a run steps its slots (docs/model.md).
// Loaded and validated by common/io/config; the model only reads it. Defaults here are the
// paper's table (docs/model.md); `configs/paper.yaml` lists the same values.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/model/geometry.h"

namespace skyweave {

struct Area {
  double x_min_m = -1000.0, x_max_m = 1000.0;
  double y_min_m = -1000.0, y_max_m = 1000.0;

  bool contains(Vec2 p) const {
    return p.x >= x_min_m && p.x <= x_max_m && p.y >= y_min_m && p.y <= y_max_m;
  }
};

struct GroundUser {
  Vec2 position;
  std::int64_t data_bits = 10'000'000;  // W_m(0)
};

struct BaseStation {
  Vec2 position{1000.0, 1000.0};
  double height_m = 25.0;  // H_b
};

struct UavFleet {
  int count = 3;              // N
  std::vector<Vec2> start;    // resolved start positions, one per UAV
  double altitude_m = 100.0;  // H
  double v_max_mps = 20.0;
  std::int64_t buffer_bits = 40'000'000;  // D_max
  double battery_j = 300'000.0;           // E_0
  double tx_power_dbm = 23.0;             // total, split equally over the sub-channels in use
};

struct Radio {
  int subchannels = 3;              // K
  double bandwidth_hz = 1e6;        // B, per sub-channel
  double path_loss_exponent = 2.0;  // alpha_u = alpha_s
  double carrier_hz = 2e9;          // f_c; beta0 = (c / (4 pi f_c))^2
  double noise_dbm = -90.0;         // delta_k^2, per sub-channel
  double gu_tx_power_dbm = 23.0;    // q
  // Distances below it count as it in beta0 d^-alpha: the far-field gain is infinite at d = 0
  // (co-located UAVs: one start point, one line flown), and the paper is silent on it.
  double near_field_m = 1.0;
};

struct Coverage {
  double radius_m = 250.0;  // horizontal distance
  double min_snr_db = 0.0;  // G2U SNR threshold
};

struct SlotTiming {
  double fly_s = 2.5;                                             // t_f
  double sense_s = 1.5;                                           // t_s
  double offload_s = 1.0;                                         // t_o
  double total_s() const { return fly_s + sense_s + offload_s; }  // tau
};

// Rotary-wing propulsion model (Zeng, Xu, Zhang 2019).
struct Propulsion {
  double blade_profile_w = 79.86;            // P0
  double induced_w = 88.63;                  // Pi
  double tip_speed_mps = 120.0;              // U_tip
  double hover_induced_velocity_mps = 4.03;  // v0
  double fuselage_drag_ratio = 0.6;          // d0
  double air_density_kgpm3 = 1.225;          // rho
  double rotor_solidity = 0.05;              // s
  double rotor_disc_area_m2 = 0.503;         // A
};

struct Safety {
  double d_min_m = 20.0;
  double penalty = 1.0;  // mu, per violating pair
};

struct RewardWeights {
  double g1 = 0.1;  // energy
  double g2 = 1.0;  // delivered
  double g3 = 1.0;  // sensed
  // What R_d counts: kHop (the paper: bits sent to the BS or to the next-hop UAV) or kBs (only
  // bits sent straight to the BS, so that moving data between UAVs earns nothing by itself).
  enum class Transmission { kHop, kBs };
  Transmission transmission = Transmission::kHop;
};

struct FormationParams {
  std::string strategy = "eda_nf";
  double b_o = 5.0;                                 // s, load-balance threshold of eq. (12)
  double d_k = 500.0;                               // m, U2U range
  double r_min = 1e6;                               // bit/s, minimum U2U rate
  double lambda = 1.0;                              // weight of the buffer in the cost of eq. (13)
  std::int64_t buffer_threshold_bits = 20'000'000;  // D_thr of `buffer`
  double dynamic_margin = 0.1;                      // margin of `dynamic_nf`
  // What EDA-NF keeps between re-formings: kLinks (hops and sub-channels) or kHops (the
  // sub-channels reassigned every slot over the kept hops).
  enum class Hold { kLinks, kHops };
  Hold hold = Hold::kLinks;
  // Which UAVs eda_nf and dynamic_nf may relay through: kAny (Algorithm 1 as written) or kCloser
  // (only a UAV nearer the BS than the sender, as `buffer` always requires).
  enum class Relay { kAny, kCloser };
  Relay relay = Relay::kAny;
};

struct Scenario {
  std::uint64_t seed = 1;
  Area area;
  UavFleet uavs;
  std::vector<GroundUser> gus;
  BaseStation bs;
  Radio radio;
  Coverage coverage;
  SlotTiming slot;
  Propulsion propulsion;
  Safety safety;
  RewardWeights reward;
  FormationParams formation;
  int episode_slots = 200;  // T

  std::int64_t total_workload_bits() const {
    std::int64_t sum = 0;
    for (const auto& gu : gus) sum += gu.data_bits;
    return sum;
  }
};

// Constants derived from a scenario once, so the slot step does no dB conversions.
struct RadioConstants {
  double beta0;        // reference gain at 1 m
  double noise_w;      // per sub-channel
  double uav_tx_w;     // total UAV transmit power
  double gu_tx_w;      // q
  double min_g2u_snr;  // linear
};

RadioConstants radio_constants(const Scenario& s);
double dbm_to_watt(double dbm);

}  // namespace skyweave
