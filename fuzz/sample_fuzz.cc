// Fuzzes what every role takes from the wire: bytes through the DDS adapter's decoder
// (MessageCodec::decode: the topic byte, then the sample as fastddsgen's type support reads it;
// std::runtime_error for bytes that are no sample), then the sample's validate() overload
// (common/protocol/validate.h; types without one are skipped) with the rules of a learning and a
// non-learning run, then the on_message of the env, BS and UAV 1 roles built for each run, where
// they subscribe to the topic. All must reject a bad sample, never crash.
// Input: several samples (fixtures.h split_pieces), delivered in order.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string_view>
#include <variant>
#include <vector>

#include "bs_agent/bs_role.h"
#include "common/protocol/validate.h"
#include "common/transport/dds/message_codec.h"
#include "environment/env_role.h"
#include "fuzz/fixtures.h"
#include "uav_agent/uav_role.h"

namespace skyweave::fuzz {
namespace {

struct Run {
  explicit Run(bool learning)
      : config(small_config(learning)), rules(sample_rules(config, kRunId)) {}
  const Config config;
  const SampleRules rules;
};

void check(const Message& m, const SampleRules& rules) {
  std::visit(
      [&rules](const auto& sample) {
        if constexpr (requires { validate(sample, rules); }) {
          const Rejection why = validate(sample, rules);
          (void)why;
        }
      },
      m);
}

void deliver(const std::vector<Message>& samples, const Config& config) {
  EnvRole env(config, kRunId, 1);
  BsRole bs(config, kRunId, 1);
  UavRole uav(config, kRunId, 1, "hover", 1);
  Role* roles[] = {&env, &bs, &uav};
  RecordingPort port;
  env.start(port);
  bs.start(port);
  uav.start(port);
  for (const Message& m : samples) {
    for (Role* role : roles) {
      if ((role->subscriptions() & topic_bit(topic_of(m))) != 0 && role->wants(m)) {
        role->on_message(m, port);
      }
    }
  }
}

}  // namespace
}  // namespace skyweave::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace skyweave;
  using namespace skyweave::fuzz;
  static const dds::MessageCodec codec;
  static const Run plain(false), learning(true);
  std::vector<Message> samples;
  for (std::string_view piece : split_pieces({reinterpret_cast<const char*>(data), size})) {
    try {
      samples.push_back(codec.decode(piece));
    } catch (const std::runtime_error&) {
      continue;  // what the DDS adapter drops
    }
    for (const Run* run : {&plain, &learning}) check(samples.back(), run->rules);
  }
  for (const Run* run : {&plain, &learning}) deliver(samples, run->config);
  return 0;
}
