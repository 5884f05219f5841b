#include "common/transport/dds/outlets.h"

namespace skyweave::dds {

Outlets::Outlets(DdsSession& session, const std::vector<Participant>& topology,
                 const std::string& self)
    : session_(session) {
  for (int k = 0; k < kTopicCount; ++k) {
    const auto t = static_cast<Topic>(k);
    for (const Route& r : write_routes(topology, self, t)) {
      of_[k].push_back({session_.add_writer(t, topic_name(t), r.partition), r});
    }
  }
}

void Outlets::write(const Message& m) const {
  const int uav = addressee(m);
  for (const Outlet& o : of_[m.index()]) {
    if (o.route.uav == 0 || o.route.uav == uav) session_.write(o.writer, m);
  }
}

}  // namespace skyweave::dds
