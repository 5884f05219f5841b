// Topic kind -> the fastddsgen type support and a function that takes samples of that type.
// Internal to the DDS adapter; forward declarations keep Fast DDS out of this header.
#pragma once

#include <cstdint>
#include <functional>

#include "common/transport/message.h"

namespace eprosima::fastdds::dds {
class TopicDataType;
class DataReader;
}  // namespace eprosima::fastdds::dds

namespace skyweave::dds {

// Takes every available sample of `reader` and hands each valid one over as a Message, with the
// writer's source timestamp (CLOCK_REALTIME, ns).
using SampleFn = std::function<void(Message&&, std::int64_t source_ns)>;
using TakeFn = void (*)(eprosima::fastdds::dds::DataReader*, const SampleFn&);

// A new `XPubSubType` for the topic kind; the caller owns it (TypeSupport takes it over).
eprosima::fastdds::dds::TopicDataType* make_type(Topic kind);
TakeFn take_function(Topic kind);

}  // namespace skyweave::dds
