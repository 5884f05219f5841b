#include "common/transport/dds/message_codec.h"

#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <fastdds/dds/topic/TopicDataType.hpp>
#include <memory>
#include <stdexcept>
#include <string>

#include "common/transport/dds/type_table.h"

namespace skyweave::dds {
namespace {

// Run "r", episode 2, slot 7: a run_id of one character leaves two bytes of alignment padding
// before the episode.
msg::SlotStart slot_start() {
  msg::SlotStart s;
  s.run_id() = "r";
  s.episode(2);
  s.slot(7);
  return s;
}

TEST(MessageCodec, RoundTripsASample) {
  const MessageCodec codec;
  const msg::SlotStart s = slot_start();
  std::string bytes;
  codec.encode(Message(s), bytes);
  const Message back = codec.decode(bytes);
  ASSERT_EQ(topic_of(back), Topic::kSlot);
  EXPECT_EQ(std::get<msg::SlotStart>(back).slot(), 7u);
  EXPECT_EQ(std::get<msg::SlotStart>(back).run_id(), "r");
}

// The bytes are the topic and what the type support serializes into a payload of its own (zeroed
// by its allocation), whatever the buffer held before: the padding after the run_id must not keep
// an earlier sample's bytes.
TEST(MessageCodec, BytesAreTheTypeSupportsWhateverTheBufferHeld) {
  const MessageCodec codec;
  msg::SlotStart s = slot_start();
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> type(make_type(Topic::kSlot));
  eprosima::fastrtps::rtps::SerializedPayload_t own(type->getSerializedSizeProvider(&s)());
  ASSERT_TRUE(type->serialize(&s, &own));
  const std::string expected = std::string(1, static_cast<char>(Topic::kSlot)) +
                               std::string(reinterpret_cast<const char*>(own.data), own.length);
  std::string bytes(4096, '\xff');
  codec.encode(Message(s), bytes);
  EXPECT_EQ(bytes, expected);
  codec.encode(Message(s), bytes);  // into its own bytes again
  EXPECT_EQ(bytes, expected);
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
