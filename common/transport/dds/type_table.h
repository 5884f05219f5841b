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

// A new `XPubSubType` for the topic kind; the caller owns it (TypeSupport takes it over). Its
// writers and readers announce the type's type object in discovery (announce_type_object_only).
eprosima::fastdds::dds::TopicDataType* make_type(Topic kind);

// Discovery data of `type`'s endpoints carry its type object and identifier (XTypes 1.1,
// PID_TYPE_OBJECT, which Fast DDS 2.x tools discover types by), not the newer type information
// (PID_TYPE_INFORMATION): Fast DDS 2.9's encoding of that one is rejected by Cyclone DDS 0.10
// ("invalid parameter list ... pid 75 (TYPE_INFORMATION) invalid"), which then drops the endpoint
// and never matches it.
void announce_type_object_only(eprosima::fastdds::dds::TopicDataType& type);
TakeFn take_function(Topic kind);

}  // namespace skyweave::dds
