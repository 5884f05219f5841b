// Messages as bytes, in the encapsulated CDR they take on the wire, for what keeps samples beyond
// DDS: the journal a restarted role replays (common/app/journaled_role.h). The first byte is the
// topic, the rest the sample exactly as fastddsgen's type support serializes it.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>

#include "common/transport/message.h"

namespace eprosima::fastdds::dds {
class TopicDataType;
}

namespace skyweave::dds {

class MessageCodec {
 public:
  MessageCodec();
  ~MessageCodec();
  MessageCodec(const MessageCodec&) = delete;
  MessageCodec& operator=(const MessageCodec&) = delete;

  // Appends `m` to `out` (cleared first).
  void encode(const Message& m, std::string& out) const;
  // Throws std::runtime_error when `bytes` is not one encoded message.
  Message decode(std::string_view bytes) const;

 private:
  std::array<std::unique_ptr<eprosima::fastdds::dds::TopicDataType>, kTopicCount> types_;
};

}  // namespace skyweave::dds
