#include "launcher/domain_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace skyweave {

std::optional<DomainLock> DomainLock::try_take(int domain) {
  std::error_code ec;
  const std::filesystem::path dir = std::filesystem::temp_directory_path(ec);
  if (ec) return std::nullopt;
  const std::string file = (dir / ("skyweave-dds-domain-" + std::to_string(domain) + ".lock"));
  // World-writable, so that launchers of different users share the lock.
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) return std::nullopt;
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return std::nullopt;
  }
  return DomainLock(fd);
}

void DomainLock::share_with_children() const {
  // A flock belongs to the open file: it lasts while any process has the descriptor open.
  if (fd_ >= 0) ::fcntl(fd_, F_SETFD, 0);
}

DomainLock::~DomainLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace skyweave
