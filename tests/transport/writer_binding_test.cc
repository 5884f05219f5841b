// Who may write what (writer_binding.h): a role is held by the first participant that claims it and
// writes in its name; every other participant's samples in that name are foreign, counted by topic;
// a rejoining participant takes a role over only from a holder silent since it appeared.
#include "common/transport/writer_binding.h"

#include <gtest/gtest.h>

#include <chrono>
#include <optional>
#include <string>

namespace skyweave {
namespace {

using Clock = std::chrono::steady_clock;

ParticipantKey key(std::uint8_t n) {
  ParticipantKey k{};
  k[11] = n;
  return k;
}

const std::vector<std::string> kRoles = {"env", "bs", "uav 1", "uav 2", "launcher"};

ParticipantClaim claim(const std::string& role, bool rejoin = false, Clock::time_point at = {}) {
  return {"r", role, rejoin, at};
}

Message action(int uav) {
  msg::UavAction a;
  a.uav(static_cast<std::uint16_t>(uav));
  return a;
}

Message metrics(const std::string& source) {
  msg::Metrics m;
  m.source() = source;
  return m;
}

constexpr int kAction = static_cast<int>(Topic::kAction);

TEST(WriterBinding, ParsesTheClaimOfItsOwnUserData) {
  const auto c = parse_claim(claim_user_data("run-7", "uav 3", false));
  ASSERT_TRUE(c);
  EXPECT_EQ(c->run_id, "run-7");
  EXPECT_EQ(c->role, "uav 3");
  EXPECT_FALSE(c->rejoin);
  EXPECT_TRUE(parse_claim("run_id=r;self=bs;rejoin=1")->rejoin);
  EXPECT_FALSE(parse_claim("recorder_of=r"));
  EXPECT_FALSE(parse_claim("run_id=r"));
  EXPECT_FALSE(parse_claim(""));
  EXPECT_FALSE(parse_claim("garbage"));
}

TEST(WriterBinding, EverySampleHasTheOneRoleThatMayWriteIt) {
  EXPECT_EQ(writer_role(action(2)), "uav 2");
  msg::Observation o;
  o.uav(2);
  EXPECT_EQ(writer_role(o), "env");  // for UAV 2, from the env
  msg::Policy p;
  p.uav(2);
  EXPECT_EQ(writer_role(p), "bs");
  EXPECT_EQ(writer_role(msg::FormationUpdate{}), "bs");
  EXPECT_EQ(writer_role(msg::SlotStart{}), "env");
  EXPECT_EQ(writer_role(metrics("uav 1")), "uav 1");
}

TEST(WriterBinding, TheFirstClaimantHoldsTheRoleAndOthersAreForeign) {
  WriterBinding b("r", kRoles, "env", key(0));
  EXPECT_TRUE(b.admit(action(1), key(1), claim("uav 1")));
  EXPECT_TRUE(b.admit(action(1), key(1), claim("uav 1")));
  // Another participant claiming UAV 1, one claiming UAV 2 writing as UAV 1, one of another run,
  // one with no claim, one claiming a role the run does not have.
  EXPECT_FALSE(b.admit(action(1), key(2), claim("uav 1")));
  EXPECT_FALSE(b.admit(action(1), key(3), claim("uav 2")));
  EXPECT_FALSE(b.admit(action(2), key(4), ParticipantClaim{"other", "uav 2", false, {}}));
  EXPECT_FALSE(b.admit(action(2), key(5), std::nullopt));
  EXPECT_FALSE(b.admit(metrics("rogue"), key(6), claim("rogue")));
  EXPECT_EQ(b.foreign()[kAction], 4u);
  EXPECT_EQ(b.foreign()[static_cast<int>(Topic::kMetrics)], 1u);
  // The process's own samples (a UAV reads its own proposals) are its own.
  EXPECT_TRUE(b.admit(msg::SlotStart{}, key(0), std::nullopt));
  EXPECT_FALSE(b.admit(msg::SlotStart{}, key(9), claim("env")));
}

TEST(WriterBinding, ARejoiningParticipantTakesOverOnlyFromASilentHolder) {
  WriterBinding b("r", kRoles, "env", key(0));
  const Clock::time_point t0 = Clock::now();
  using std::chrono::milliseconds;
  ASSERT_TRUE(b.admit(action(1), key(1), claim("uav 1"), t0));
  // A rejoin appears at t0 + 10 ms, but the holder writes at t0 + 20 ms: it is alive.
  const auto appeared = t0 + milliseconds(10);
  EXPECT_TRUE(b.admit(action(1), key(1), claim("uav 1"), t0 + milliseconds(20)));
  EXPECT_FALSE(b.admit(action(1), key(2), claim("uav 1", true, appeared), t0 + milliseconds(30)));
  // Without the rejoin mark a newcomer never takes over, however long the holder is silent.
  const auto later = t0 + milliseconds(40);
  EXPECT_FALSE(b.admit(action(1), key(3), claim("uav 1", false, later), t0 + milliseconds(900)));
  // A rejoin that appeared after the holder's last sample takes the role; the old one is foreign.
  EXPECT_TRUE(b.admit(action(1), key(4), claim("uav 1", true, later), t0 + milliseconds(50)));
  EXPECT_EQ(b.takeovers(), 1u);
  EXPECT_FALSE(b.admit(action(1), key(1), claim("uav 1"), t0 + milliseconds(60)));
  EXPECT_TRUE(b.admit(action(1), key(4), claim("uav 1", true, later), t0 + milliseconds(70)));
  EXPECT_EQ(b.foreign()[kAction], 3u);
}

// The claim is asked for only while the writer does not hold the sample's role: for the first
// sample of a role, and for another participant's in its name; not for the holder's next ones.
TEST(WriterBinding, AsksForTheClaimOnlyUntilTheWriterHoldsTheRole) {
  WriterBinding binding("r", kRoles, "env", key(1));
  int asked = 0;
  auto claim_of = [&](const std::string& role) {
    return [&asked, role] {
      ++asked;
      return std::optional<ParticipantClaim>(claim(role));
    };
  };
  const Clock::time_point t0{};
  EXPECT_TRUE(binding.admit(action(1), key(3), claim_of("uav 1"), t0));
  EXPECT_EQ(asked, 1);
  for (int k = 0; k < 5; ++k) EXPECT_TRUE(binding.admit(action(1), key(3), claim_of("uav 1"), t0));
  EXPECT_EQ(asked, 1);
  // Another participant writing as UAV 1 (claiming it, no rejoin): asked, and foreign.
  EXPECT_FALSE(binding.admit(action(1), key(4), claim_of("uav 1"), t0));
  EXPECT_EQ(asked, 2);
  EXPECT_EQ(binding.foreign()[kAction], 1U);
  // A role not held yet: asked again.
  EXPECT_TRUE(binding.admit(action(2), key(5), claim_of("uav 2"), t0));
  EXPECT_EQ(asked, 3);
}

}  // namespace
}  // namespace skyweave
