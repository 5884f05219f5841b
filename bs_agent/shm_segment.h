// The shared-memory segment the BS's participant asks for (`dds.shm_segment_kb` 0 = auto,
// docs/configuration.md): room for two policy broadcasts in flight besides Fast DDS's own
// 512 KiB, in whole MiB, at most 256 MiB. A broadcast that finds the segment full is dropped and
// sent again at the next heartbeat, which at N = 8 held every sync point ~100 ms.
#pragma once

#include <algorithm>
#include <cstddef>

namespace skyweave {

// KiB for a broadcast of `policy_bytes` (BsRole::policy_broadcast_bytes); 0 (Fast DDS's own
// segment) when the BS broadcasts nothing.
inline int shm_segment_kb_for(std::size_t policy_bytes) {
  if (policy_bytes == 0) return 0;
  constexpr std::size_t kMiB = std::size_t{1} << 20;
  const std::size_t mib = (2 * policy_bytes + kMiB / 2 + kMiB - 1) / kMiB;
  return static_cast<int>(std::min<std::size_t>(mib, 256) * 1024);
}

}  // namespace skyweave
