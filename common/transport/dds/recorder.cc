#include "common/transport/dds/recorder.h"

#include <fastrtps/types/DynamicData.h>
#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicPubSubType.h>
#include <fastrtps/types/DynamicType.h>
#include <fastrtps/types/DynamicTypeMember.h>
#include <fastrtps/types/MemberDescriptor.h>
#include <fastrtps/types/TypeDescriptor.h>
#include <fastrtps/types/TypeObjectFactory.h>

#include <atomic>
#include <cmath>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "common/transport/dds/hub_discovery.h"
#include "common/transport/dds/profiles.h"
#include "common/transport/dds/qos.h"
#include "common/transport/dds/type_table.h"

namespace skyweave::dds {

namespace fdds = eprosima::fastdds::dds;
namespace types = eprosima::fastrtps::types;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// The run's partitions besides the default one (common/transport/topology.h): "uav I" for the
// addressed topics, "from uav I" for what UAV I writes, "ready to launcher" and "ready from
// launcher". Patterns, so that one reader per topic takes them all; none matches the default
// partition and none another's partitions, so no sample arrives twice.
const std::vector<std::string> kRunPartitions = {"uav *", "from uav *", "ready *"};

nlohmann::ordered_json number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json to_json(types::DynamicData* data, const types::DynamicType_ptr& type);

// Member (or element) `id` of `data`, whose type is `type`.
nlohmann::ordered_json member_json(types::DynamicData* data, types::MemberId id,
                                   const types::DynamicType_ptr& type) {
  switch (type->get_kind()) {
    case types::TK_BOOLEAN:
      return data->get_bool_value(id);
    case types::TK_BYTE:
      return data->get_byte_value(id);
    case types::TK_CHAR8:
      return std::string(1, data->get_char8_value(id));
    case types::TK_INT16:
      return data->get_int16_value(id);
    case types::TK_UINT16:
      return data->get_uint16_value(id);
    case types::TK_INT32:
      return data->get_int32_value(id);
    case types::TK_UINT32:
      return data->get_uint32_value(id);
    case types::TK_INT64:
      return data->get_int64_value(id);
    case types::TK_UINT64:
      return data->get_uint64_value(id);
    case types::TK_FLOAT32:
      return number(data->get_float32_value(id));
    case types::TK_FLOAT64:
      return number(data->get_float64_value(id));
    case types::TK_STRING8:
      return data->get_string_value(id);
    case types::TK_ENUM: {
      std::string name;
      data->get_enum_value(name, id);
      return name;
    }
    case types::TK_STRUCTURE: {
      types::DynamicData* inner = data->loan_value(id);
      nlohmann::ordered_json j = to_json(inner, type);
      data->return_loaned_value(inner);
      return j;
    }
    case types::TK_SEQUENCE:
    case types::TK_ARRAY: {
      types::DynamicData* items = data->loan_value(id);
      const types::DynamicType_ptr element = type->get_descriptor()->get_element_type();
      nlohmann::ordered_json j = nlohmann::ordered_json::array();
      // A sequence's elements are its members 0 .. count-1.
      for (std::uint32_t i = 0; i < items->get_item_count(); ++i) {
        j.push_back(member_json(items, i, element));
      }
      data->return_loaned_value(items);
      return j;
    }
    default:
      // The IDL of idl/ uses none of the others (unions, maps, wide strings, bitsets).
      throw std::runtime_error("recorder: type " + type->get_name() + " has a member of kind " +
                               std::to_string(static_cast<int>(type->get_kind())) +
                               ", which the recorder does not convert");
  }
}

nlohmann::ordered_json to_json(types::DynamicData* data, const types::DynamicType_ptr& type) {
  std::map<types::MemberId, types::DynamicTypeMember*> members;  // by id: IDL order
  type->get_all_members(members);
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [id, member] : members) {
    j[member->get_name()] = member_json(data, id, member->get_descriptor()->get_type());
  }
  return j;
}

// The dynamic type of `kind`, built from the type object its generated type registered.
types::DynamicType_ptr dynamic_type(Topic kind) {
  const std::unique_ptr<fdds::TopicDataType> generated(make_type(kind));  // registers the objects
  const std::string name = generated->getName();
  auto* factory = types::TypeObjectFactory::get_instance();
  const types::TypeIdentifier* id = factory->get_type_identifier(name, true);
  const types::TypeObject* object = factory->get_type_object(name, true);
  types::DynamicType_ptr type =
      id && object ? factory->build_dynamic_type(name, id, object) : types::DynamicType_ptr();
  if (!type) throw std::runtime_error("recorder: no type object for " + name);
  return type;
}

}  // namespace

class RecorderListener : public fdds::DataReaderListener {
 public:
  RecorderListener(Topic kind, types::DynamicType_ptr type, const std::string& run_id,
                   std::mutex& mutex, const Recorder::Sink& sink,
                   std::atomic<std::uint64_t>& other_runs)
      : kind_(kind),
        type_(std::move(type)),
        run_id_(run_id),
        mutex_(mutex),
        sink_(sink),
        other_runs_(other_runs) {}

  void on_data_available(fdds::DataReader* reader) override {
    auto* factory = types::DynamicDataFactory::get_instance();
    for (;;) {
      types::DynamicData* data = factory->create_data(type_);
      fdds::SampleInfo info;
      const bool took = reader->take_next_sample(data, &info) == ReturnCode_t::RETCODE_OK;
      if (took && info.valid_data) {
        RecordedSample sample{kind_, info.source_timestamp.to_ns(), to_json(data, type_)};
        // Every skyweave sample names its run: a sample of another run is not this run's.
        const auto run = sample.data.find("run_id");
        if (run == sample.data.end() || *run != run_id_) {
          other_runs_ += 1;
        } else {
          std::lock_guard lock(mutex_);
          sink_(std::move(sample));
        }
      }
      factory->delete_data(data);
      if (!took) return;
    }
  }

 private:
  Topic kind_;
  types::DynamicType_ptr type_;
  const std::string& run_id_;
  std::mutex& mutex_;
  const Recorder::Sink& sink_;
  std::atomic<std::uint64_t>& other_runs_;
};

struct Recorder::Impl {
  RecorderOptions options;
  Sink sink;
  std::mutex sink_mutex;
  std::atomic<std::uint64_t> other_runs{0};
  fdds::DomainParticipant* participant = nullptr;
  std::vector<std::pair<fdds::DataReader*, std::unique_ptr<RecorderListener>>> readers;

  void destroy() {
    if (participant == nullptr) return;
    for (auto& r : readers) r.first->set_listener(nullptr);
    participant->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
    participant = nullptr;
  }

  void create() {
    fdds::DomainParticipantQos qos = default_participant_qos(options.profile_file);
    std::optional<HubPeers> hubs;
    if (options.dds.discovery == "hubs")
      hubs = outside_hub_peers(options.dds.domain, options.run_participants);
    apply_participant_qos(qos, options.dds, {options.run_id, "recorder"}, hubs ? &*hubs : nullptr);
    // Not a process of the run: the run's start-up barrier counts it as an extra reader.
    qos.name("skyweave recorder " + options.run_id);
    const std::string user_data = "recorder_of=" + options.run_id;
    qos.user_data().data_vec(
        std::vector<eprosima::fastrtps::rtps::octet>(user_data.begin(), user_data.end()));
    participant = fdds::DomainParticipantFactory::get_instance()->create_participant(
        static_cast<fdds::DomainId_t>(options.dds.domain), qos);
    if (participant == nullptr) {
      throw std::runtime_error("recorder: cannot create a participant on domain " +
                               std::to_string(options.dds.domain));
    }
    fdds::SubscriberQos everywhere = participant->get_default_subscriber_qos();
    everywhere.partition().clear();
    for (const auto& p : kRunPartitions) everywhere.partition().push_back(p.c_str());
    fdds::Subscriber* in_default = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    fdds::Subscriber* in_run = participant->create_subscriber(everywhere);
    if (in_default == nullptr || in_run == nullptr)
      throw std::runtime_error("recorder: cannot create its subscribers");

    for (int k = 0; k < kTopicCount; ++k) {
      const auto kind = static_cast<Topic>(k);
      types::DynamicType_ptr type = dynamic_type(kind);
      auto* dynamic = new types::DynamicPubSubType(type);
      keep_type_objects_local(*dynamic);
      fdds::TypeSupport support(dynamic);
      if (support.register_type(participant) != ReturnCode_t::RETCODE_OK)
        throw std::runtime_error("recorder: cannot register type " + support.get_type_name());
      fdds::Topic* topic = participant->create_topic(topic_name(kind), support.get_type_name(),
                                                     fdds::TOPIC_QOS_DEFAULT);
      if (topic == nullptr)
        throw std::runtime_error(std::string("recorder: cannot create topic ") + topic_name(kind));
      fdds::DataReaderQos reader_qos = in_default->get_default_datareader_qos();
      apply_reader_qos(reader_qos, kind, options.dds);
      // The run's depth and durability, but nothing dropped on this side: keep every sample
      // until the listener took it.
      reader_qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
      reader_qos.resource_limits().max_samples = fdds::LENGTH_UNLIMITED;
      reader_qos.resource_limits().max_samples_per_instance = fdds::LENGTH_UNLIMITED;
      for (fdds::Subscriber* subscriber : {in_default, in_run}) {
        auto listener = std::make_unique<RecorderListener>(kind, type, options.run_id, sink_mutex,
                                                           sink, other_runs);
        fdds::DataReader* reader = subscriber->create_datareader(
            topic, reader_qos, listener.get(), fdds::StatusMask::data_available());
        if (reader == nullptr)
          throw std::runtime_error(std::string("recorder: cannot create a reader on ") +
                                   topic_name(kind));
        readers.emplace_back(reader, std::move(listener));
      }
    }
  }
};

Recorder::Recorder(const RecorderOptions& options, Sink sink) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->sink = std::move(sink);
  try {
    impl_->create();
  } catch (...) {
    impl_->destroy();
    throw;
  }
}

Recorder::~Recorder() { impl_->destroy(); }

int Recorder::matched_writers() const {
  int all = 0;
  for (const auto& r : impl_->readers) {
    fdds::SubscriptionMatchedStatus status;
    r.first->get_subscription_matched_status(status);
    all += status.current_count;
  }
  return all;
}

std::uint64_t Recorder::other_run_samples() const { return impl_->other_runs; }

}  // namespace skyweave::dds
