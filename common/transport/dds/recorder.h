// A recorder: a participant outside the run that reads every sample of the run's topics, in every
// partition, and hands each over as JSON built from the types' XTypes type objects (fastddsgen
// -typeobject) through Fast DDS dynamic types, not from the generated C++ classes: a field added
// to the IDL shows up without a change here. `skyweave record` writes them to a file
// (docs/commands.md). With `dds.extra_readers: 1` the run waits for it before the first slot, so
// nothing is written before it matched (docs/protocol.md, "Extra readers"). No Fast DDS types in
// this header.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "common/io/config.h"
#include "common/transport/message.h"

namespace skyweave::dds {

struct RecorderOptions {
  // The run's domain and transport; discovery "hubs" joins the run's hubs from outside
  // (hub_discovery.h outside_hub_peers), anything else is the profile's or simple discovery, or
  // the run's discovery server.
  DdsConfig dds;
  std::string profile_file;  // Fast DDS XML profiles (--dds-profile); empty = none
  std::string run_id;        // samples of another run are counted, not handed over
  int run_participants = 0;  // hubs: how many participants the run has (ids 0 .. n-1)
};

struct RecordedSample {
  Topic topic;
  std::int64_t source_ns = 0;  // the writer's timestamp (CLOCK_REALTIME)
  // Every field of the IDL type by name, in IDL order: integers as integers, float and double as
  // numbers (a non-finite value as null), enums by name, strings, nested structs as objects,
  // sequences as arrays.
  nlohmann::ordered_json data;
};

class Recorder {
 public:
  // Called on Fast DDS listener threads, one sample at a time (never concurrently).
  using Sink = std::function<void(RecordedSample&&)>;

  // Joins the domain as participant "skyweave recorder RUN" (user data "recorder_of=RUN": not
  // one of the run's processes, so the run counts it as an extra reader). Throws
  // std::runtime_error naming what failed.
  Recorder(const RecorderOptions& options, Sink sink);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Writers of any run matched by the readers, in all.
  int matched_writers() const;
  // Samples whose run_id was not the run's (another run on the domain).
  std::uint64_t other_run_samples() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skyweave::dds
