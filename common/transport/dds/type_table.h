// Topic kind -> the fastddsgen type support and a function that takes samples of that type.
// Internal to the DDS adapter; forward declarations keep Fast DDS out of this header.
#pragma once

#include <cstdint>
#include <functional>

#include "common/transport/message.h"
#include "common/transport/writer_binding.h"

namespace eprosima::fastdds::dds {
class TopicDataType;
class DataReader;
}  // namespace eprosima::fastdds::dds

namespace skyweave::dds {

// Takes every available sample of `reader` and hands each valid one over as a Message, with the
// writer's source timestamp (CLOCK_REALTIME, ns) and its participant (GUID prefix).
using SampleFn =
    std::function<void(Message&&, std::int64_t source_ns, const ParticipantKey& writer)>;
using TakeFn = void (*)(eprosima::fastdds::dds::DataReader*, const SampleFn&);

// A new `XPubSubType` for the topic kind; the caller owns it (TypeSupport takes it over). Its
// type objects are registered in the process's TypeObjectFactory (the recorder builds dynamic
// types from them), but not announced in discovery (keep_type_objects_local).
eprosima::fastdds::dds::TopicDataType* make_type(Topic kind);

// Discovery data of `type`'s endpoints carry no type object, identifier or type information, as
// without fastddsgen -typeobject. Announced, they break other programs (measured with Fast DDS
// 2.9.1 and Cyclone DDS 0.10.2): Cyclone rejects Fast DDS's type information as an invalid
// parameter list and drops the endpoint, so it never matches; a Fast DDS participant with a
// listener that does not know the types builds them from the announced type object and crashes
// (SEGV in TypeObjectFactory::get_sequence_identifier: a nested type's identifier is not in the
// announcement).
void keep_type_objects_local(eprosima::fastdds::dds::TopicDataType& type);
TakeFn take_function(Topic kind);

}  // namespace skyweave::dds
