// The BS's snapshot (bs_role.h, port.h): everything BsRole holds that its events changed, in
// member order, through serialize.h's byte stream (values bit for bit, so a restored BS decides
// and trains exactly as the one saved). What its construction fixes (configuration, run id,
// episodes, sink) is not in it: the restarted process builds the role the same way first.
//
// Layout: u32 format (2); the formation in force (uav count, per UAV u32 next hop and u32
// channels, u64 version, cost and balance as double arrays, u32 changed); the view (per UAV a
// report); the lockstep candidates (u64 count, each a slot and per UAV u32 present + report);
// decided, first, current (u32 present + slot); slot_start_ns; the two report ages' samples (each
// the kept values as a double array, u64 seen, the generator's four u64);
// formations on stale reports; rejections (u64 count, each reason and u64 count); u32 run ended,
// u32 finished; the trainer's state (trainer.h) as a byte string.
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "bs_agent/bs_role.h"
#include "common/learn/serialize.h"

namespace skyweave {
namespace {

constexpr std::uint32_t kFormat = 2;
const char* const kWhat = "BS snapshot";

using learn::ByteReader;
using learn::ByteWriter;

void put_slot(ByteWriter& w, SlotId id) {
  w.put_u32(id.episode);
  w.put_u32(id.slot);
}

SlotId get_slot(ByteReader& r) {
  const std::uint32_t episode = r.get_u32();
  return {episode, r.get_u32()};
}

void put_optional_slot(ByteWriter& w, const std::optional<SlotId>& id) {
  w.put_u32(id ? 1 : 0);
  put_slot(w, id.value_or(SlotId{}));
}

std::optional<SlotId> get_optional_slot(ByteReader& r) {
  const bool present = r.get_u32() != 0;
  const SlotId id = get_slot(r);
  return present ? std::optional(id) : std::nullopt;
}

void put_i64(ByteWriter& w, std::int64_t v) { w.put_u64(static_cast<std::uint64_t>(v)); }
std::int64_t get_i64(ByteReader& r) { return static_cast<std::int64_t>(r.get_u64()); }

void put_decision(ByteWriter& w, const FormationDecision& d) {
  const int n = d.formation.uav_count();
  w.put_u32(static_cast<std::uint32_t>(n));
  for (int i = 1; i <= n; ++i) {
    w.put_u32(static_cast<std::uint32_t>(d.formation.link(i).next_hop));
    w.put_u32(d.formation.link(i).channels);
  }
  w.put_u64(d.formation.version);
  w.put_doubles(d.scores.cost);
  w.put_doubles(d.scores.balance);
  w.put_u32(d.changed ? 1 : 0);
}

FormationDecision get_decision(ByteReader& r, int uavs) {
  const auto n = static_cast<int>(r.get_u32());
  // A formation never made (version 0 of the service's start) has no links yet.
  if (n != 0 && n != uavs) {
    r.fail("a formation of " + std::to_string(n) + " UAVs, the run has " + std::to_string(uavs));
  }
  FormationDecision d;
  d.formation = Formation(n);
  for (int i = 1; i <= n; ++i) {
    d.formation.link(i).next_hop = static_cast<int>(r.get_u32());
    d.formation.link(i).channels = r.get_u32();
  }
  d.formation.version = r.get_u64();
  d.scores.cost = r.get_doubles();
  d.scores.balance = r.get_doubles();
  d.changed = r.get_u32() != 0;
  return d;
}

void put_reservoir(ByteWriter& w, const Reservoir& sample) {
  const Reservoir::State s = sample.state();
  w.put_doubles(s.values);
  w.put_u64(s.seen);
  w.put_rng(s.rng);
}

void get_reservoir(ByteReader& r, Reservoir& sample) {
  Reservoir::State s;
  s.values = r.get_doubles();
  s.seen = r.get_u64();
  r.get_rng(s.rng);
  try {
    sample.restore(std::move(s));
  } catch (const std::invalid_argument& e) {
    r.fail(std::string("a report age's ") + e.what());
  }
}

}  // namespace

std::vector<std::uint8_t> BsRole::save_state() const {
  if (!trainer_) throw std::logic_error("bs: a snapshot of a BS that does not train");
  ByteWriter w;
  w.put_u32(kFormat);
  put_decision(w, formation_.last());
  const auto put_report = [&w](const Report& report) {
    const UavStatus& s = report.status;
    w.put_u32(static_cast<std::uint32_t>(s.id));
    w.put_f64(s.position.x);
    w.put_f64(s.position.y);
    put_i64(w, s.buffer_bits);
    w.put_f64(s.energy_j);
    put_i64(w, s.covered_gu_bits);
    w.put_u32(s.alive ? 1 : 0);
    w.put_u32(static_cast<std::uint32_t>(s.chosen_hop));
    put_slot(w, report.slot);
    put_i64(w, report.sent_ns);
    w.put_u32(report.present ? 1 : 0);
  };
  for (const Report& report : view_) put_report(report);
  w.put_u64(candidates_.size());
  for (const auto& [id, set] : candidates_) {
    put_slot(w, id);
    w.put_u64(set.size());
    for (const auto& part : set) {
      w.put_u32(part ? 1 : 0);
      put_report(part.value_or(Report{}));
    }
  }
  put_optional_slot(w, decided_);
  put_slot(w, first_);
  put_optional_slot(w, current_);
  put_i64(w, slot_start_ns_);
  put_reservoir(w, report_age_ms_);
  put_reservoir(w, report_age_slots_);
  w.put_u64(stale_formations_);
  w.put_u64(rejects_.counts().size());
  for (const auto& [reason, n] : rejects_.counts()) {
    w.put_bytes(reason);
    w.put_u64(n);
  }
  w.put_u32(run_ended_ ? 1 : 0);
  w.put_u32(finished_ ? 1 : 0);
  const std::vector<std::uint8_t> trainer = trainer_->save_state();
  w.put_bytes({reinterpret_cast<const char*>(trainer.data()), trainer.size()});
  return w.bytes();
}

void BsRole::restore_state(std::span<const std::uint8_t> state) {
  if (!trainer_) throw std::logic_error("bs: a snapshot restored into a BS that does not train");
  ByteReader r(state, kWhat);
  if (const std::uint32_t format = r.get_u32(); format != kFormat) {
    r.fail("format " + std::to_string(format) + ", expected " + std::to_string(kFormat));
  }
  const int uavs = config_.scenario.uavs.count;
  formation_.restore(get_decision(r, uavs));
  const auto get_report = [&r, uavs]() {
    Report report;
    UavStatus& s = report.status;
    s.id = static_cast<int>(r.get_u32());
    if (s.id < 0 || s.id > uavs) r.fail("a report of UAV " + std::to_string(s.id));
    s.position.x = r.get_f64();
    s.position.y = r.get_f64();
    s.buffer_bits = get_i64(r);
    s.energy_j = r.get_f64();
    s.covered_gu_bits = get_i64(r);
    s.alive = r.get_u32() != 0;
    s.chosen_hop = static_cast<int>(r.get_u32());
    report.slot = get_slot(r);
    report.sent_ns = get_i64(r);
    report.present = r.get_u32() != 0;
    return report;
  };
  for (Report& report : view_) report = get_report();
  candidates_.clear();
  const std::uint64_t candidates = r.get_u64();
  for (std::uint64_t k = 0; k < candidates; ++k) {
    const SlotId id = get_slot(r);
    const std::uint64_t parts = r.get_u64();
    if (parts > static_cast<std::uint64_t>(uavs)) r.fail("a candidate set of too many reports");
    auto& set = candidates_[id];
    set.resize(parts);
    for (auto& part : set) {
      const bool present = r.get_u32() != 0;
      const Report report = get_report();
      if (present) part = report;
    }
  }
  decided_ = get_optional_slot(r);
  first_ = get_slot(r);
  current_ = get_optional_slot(r);
  slot_start_ns_ = get_i64(r);
  get_reservoir(r, report_age_ms_);
  get_reservoir(r, report_age_slots_);
  stale_formations_ = r.get_u64();
  rejects_ = RejectCounter{};
  const std::uint64_t reasons = r.get_u64();
  for (std::uint64_t k = 0; k < reasons; ++k) {
    const std::string reason = r.get_bytes();
    rejects_.add(reason, r.get_u64());
  }
  run_ended_ = r.get_u32() != 0;
  finished_ = r.get_u32() != 0;
  const std::string trainer = r.get_bytes();
  if (!r.at_end()) r.fail("bytes after the trainer's state");
  trainer_->restore_state(
      std::span(reinterpret_cast<const std::uint8_t*>(trainer.data()), trainer.size()), kWhat);
  training_->restored();
  train_episodes_ = trainer_->train_episodes();
  // A snapshot follows a checkpoint, a sync point: the weights are those of its policies.
  policies_ = current_policies();
  snapshot_due_ = false;
}

}  // namespace skyweave
