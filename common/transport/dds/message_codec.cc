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

// A payload over bytes it does not own, serialized into in place: the sample's bytes go straight
// into the caller's buffer, without a payload of their own to allocate and copy from. Its `data`
// is null again before the payload's destructor, which would free it.
class BorrowedPayload {
 public:
  BorrowedPayload(char* bytes, std::uint32_t size) {
    payload_.data = reinterpret_cast<eprosima::fastrtps::rtps::octet*>(bytes);
    payload_.max_size = size;
  }
  ~BorrowedPayload() { payload_.data = nullptr; }
  BorrowedPayload(const BorrowedPayload&) = delete;
  BorrowedPayload& operator=(const BorrowedPayload&) = delete;
  SerializedPayload_t* get() { return &payload_; }

 private:
  SerializedPayload_t payload_;
};

}  // namespace

MessageCodec::MessageCodec() {
  for (int k = 0; k < kTopicCount; ++k) types_[k].reset(make_type(static_cast<Topic>(k)));
}

MessageCodec::~MessageCodec() = default;

void MessageCodec::encode(const Message& m, std::string& out) const {
  auto& type = *types_[m.index()];
  void* data =
      std::visit([](const auto& s) { return const_cast<void*>(static_cast<const void*>(&s)); }, m);
  const std::uint32_t size = type.getSerializedSizeProvider(data)();
  // Zeros first: CDR's alignment padding is skipped, not written, and a message's bytes must not
  // depend on what the buffer held before (a redelivered sample is recognised by its hash).
  out.assign(1 + std::size_t{size}, '\0');
  out[0] = static_cast<char>(m.index());
  BorrowedPayload payload(out.data() + 1, size);
  if (!type.serialize(data, payload.get())) {
    throw std::runtime_error(std::string("codec: cannot serialize a ") + topic_name(topic_of(m)) +
                             " sample");
  }
  out.resize(1 + std::size_t{payload.get()->length});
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
