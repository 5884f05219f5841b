// The writers of one process and which sample goes out on which (topology.h's write routes): one
// writer per topic, or for an addressed topic one per addressee's partition.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "common/transport/dds/dds_session.h"
#include "common/transport/topology.h"

namespace skyweave::dds {

class Outlets {
 public:
  struct Outlet {
    DdsSession::EndpointId writer;
    Route route;
  };

  // Creates the writers of `self`'s routes for every topic it publishes.
  Outlets(DdsSession& session, const std::vector<Participant>& topology, const std::string& self);

  bool publishes(Topic t) const { return !of_[static_cast<int>(t)].empty(); }
  const std::vector<Outlet>& of(Topic t) const { return of_[static_cast<int>(t)]; }

  // Thread-safe (DdsSession::write is). An addressed sample goes to its addressee's partition and
  // to the catch-all writer, if there is one; a sample for a UAV without a reader goes nowhere.
  void write(const Message& m) const;

 private:
  DdsSession& session_;
  std::array<std::vector<Outlet>, kTopicCount> of_;
};

}  // namespace skyweave::dds
