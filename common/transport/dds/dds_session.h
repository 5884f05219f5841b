// One Fast DDS DomainParticipant with its publisher, subscriber, topics, writers and readers,
// speaking skyweave::Message. Owns every entity and deletes them all, participant last, in its
// destructor (so no /dev/shm/fastrtps_* segment outlives the process, exceptions included).
// Used by run_role_over_dds and by the ping-pong bench. No Fast DDS types in this header.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/io/config.h"
#include "common/transport/dds/qos.h"
#include "common/transport/message.h"
#include "common/transport/writer_binding.h"

namespace skyweave::dds {

class DdsSession {
 public:
  // Called on a Fast DDS listener thread for every valid sample taken (with its writer's
  // participant, for the second kind).
  using SampleHandler = std::function<void(Message&&)>;
  using SampleFromHandler = std::function<void(Message&&, const ParticipantKey& writer)>;
  using EndpointId = int;

  // Starts from the default participant profile of FASTRTPS_DEFAULT_PROFILES_FILE and
  // `profile_file` (profiles.h; Fast DDS's defaults without one), then applies `dds`, `who` and
  // `hubs` on top (qos.h apply_participant_qos; hubs nullptr: the profile's discovery or the
  // server's) and `told` (static endpoint discovery: every endpoint then takes the id
  // `told.own` gives it, and must be one of them; nullptr: Fast DDS's simple endpoint
  // discovery). Throws std::runtime_error naming what failed (a bad profile names its file).
  DdsSession(const DdsConfig& dds, const std::string& profile_file, const ParticipantIdentity& who,
             const HubPeers* hubs = nullptr, const StaticPeers* told = nullptr);
  ~DdsSession();
  DdsSession(const DdsSession&) = delete;
  DdsSession& operator=(const DdsSession&) = delete;

  // `kind` gives the sample type and the QoS; `topic` the DDS topic name; `partition` the DDS
  // partition of the endpoint's publisher/subscriber ("": the default partition). Under static
  // endpoint discovery `topic` must be topic_name(kind) (std::logic_error otherwise, or when
  // `told.own` has no such endpoint).
  EndpointId add_writer(Topic kind, const std::string& topic, const std::string& partition = "");
  EndpointId add_reader(Topic kind, const std::string& topic, SampleHandler on_sample,
                        const std::string& partition = "");
  EndpointId add_reader(Topic kind, const std::string& topic, SampleFromHandler on_sample,
                        const std::string& partition = "");

  // This participant, and what another one's discovery data claims (nullopt: not discovered, or
  // no claim of a run; writer_binding.h). Thread-safe.
  ParticipantKey own_key() const;
  std::optional<ParticipantClaim> claim_of(const ParticipantKey& participant) const;

  // The CDR size `m` takes on the wire (what TransportStats counts).
  std::uint32_t serialized_size(const Message& m) const;
  // Thread-safe. Throws std::runtime_error if Fast DDS refuses the sample.
  void write(EndpointId writer, const Message& m);

  // Called on a Fast DDS listener thread whenever a writer or reader of this session matched or
  // lost a peer (so that a wait for discovery needs no polling); replaces the previous one.
  // Thread-safe; may be set before or after the endpoints are added.
  void on_match_change(std::function<void()> notify);

  int matched_readers(EndpointId writer) const;
  // The readers `writer` matched, by whose they are: `run` those of participants whose user data
  // says they belong to `run_id` (this process's own readers included), `extra` those of any
  // other participant discovered (a recorder, another vendor's subscriber). A reader whose
  // participant has not been seen yet counts as neither.
  struct MatchedReaders {
    int run = 0;
    int extra = 0;
  };
  MatchedReaders matched_readers_by_run(EndpointId writer, const std::string& run_id) const;
  int matched_writers(EndpointId reader) const;
  const std::string& topic_of(EndpointId writer) const;

  // One-way latencies (µs, writer's write to this process's take, CLOCK_REALTIME on both sides)
  // of the samples the readers of `kind` took: a uniform sample of at most 4096 per reader.
  std::vector<double> hop_latency_us(Topic kind) const;

  // Whether every reader `writer` matched acknowledged every sample it wrote (no waiting).
  bool acknowledged(EndpointId writer) const;

  // Waits, at most `timeout` in total, until every matched reader acknowledged every sample.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skyweave::dds
