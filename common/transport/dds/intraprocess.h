// Switches off Fast DDS's intraprocess delivery for a scope. Two participants of one process
// otherwise hand samples over in memory, bypassing the transport; the ping-pong bench and the
// shm/udp tests need the transport itself. Process-wide (a Fast DDS setting, read when endpoints
// match): create the participants inside the scope, delete them before it ends.
#pragma once

namespace skyweave::dds {

class ScopedIntraprocessOff {
 public:
  ScopedIntraprocessOff();
  ~ScopedIntraprocessOff();
  ScopedIntraprocessOff(const ScopedIntraprocessOff&) = delete;
  ScopedIntraprocessOff& operator=(const ScopedIntraprocessOff&) = delete;

 private:
  int saved_;  // eprosima::fastrtps::IntraprocessDeliveryType
};

}  // namespace skyweave::dds
