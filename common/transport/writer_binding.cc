#include "common/transport/writer_binding.h"

#include <type_traits>
#include <utility>

#include "common/transport/topology.h"

namespace skyweave {

std::optional<ParticipantClaim> parse_claim(const std::string& user_data) {
  ParticipantClaim claim;
  bool has_run = false, has_role = false;
  std::size_t at = 0;
  while (at <= user_data.size()) {
    const std::size_t end = std::min(user_data.find(';', at), user_data.size());
    const std::string field = user_data.substr(at, end - at);
    const std::size_t eq = field.find('=');
    if (eq == std::string::npos) return std::nullopt;
    const std::string key = field.substr(0, eq), value = field.substr(eq + 1);
    if (key == "run_id") {
      claim.run_id = value;
      has_run = true;
    } else if (key == "self") {
      claim.role = value;
      has_role = true;
    } else if (key == "rejoin") {
      claim.rejoin = value == "1";
    }
    at = end + 1;
  }
  if (!has_run || !has_role) return std::nullopt;
  return claim;
}

std::string claim_user_data(const std::string& run_id, const std::string& role, bool rejoin) {
  return "run_id=" + run_id + ";self=" + role + (rejoin ? ";rejoin=1" : "");
}

std::string writer_role(const Message& m) {
  return std::visit(
      [](const auto& s) -> std::string {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, msg::UavAction> || std::is_same_v<T, msg::Status> ||
                      std::is_same_v<T, msg::Proposal> || std::is_same_v<T, msg::Experience>) {
          return uav_name(s.uav());
        } else if constexpr (std::is_same_v<T, msg::Observation> ||
                             std::is_same_v<T, msg::SlotStart>) {
          return "env";
        } else if constexpr (std::is_same_v<T, msg::FormationUpdate> ||
                             std::is_same_v<T, msg::Policy>) {
          return "bs";
        } else {
          static_assert(std::is_same_v<T, msg::Metrics> || std::is_same_v<T, msg::Ready>);
          return s.source().to_string();
        }
      },
      m);
}

WriterBinding::WriterBinding(std::string run_id, const std::vector<std::string>& roles,
                             const std::string& self, const ParticipantKey& own)
    : run_id_(std::move(run_id)), roles_(roles.begin(), roles.end()) {
  holders_[self] = Holder{own, std::chrono::steady_clock::now()};
}

bool WriterBinding::admit(const Message& m, const ParticipantKey& writer,
                          const std::optional<ParticipantClaim>& claim,
                          std::chrono::steady_clock::time_point now) {
  return admit(
      m, writer, [&] { return claim; }, now);
}

bool WriterBinding::admit(const Message& m, const ParticipantKey& writer, const ClaimOf& claim_of,
                          std::chrono::steady_clock::time_point now) {
  const std::string role = writer_role(m);
  std::lock_guard lock(mutex_);
  auto holder = holders_.find(role);
  if (holder != holders_.end() && holder->second.key == writer) {
    holder->second.last_sample = now;
    return true;
  }
  const std::optional<ParticipantClaim> claim = claim_of();
  const bool claims_role = claim && claim->run_id == run_id_ && claim->role == role;
  if (holder == holders_.end()) {
    if (claims_role && roles_.count(role)) {
      holders_.emplace(role, Holder{writer, now});
      return true;
    }
  } else if (claims_role && claim->rejoin && holder->second.last_sample < claim->discovered) {
    // The holder has been silent since the rejoining process appeared: it is the one that died.
    holder->second = Holder{writer, now};
    ++takeovers_;
    return true;
  }
  ++foreign_[static_cast<int>(topic_of(m))];
  return false;
}

std::array<std::uint64_t, kTopicCount> WriterBinding::foreign() const {
  std::lock_guard lock(mutex_);
  return foreign_;
}

std::uint64_t WriterBinding::takeovers() const {
  std::lock_guard lock(mutex_);
  return takeovers_;
}

}  // namespace skyweave
