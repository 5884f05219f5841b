// The BS role over the port (SPEC sections 4, 6): gathers the UAVs' status reports, runs the
// network formation and publishes Phi(t) for the slot.
// lockstep: forms when every UAV's report of the slot is in. realtime: forms as soon as every
// report of the slot is in, or at half the slot (`clock.slot_ms` / 2 after the slot start) on its
// latest view (a missing report = the BS's last view of that UAV); formations on reports older
// than the slot are counted, and the age of every report it formed on is measured (ms, slots).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bs_agent/formation_service.h"
#include "common/io/config.h"
#include "common/protocol/gate.h"
#include "common/transport/port.h"

namespace skyweave {

class BsRole final : public Role {
 public:
  BsRole(const Config& config, std::string run_id);

  std::string name() const override { return "bs"; }
  TopicSet subscriptions() const override {
    return topic_bit(Topic::kSlot) | topic_bit(Topic::kStatus);
  }
  void start(Port&) override {}
  void on_message(const Message& m, Port& out) override;
  std::optional<TimeNs> next_deadline() const override;
  void on_deadline(TimeNs now, Port& out) override;
  bool finished() const override { return finished_; }
  std::string waiting_for() const override;

 private:
  struct Report {
    UavStatus status;
    SlotId slot;
    TimeNs sent_ns = 0;
    bool present = false;
  };
  void on_slot(const msg::SlotStart& s, Port& out);
  void on_status(const msg::Status& s, Port& out);
  bool all_reports_of(SlotId id) const;
  void decide(SlotId id, Port& out);
  SlotId next_to_decide() const;

  const Config& config_;
  std::string run_id_;
  FormationService formation_;
  std::vector<Report> view_;          // newest report per UAV, index i-1
  std::optional<SlotId> decided_;     // last slot a formation was published for
  std::optional<SlotId> current_;     // realtime: the slot the env announced last
  TimeNs slot_start_ns_ = 0;
  std::vector<double> report_age_ms_;
  std::vector<double> report_age_slots_;
  std::uint64_t stale_formations_ = 0;
  RejectCounter rejects_;
  bool finished_ = false;
};

}  // namespace skyweave
