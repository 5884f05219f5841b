// A DDS domain held by this launcher for as long as its swarm runs: an advisory lock file per
// domain (flock, released by the kernel when the process ends, kill -9 included), so that swarms
// started at the same instant on one host (an experiment's jobs) never pick the same domain
// between checking its ports and binding them. Shared with the swarm's children
// (share_with_children), it is held until the last process of the run is gone: after a kill -9
// of the launcher its children still hold their ports while they end.
#pragma once

#include <optional>

namespace skyweave {

class DomainLock {
 public:
  // Takes the domain's lock without waiting; none when another process holds it (or the lock
  // file cannot be made, in which case the ports check alone decides).
  static std::optional<DomainLock> try_take(int domain);

  DomainLock(DomainLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  DomainLock& operator=(DomainLock&&) = delete;
  DomainLock(const DomainLock&) = delete;
  ~DomainLock();

  // The processes this one starts from now on keep the lock open (and so held) across exec.
  void share_with_children() const;

 private:
  explicit DomainLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace skyweave
