#include "common/transport/dds/message_codec.h"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <stdexcept>

#include "common/transport/dds/type_table.h"

namespace skyweave::dds {
namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;

template <std::size_t I>
Message make_empty(std::size_t index) {
  if constexpr (I + 1 < kTopicCount) {
    if (index != I) return make_empty<I + 1>(index);
  }
  return Message(std::in_place_index<I>);
}

}  // namespace

MessageCodec::MessageCodec() {
  for (int k = 0; k < kTopicCount; ++k) types_[k].reset(make_type(static_cast<Topic>(k)));
}

MessageCodec::~MessageCodec() = default;

void MessageCodec::encode(const Message& m, std::string& out) const {
  auto& type = *types_[m.index()];
  void* data =
      std::visit([](const auto& s) { return const_cast<void*>(static_cast<const void*>(&s)); }, m);
  SerializedPayload_t payload(type.getSerializedSizeProvider(data)());
  if (!type.serialize(data, &payload)) {
    throw std::runtime_error(std::string("codec: cannot serialize a ") + topic_name(topic_of(m)) +
                             " sample");
  }
  out.assign(1, static_cast<char>(m.index()));
  out.append(reinterpret_cast<const char*>(payload.data), payload.length);
}

Message MessageCodec::decode(std::string_view bytes) const {
  if (bytes.empty() || static_cast<unsigned char>(bytes[0]) >= kTopicCount) {
    throw std::runtime_error("codec: not an encoded message (topic byte)");
  }
  const std::size_t index = static_cast<unsigned char>(bytes[0]);
  Message m = make_empty<0>(index);
  SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size() - 1));
  // A topic byte alone leaves the payload without a buffer (data null): nothing to copy, and
  // memcpy from or to null is undefined even for 0 bytes.
  if (bytes.size() > 1) std::memcpy(payload.data, bytes.data() + 1, bytes.size() - 1);
  payload.length = static_cast<std::uint32_t>(bytes.size() - 1);
  void* data = std::visit([](auto& s) { return static_cast<void*>(&s); }, m);
  bool ok = false;
  try {
    ok = types_[index]->deserialize(&payload, data);
  } catch (const std::exception&) {
    ok = false;  // fastcdr throws NotEnoughMemoryException on a short buffer
  }
  if (!ok) {
    throw std::runtime_error(std::string("codec: a ") + topic_name(static_cast<Topic>(index)) +
                             " sample that does not deserialize");
  }
  return m;
}

}  // namespace skyweave::dds
