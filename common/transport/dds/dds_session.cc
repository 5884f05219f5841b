#include "common/transport/dds/dds_session.h"

#include <algorithm>
#include <chrono>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <iterator>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "common/transport/dds/profiles.h"
#include "common/transport/dds/qos.h"
#include "common/transport/dds/type_table.h"
#include "common/util/reservoir.h"

namespace skyweave::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// What DdsSession::on_match_change was given, called from the listener threads.
class MatchNotifier {
 public:
  void set(std::function<void()> notify) {
    std::lock_guard lock(mutex_);
    notify_ = std::move(notify);
  }
  void operator()() const {
    std::lock_guard lock(mutex_);
    if (notify_) notify_();
  }

 private:
  mutable std::mutex mutex_;
  std::function<void()> notify_;
};

class ReaderListener : public fdds::DataReaderListener {
 public:
  ReaderListener(Topic kind, TakeFn take, DdsSession::SampleFromHandler handler,
                 const MatchNotifier& matched)
      : take_(take),
        handler_(std::move(handler)),
        matched_(matched),
        latencies_(kFigureSample, static_cast<std::uint64_t>(kind)),
        on_sample_([this](Message&& m, std::int64_t source_ns, const ParticipantKey& writer) {
          record(source_ns);
          handler_(std::move(m), writer);
        }) {}
  void on_data_available(fdds::DataReader* reader) override { take_(reader, on_sample_); }
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus&) override {
    matched_();
  }

  std::vector<double> latencies_us() const {
    std::lock_guard lock(mutex_);
    return latencies_.values();
  }

 private:
  void record(std::int64_t source_ns) {
    const auto now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                         std::chrono::system_clock::now().time_since_epoch())
                         .count();
    std::lock_guard lock(mutex_);
    latencies_.add(static_cast<double>(now - source_ns) / 1e3);
  }

  TakeFn take_;
  DdsSession::SampleFromHandler handler_;
  const MatchNotifier& matched_;
  mutable std::mutex mutex_;
  Reservoir latencies_;
  SampleFn on_sample_;
};

// The common name of the certificate an identity token names ("dds.cert.sn": "CN=uav 3"), nullopt
// without one (security off).
std::optional<std::string> certified_role(const eprosima::fastrtps::rtps::IdentityToken& token) {
  for (const auto& p : token.properties()) {
    if (p.name() != "dds.cert.sn") continue;
    const std::string& sn = p.value();
    const std::size_t cn = sn.find("CN=");
    if (cn == std::string::npos) return std::nullopt;
    const std::size_t end = sn.find_first_of(",/", cn);
    return sn.substr(cn + 3, end == std::string::npos ? std::string::npos : end - cn - 3);
  }
  return std::nullopt;
}

// What every participant discovered claims in its user data (parse_claim), by GUID prefix: a
// matched reader's GUID prefix is its participant's, so the start-up barrier can tell the run's
// own readers from a recorder's, and the writer binding who wrote a sample.
class ParticipantDirectory : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(
      fdds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Info = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    const auto& data = info.info;
    std::lock_guard lock(mutex_);
    if (info.status == Info::DISCOVERED_PARTICIPANT ||
        info.status == Info::CHANGED_QOS_PARTICIPANT) {
      const auto& bytes = data.m_userData.data_vec();
      const std::string text(bytes.begin(), bytes.end());
      std::optional<ParticipantClaim> claim = parse_claim(text);
      // Under DDS Security the role is the one its certificate names (authenticated before any
      // of its samples can arrive), not what its user data says.
      if (const std::optional<std::string> certified = certified_role(data.identity_token_)) {
        if (claim) claim->role = *certified;
      }
      if (claim) {
        // A change of QoS keeps the time it was first heard of.
        const auto known = claims_.find(data.m_guid.guidPrefix);
        claim->discovered = known != claims_.end() && known->second
                                ? known->second->discovered
                                : std::chrono::steady_clock::now();
      }
      claims_[data.m_guid.guidPrefix] = std::move(claim);
    } else {
      claims_.erase(data.m_guid.guidPrefix);
    }
  }

  std::optional<ParticipantClaim> claim(
      const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const {
    std::lock_guard lock(mutex_);
    const auto it = claims_.find(prefix);
    if (it == claims_.end()) return std::nullopt;
    return it->second;
  }

  // Whether the participant claims to be a process of `run_id`; nullopt: not discovered (yet).
  std::optional<bool> of_run(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix,
                             const std::string& run_id) const {
    std::lock_guard lock(mutex_);
    const auto it = claims_.find(prefix);
    if (it == claims_.end()) return std::nullopt;
    return it->second && it->second->run_id == run_id;
  }

 private:
  mutable std::mutex mutex_;
  // By GUID prefix, every participant discovered: what its user data claims (nullopt: nothing
  // of a run's process, a recorder say).
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, std::optional<ParticipantClaim>> claims_;
};

// The readers a writer has matched, by GUID. Fast DDS 2.9 does not implement
// DataWriter::get_matched_subscriptions (RETCODE_UNSUPPORTED), but reports every match and unmatch
// with the reader's handle.
class MatchedReaderSet : public fdds::DataWriterListener {
 public:
  explicit MatchedReaderSet(const MatchNotifier& matched) : matched_(matched) {}

  void on_publication_matched(fdds::DataWriter*,
                              const fdds::PublicationMatchedStatus& status) override {
    const auto guid = eprosima::fastrtps::rtps::iHandle2GUID(status.last_subscription_handle);
    {
      std::lock_guard lock(mutex_);
      if (status.current_count_change > 0) {
        guids_.insert(guid);
      } else if (status.current_count_change < 0) {
        guids_.erase(guid);
      }
    }
    matched_();
  }

  std::vector<eprosima::fastrtps::rtps::GUID_t> guids() const {
    std::lock_guard lock(mutex_);
    return {guids_.begin(), guids_.end()};
  }

 private:
  const MatchNotifier& matched_;
  mutable std::mutex mutex_;
  std::set<eprosima::fastrtps::rtps::GUID_t> guids_;
};

struct Writer {
  fdds::DataWriter* writer;
  Topic kind;
  std::string topic;
  std::unique_ptr<MatchedReaderSet> matched;
};

struct Reader {
  fdds::DataReader* reader;
  Topic kind;
  std::unique_ptr<ReaderListener> listener;
};

}  // namespace

struct DdsSession::Impl {
  DdsConfig dds;
  ParticipantDirectory directory;  // outlives the participant, which calls it
  MatchNotifier matched;           // outlives the endpoints' listeners, which call it
  fdds::DomainParticipant* participant = nullptr;
  // One publisher and one subscriber per partition, "" (the default partition) made first.
  std::map<std::string, fdds::Publisher*> publishers;
  std::map<std::string, fdds::Subscriber*> subscribers;
  std::array<fdds::TypeSupport, kTopicCount> types;
  std::array<bool, kTopicCount> registered{};
  std::map<std::string, fdds::Topic*> topics;
  std::vector<Writer> writers;
  std::vector<Reader> readers;
  std::optional<ParticipantEndpoints> own_static;  // static endpoint discovery: the ids to take

  // Under static endpoint discovery, the endpoint takes the id its peers were told of.
  void number(fdds::RTPSEndpointQos& endpoint, bool writer, Topic kind, const std::string& topic,
              const std::string& partition) const {
    if (!own_static) return;
    if (topic != topic_name(kind)) {
      throw std::logic_error("dds: static endpoint discovery describes " +
                             std::string(topic_name(kind)) + ", not " + topic);
    }
    const int id = endpoint_id(*own_static, writer, kind, partition);
    endpoint.user_defined_id = static_cast<std::int16_t>(id);
    endpoint.entity_id = static_cast<std::int16_t>(id);
  }

  fdds::Topic* topic(Topic kind, const std::string& name) {
    const int k = static_cast<int>(kind);
    if (!registered[k]) {
      if (types[k].register_type(participant) != ReturnCode_t::RETCODE_OK) {
        throw std::runtime_error("dds: cannot register type " + types[k].get_type_name());
      }
      registered[k] = true;
    }
    auto [it, fresh] = topics.try_emplace(name, nullptr);
    if (fresh) {
      it->second =
          participant->create_topic(name, types[k].get_type_name(), fdds::TOPIC_QOS_DEFAULT);
      if (it->second == nullptr) {
        topics.erase(it);
        throw std::runtime_error("dds: cannot create topic " + name);
      }
    }
    return it->second;
  }

  fdds::Publisher* publisher(const std::string& partition) {
    return in_partition(
        publishers, partition, participant->get_default_publisher_qos(),
        [&](const fdds::PublisherQos& qos) { return participant->create_publisher(qos); },
        "publisher");
  }

  fdds::Subscriber* subscriber(const std::string& partition) {
    return in_partition(
        subscribers, partition, participant->get_default_subscriber_qos(),
        [&](const fdds::SubscriberQos& qos) { return participant->create_subscriber(qos); },
        "subscriber");
  }

  // The publisher or subscriber of `partition`, made on first use.
  template <class Entity, class Qos, class Create>
  static Entity* in_partition(std::map<std::string, Entity*>& made, const std::string& partition,
                              Qos qos, Create create, const char* what) {
    auto [it, fresh] = made.try_emplace(partition, nullptr);
    if (!fresh) return it->second;
    // The run's partition replaces any a publisher or subscriber profile names.
    qos.partition().clear();
    if (!partition.empty()) qos.partition().push_back(partition.c_str());
    it->second = create(qos);
    if (it->second == nullptr) {
      made.erase(it);
      throw std::runtime_error(std::string("dds: cannot create a ") + what + " for partition '" +
                               partition + "'");
    }
    return it->second;
  }

  // Readers lose their listeners first so no callback runs into a half-deleted session.
  void destroy() {
    if (participant == nullptr) return;
    for (auto& r : readers) r.reader->set_listener(nullptr);
    for (auto& w : writers) w.writer->set_listener(nullptr);
    participant->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
    participant = nullptr;
  }
};

DdsSession::DdsSession(const DdsConfig& dds, const std::string& profile_file,
                       const ParticipantIdentity& who, const HubPeers* hubs,
                       const StaticPeers* told)
    : impl_(std::make_unique<Impl>()) {
  impl_->dds = dds;
  if (told != nullptr) impl_->own_static = told->own;
  for (int k = 0; k < kTopicCount; ++k) impl_->types[k].reset(make_type(static_cast<Topic>(k)));

  fdds::DomainParticipantQos qos = default_participant_qos(profile_file);
  apply_participant_qos(qos, dds, who, hubs, told);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  // No status of the mask: the directory hears of participants only (on_participant_discovery
  // is not a status), and every entity's statuses stay with its own listener or none.
  impl_->participant = factory->create_participant(static_cast<fdds::DomainId_t>(dds.domain), qos,
                                                   &impl_->directory, fdds::StatusMask::none());
  if (impl_->participant == nullptr) {
    throw std::runtime_error("dds: cannot create a participant on domain " +
                             std::to_string(dds.domain) + " with transport " + dds.transport +
                             (dds.security_dir.empty()
                                  ? " (domain must be in [0, 232])"
                                  : " and dds.security.dir " + dds.security_dir +
                                        " (Fast DDS's SECURITY errors above say why)"));
  }
  // From here on the destructor does not run if we throw: clean up by hand.
  try {
    impl_->publisher("");
    impl_->subscriber("");
  } catch (...) {
    impl_->destroy();
    throw;
  }
}

DdsSession::~DdsSession() { impl_->destroy(); }

DdsSession::EndpointId DdsSession::add_writer(Topic kind, const std::string& topic,
                                              const std::string& partition) {
  fdds::Publisher* publisher = impl_->publisher(partition);
  fdds::DataWriterQos qos = publisher->get_default_datawriter_qos();
  apply_writer_qos(qos, kind, impl_->dds);
  impl_->number(qos.endpoint(), true, kind, topic, partition);
  auto matched = std::make_unique<MatchedReaderSet>(impl_->matched);
  fdds::DataWriter* writer = publisher->create_datawriter(
      impl_->topic(kind, topic), qos, matched.get(), fdds::StatusMask::publication_matched());
  if (writer == nullptr) {
    // Under DDS Security the usual cause: the participant's permissions do not grant the topic
    // in that partition (access control refuses the writer).
    throw std::runtime_error(
        "dds: cannot create a writer on " + topic + " in partition '" + partition + "'" +
        (impl_->dds.security_dir.empty()
             ? std::string()
             : " (DDS Security: do this participant's permissions allow it?)"));
  }
  impl_->writers.push_back({writer, kind, topic, std::move(matched)});
  return static_cast<EndpointId>(impl_->writers.size() - 1);
}

DdsSession::EndpointId DdsSession::add_reader(Topic kind, const std::string& topic,
                                              SampleHandler on_sample,
                                              const std::string& partition) {
  return add_reader(
      kind, topic,
      SampleFromHandler([on_sample = std::move(on_sample)](Message&& m, const ParticipantKey&) {
        on_sample(std::move(m));
      }),
      partition);
}

namespace {

eprosima::fastrtps::rtps::GuidPrefix_t prefix_of(const ParticipantKey& key) {
  eprosima::fastrtps::rtps::GuidPrefix_t prefix;
  std::copy(key.begin(), key.end(), prefix.value);
  return prefix;
}

}  // namespace

ParticipantKey DdsSession::own_key() const {
  ParticipantKey key;
  const auto& prefix = impl_->participant->guid().guidPrefix.value;
  std::copy(std::begin(prefix), std::end(prefix), key.begin());
  return key;
}

std::optional<ParticipantClaim> DdsSession::claim_of(const ParticipantKey& participant) const {
  return impl_->directory.claim(prefix_of(participant));
}

DdsSession::EndpointId DdsSession::add_reader(Topic kind, const std::string& topic,
                                              SampleFromHandler on_sample,
                                              const std::string& partition) {
  fdds::Subscriber* subscriber = impl_->subscriber(partition);
  fdds::DataReaderQos qos = subscriber->get_default_datareader_qos();
  apply_reader_qos(qos, kind, impl_->dds);
  impl_->number(qos.endpoint(), false, kind, topic, partition);
  auto listener = std::make_unique<ReaderListener>(kind, take_function(kind), std::move(on_sample),
                                                   impl_->matched);
  // Listening to data_available and subscription_matched only; every other status goes to the
  // (absent) parent listeners.
  fdds::DataReader* reader = subscriber->create_datareader(
      impl_->topic(kind, topic), qos, listener.get(),
      fdds::StatusMask::data_available() << fdds::StatusMask::subscription_matched());
  if (reader == nullptr) throw std::runtime_error("dds: cannot create a reader on " + topic);
  impl_->readers.push_back({reader, kind, std::move(listener)});
  return static_cast<EndpointId>(impl_->readers.size() - 1);
}

std::uint32_t DdsSession::serialized_size(const Message& m) const {
  auto& type = impl_->types[m.index()];
  return std::visit(
      [&](const auto& sample) {
        return type->getSerializedSizeProvider(
            const_cast<void*>(static_cast<const void*>(&sample)))();
      },
      m);
}

void DdsSession::write(EndpointId writer, const Message& m) {
  const Writer& w = impl_->writers.at(writer);
  if (skyweave::topic_of(m) != w.kind) {
    throw std::logic_error("dds: a " + std::string(topic_name(skyweave::topic_of(m))) +
                           " sample written on " + w.topic);
  }
  const ReturnCode_t code = std::visit(
      [&](const auto& sample) {
        // Fast DDS's write takes void*; it only reads the sample.
        return w.writer->write(const_cast<void*>(static_cast<const void*>(&sample)),
                               fdds::HANDLE_NIL);
      },
      m);
  if (code != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("dds: write on " + w.topic + " failed (return code " +
                             std::to_string(code()) + ")");
  }
}

void DdsSession::on_match_change(std::function<void()> notify) {
  impl_->matched.set(std::move(notify));
}

int DdsSession::matched_readers(EndpointId writer) const {
  fdds::PublicationMatchedStatus status;
  impl_->writers.at(writer).writer->get_publication_matched_status(status);
  return status.current_count;
}

DdsSession::MatchedReaders DdsSession::matched_readers_by_run(EndpointId writer,
                                                              const std::string& run_id) const {
  const auto& own = impl_->participant->guid().guidPrefix;
  MatchedReaders counts;
  for (const auto& guid : impl_->writers.at(writer).matched->guids()) {
    const auto& prefix = guid.guidPrefix;
    if (prefix == own) {
      counts.run += 1;
      continue;
    }
    const std::optional<bool> of_run = impl_->directory.of_run(prefix, run_id);
    if (!of_run) continue;
    (*of_run ? counts.run : counts.extra) += 1;
  }
  return counts;
}

int DdsSession::matched_writers(EndpointId reader) const {
  fdds::SubscriptionMatchedStatus status;
  impl_->readers.at(reader).reader->get_subscription_matched_status(status);
  return status.current_count;
}

const std::string& DdsSession::topic_of(EndpointId writer) const {
  return impl_->writers.at(writer).topic;
}

std::vector<double> DdsSession::hop_latency_us(Topic kind) const {
  std::vector<double> all;
  for (const auto& r : impl_->readers) {
    if (r.kind != kind) continue;
    const std::vector<double> mine = r.listener->latencies_us();
    all.insert(all.end(), mine.begin(), mine.end());
  }
  return all;
}

bool DdsSession::acknowledged(EndpointId writer) const {
  return impl_->writers.at(writer).writer->wait_for_acknowledgments(
             eprosima::fastrtps::Duration_t(0, 0)) == ReturnCode_t::RETCODE_OK;
}

bool DdsSession::wait_for_acknowledgments(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  bool all = true;
  for (auto& w : impl_->writers) {
    const auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(
        until - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    const eprosima::fastrtps::Duration_t wait(
        static_cast<std::int32_t>(left.count() / 1'000'000'000),
        static_cast<std::uint32_t>(left.count() % 1'000'000'000));
    if (w.writer->wait_for_acknowledgments(wait) != ReturnCode_t::RETCODE_OK) all = false;
  }
  return all;
}

}  // namespace skyweave::dds
