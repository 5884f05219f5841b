#include "common/transport/dds/message_codec.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace skyweave::dds {
namespace {

TEST(MessageCodec, RoundTripsASample) {
  const MessageCodec codec;
  msg::SlotStart s;
  s.run_id() = "r";
  s.episode(2);
  s.slot(7);
  std::string bytes;
  codec.encode(Message(s), bytes);
  const Message back = codec.decode(bytes);
  ASSERT_EQ(topic_of(back), Topic::kSlot);
  EXPECT_EQ(std::get<msg::SlotStart>(back).slot(), 7u);
  EXPECT_EQ(std::get<msg::SlotStart>(back).run_id(), "r");
}

// The topic byte alone: no sample, and no copy into the empty payload (whose buffer is null).
TEST(MessageCodec, TopicByteAloneIsNoSample) {
  const MessageCodec codec;
  try {
    codec.decode(std::string(1, '\0'));
    FAIL() << "decoded";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "codec: a skyweave/slot sample that does not deserialize");
  }
  EXPECT_THROW(codec.decode(std::string(1, '\x0a')), std::runtime_error);  // no topic 10
  EXPECT_THROW(codec.decode(""), std::runtime_error);
}

}  // namespace
}  // namespace skyweave::dds
