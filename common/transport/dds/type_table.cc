#include "common/transport/dds/type_table.h"

#include <algorithm>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <iterator>
#include <utility>

#include "skyweave/msg/ActionPubSubTypes.h"
#include "skyweave/msg/ExperiencePubSubTypes.h"
#include "skyweave/msg/FormationPubSubTypes.h"
#include "skyweave/msg/MetricsPubSubTypes.h"
#include "skyweave/msg/ObservationPubSubTypes.h"
#include "skyweave/msg/PolicyPubSubTypes.h"
#include "skyweave/msg/ProposalPubSubTypes.h"
#include "skyweave/msg/ReadyPubSubTypes.h"
#include "skyweave/msg/SlotPubSubTypes.h"
#include "skyweave/msg/StatusPubSubTypes.h"
// The XTypes type objects (fastddsgen -typeobject); these headers say `using namespace
// eprosima::fastrtps::types`, so they stay in this file.
#include "skyweave/msg/ActionTypeObject.h"
#include "skyweave/msg/ExperienceTypeObject.h"
#include "skyweave/msg/FormationTypeObject.h"
#include "skyweave/msg/MetricsTypeObject.h"
#include "skyweave/msg/ObservationTypeObject.h"
#include "skyweave/msg/PolicyTypeObject.h"
#include "skyweave/msg/ProposalTypeObject.h"
#include "skyweave/msg/ReadyTypeObject.h"
#include "skyweave/msg/SlotTypeObject.h"
#include "skyweave/msg/StatusTypeObject.h"

namespace skyweave::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

template <class T>
struct PubSubOf;
template <>
struct PubSubOf<msg::SlotStart> {
  using type = msg::SlotStartPubSubType;
};
template <>
struct PubSubOf<msg::Observation> {
  using type = msg::ObservationPubSubType;
};
template <>
struct PubSubOf<msg::Proposal> {
  using type = msg::ProposalPubSubType;
};
template <>
struct PubSubOf<msg::UavAction> {
  using type = msg::UavActionPubSubType;
};
template <>
struct PubSubOf<msg::Status> {
  using type = msg::StatusPubSubType;
};
template <>
struct PubSubOf<msg::FormationUpdate> {
  using type = msg::FormationUpdatePubSubType;
};
template <>
struct PubSubOf<msg::Experience> {
  using type = msg::ExperiencePubSubType;
};
template <>
struct PubSubOf<msg::Policy> {
  using type = msg::PolicyPubSubType;
};
template <>
struct PubSubOf<msg::Metrics> {
  using type = msg::MetricsPubSubType;
};
template <>
struct PubSubOf<msg::Ready> {
  using type = msg::ReadyPubSubType;
};

template <std::size_t I>
using Alternative = std::variant_alternative_t<I, Message>;

template <std::size_t I>
fdds::TopicDataType* make() {
  return new typename PubSubOf<Alternative<I>>::type();
}

template <std::size_t I>
void take_all(fdds::DataReader* reader, const SampleFn& handler) {
  fdds::SampleInfo info;
  for (;;) {
    Alternative<I> sample;
    if (reader->take_next_sample(&sample, &info) !=
        eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      return;
    }
    if (info.valid_data) {
      ParticipantKey writer;
      const auto& prefix = info.sample_identity.writer_guid().guidPrefix.value;
      std::copy(std::begin(prefix), std::end(prefix), writer.begin());
      handler(Message(std::in_place_index<I>, std::move(sample)), info.source_timestamp.to_ns(),
              writer);
    }
  }
}

struct Entry {
  fdds::TopicDataType* (*make)();
  TakeFn take;
};

template <std::size_t... I>
constexpr std::array<Entry, sizeof...(I)> table(std::index_sequence<I...>) {
  return {Entry{&make<I>, &take_all<I>}...};
}

constexpr auto kTable = table(std::make_index_sequence<kTopicCount>());

// The recorder builds each topic's dynamic type from the type objects the process-wide
// TypeObjectFactory knows by the type's name; the generated code would register them from every
// sample's constructor (idl/CMakeLists.txt removes that), so it is done here, once per process,
// before the first type support exists. Registering twice would be harmless too.
void register_type_objects() {
  static const bool registered = [] {
    registerActionTypes();
    registerExperienceTypes();
    registerFormationTypes();
    registerMetricsTypes();
    registerObservationTypes();
    registerPolicyTypes();
    registerProposalTypes();
    registerReadyTypes();
    registerSlotTypes();
    registerStatusTypes();
    return true;
  }();
  (void)registered;
}

}  // namespace

fdds::TopicDataType* make_type(Topic kind) {
  register_type_objects();
  fdds::TopicDataType* type = kTable[static_cast<int>(kind)].make();
  keep_type_objects_local(*type);
  return type;
}

void keep_type_objects_local(fdds::TopicDataType& type) {
  type.auto_fill_type_object(false);
  type.auto_fill_type_information(false);
}
TakeFn take_function(Topic kind) { return kTable[static_cast<int>(kind)].take; }

}  // namespace skyweave::dds
