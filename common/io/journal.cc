#include "common/io/journal.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/uio.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace skyweave {
namespace {

constexpr std::string_view kHeader = "SKYJRNL1";
constexpr std::size_t kRecordHeader = 9;  // length, checksum, kind

void put_u32_at(char* out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out[k] = static_cast<char>((v >> (8 * k)) & 0xFFU);
}

std::uint32_t get_u32(const std::string& in, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k)
    v |= static_cast<std::uint32_t>(static_cast<unsigned char>(in[at + k])) << (8 * k);
  return v;
}

std::uint32_t record_crc(std::uint8_t kind, std::string_view payload) {
  const char k = static_cast<char>(kind);
  return crc32(payload, crc32(std::string_view(&k, 1)));
}

std::string errno_text() { return std::strerror(errno); }

// The 1 MiB a writer maps of its file at a time: its pages count in the process's RSS from the
// window's start (they are populated at once), and a new window costs four system calls (some
// 500 slots of the env's at N = 16).
constexpr std::uint64_t kWindow = 1 << 20;

// From this payload size on a record goes to the file in a system call of its own instead of
// into the mapped window. The first touch of each page of a new mapping costs this VM some 4-5 us
// whether the page was populated or not (the hypervisor maps it then): 1.2-1.9 ns a byte copied,
// where a pwrite into the same page cache costs 1.4 us and 0.23 ns a byte. The two cost the same
// near 1 kB; a 50 kB policy took 85 us mapped, 12 written (bench/journal_bench.cc).
constexpr std::size_t kWrittenFrom = 1024;

// A record's [length][checksum][kind].
void encode_header_at(char* out, std::uint8_t kind, std::string_view payload) {
  put_u32_at(out, static_cast<std::uint32_t>(payload.size()));
  put_u32_at(out + 4, record_crc(kind, payload));
  out[8] = static_cast<char>(kind);
}

// One record, [length][checksum][kind][payload], into the kRecordHeader + payload bytes at `out`.
void encode_record_at(char* out, std::uint8_t kind, std::string_view payload) {
  encode_header_at(out, kind, payload);
  if (!payload.empty()) std::memcpy(out + kRecordHeader, payload.data(), payload.size());
}

// Every byte of `parts`, in order, to `fd` from offset `at`: a short write goes on from where it
// stopped. False (errno set) on an error.
template <std::size_t N>
bool write_all_at(int fd, std::array<iovec, N> parts, std::uint64_t at) {
  std::size_t first = 0;
  while (first < N) {
    const ssize_t n =
        ::pwritev(fd, parts.data() + first, static_cast<int>(N - first), static_cast<off_t>(at));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    at += static_cast<std::uint64_t>(n);
    auto done = static_cast<std::size_t>(n);
    while (first < N && done >= parts[first].iov_len) done -= parts[first++].iov_len;
    if (first < N) {
      parts[first].iov_base = static_cast<char*>(parts[first].iov_base) + done;
      parts[first].iov_len -= done;
    }
  }
  return true;
}

iovec part(std::string_view bytes) { return {const_cast<char*>(bytes.data()), bytes.size()}; }

// What follows the complete records at `at`: nothing but zeros is a window no record reached;
// else a torn record, counted up to the end it declares (the zeros after it were never written).
std::uint64_t torn_after(const std::string& data, std::size_t at) {
  const std::size_t rest = data.size() - at;
  if (std::all_of(data.begin() + static_cast<std::ptrdiff_t>(at), data.end(),
                  [](char c) { return c == 0; }))
    return 0;
  if (rest < kRecordHeader) return rest;
  return std::min<std::uint64_t>(rest, kRecordHeader + std::uint64_t{get_u32(data, at)});
}

}  // namespace

std::uint32_t crc32(std::string_view bytes, std::uint32_t crc) {
  // zlib answers a null buffer (an empty view's may be) with the initial value, not `crc`.
  if (bytes.empty()) return crc;
  return static_cast<std::uint32_t>(
      ::crc32_z(crc, reinterpret_cast<const Bytef*>(bytes.data()), bytes.size()));
}

JournalContents read_journal(const std::filesystem::path& file) {
  JournalContents out;
  std::ifstream in(file, std::ios::binary);
  if (!in) return out;
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (data.empty()) return out;
  if (data.compare(0, kHeader.size(), kHeader) != 0) {
    // A header cut short by a kill right after creation is a torn tail like any other.
    if (data.size() < kHeader.size() && kHeader.compare(0, data.size(), data) == 0) {
      out.torn_bytes = data.size();
      return out;
    }
    throw std::runtime_error(file.string() + ": not a journal (no SKYJRNL1 header)");
  }
  std::size_t at = kHeader.size();
  while (at + kRecordHeader <= data.size()) {
    const std::uint32_t length = get_u32(data, at);
    const std::uint32_t crc = get_u32(data, at + 4);
    if (length > data.size() - at - kRecordHeader) break;  // cut short
    const auto kind = static_cast<std::uint8_t>(data[at + 8]);
    const std::string_view payload(data.data() + at + kRecordHeader, length);
    if (record_crc(kind, payload) != crc) break;
    out.records.push_back({kind, std::string(payload)});
    at += kRecordHeader + length;
  }
  out.valid_bytes = at;
  out.torn_bytes = torn_after(data, at);
  return out;
}

JournalWriter::JournalWriter(const std::filesystem::path& file) : name_(file.string()) {
  const JournalContents existing = read_journal(file);
  // Read and write: a shared writable mapping needs both.
  fd_ = ::open(name_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("journal " + name_ + ": " + errno_text());
  // Nothing usable, not even the header: start over; else cut off the torn tail and the zeros.
  written_ = existing.valid_bytes;
  try {
    if (::ftruncate(fd_, static_cast<off_t>(written_)) != 0) {
      fail(written_ == 0 ? "cannot empty it" : "cannot cut off the torn tail");
    }
    if (written_ == 0) {
      reserve(kHeader.size());
      std::memcpy(window_, kHeader.data(), kHeader.size());
      written_ = kHeader.size();
    }
  } catch (...) {
    unmap();
    ::close(fd_);
    throw;
  }
}

JournalWriter::~JournalWriter() {
  unmap();
  // Only the records: a journal closed in order has no zeros after them (should the cut fail,
  // a reader skips them).
  [[maybe_unused]] const int cut = ::ftruncate(fd_, static_cast<off_t>(written_));
  ::close(fd_);
}

void JournalWriter::append(std::uint8_t kind, std::string_view payload) {
  check_size(payload);
  const std::size_t size = kRecordHeader + payload.size();
  if (payload.size() >= kWrittenFrom) return write_at_end(kind, payload);
  reserve(size);
  encode_record_at(window_ + (written_ - window_start_), kind, payload);
  written_ += size;
}

void JournalWriter::write_at_end(std::uint8_t kind, std::string_view payload) {
  // Header and payload in one pwritev at the records' end: into the page cache the window maps
  // (the mapping sees it), or past the window, where the file grows and the next reserve() maps
  // on from the record's end. A kill in the middle tears the record as a kill in a memcpy would.
  char header[kRecordHeader];
  encode_header_at(header, kind, payload);
  if (!write_all_at(fd_, std::array{part({header, kRecordHeader}), part(payload)}, written_)) {
    fail("cannot write a record of " + std::to_string(payload.size()) + " bytes");
  }
  written_ += kRecordHeader + payload.size();
}

void JournalWriter::reserve(std::size_t bytes) {
  if (window_ && written_ + bytes <= window_end_) return;
  unmap();
  const auto page = static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
  const std::uint64_t start = written_ / page * page;
  // Only records under kWrittenFrom are mapped: one fits a window from its page (pages of up to
  // 64 KiB).
  static_assert(kWrittenFrom + kRecordHeader + (64 << 10) <= kWindow);
  const std::uint64_t size = kWindow;
  // Disk space now, or a write into the mapping would find none and die of SIGBUS.
  if (const int error = ::posix_fallocate(fd_, static_cast<off_t>(start), static_cast<off_t>(size));
      error != 0) {
    errno = error;
    fail("no room for " + std::to_string(size) + " bytes");
  }
  void* map =
      ::mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, static_cast<off_t>(start));
  if (map == MAP_FAILED) fail("mmap");
  // The window's pages writable at once, in one call instead of a fault at each page's first
  // record. A kernel without it (before Linux 5.14) says EINVAL: the pages then fault as written.
  static_cast<void>(::madvise(map, size, MADV_POPULATE_WRITE));
  window_ = static_cast<char*>(map);
  window_start_ = start;
  window_end_ = start + size;
}

void JournalWriter::unmap() {
  if (window_) ::munmap(window_, window_end_ - window_start_);
  window_ = nullptr;
  window_start_ = window_end_ = 0;
}

void JournalWriter::check_size(std::string_view payload) const {
  if (payload.size() > 0xFFFFFFFFU) {
    throw std::runtime_error("journal " + name_ + ": a record of " +
                             std::to_string(payload.size()) + " bytes is too large");
  }
}

void JournalWriter::fail(const std::string& what) const {
  throw std::runtime_error("journal " + name_ + ": " + what + ": " + errno_text());
}

void JournalWriter::replace(std::uint8_t kind, std::string_view payload) {
  check_size(payload);
  const std::string tmp = name_ + ".tmp";
  const int fd = ::open(tmp.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("journal " + tmp + ": " + errno_text());
  char header[kRecordHeader];
  encode_header_at(header, kind, payload);
  try {
    // The payload from where it is: a snapshot of megabytes is not copied into a file image first.
    if (!write_all_at(fd, std::array{part(kHeader), part({header, kRecordHeader}), part(payload)},
                      0)) {
      throw std::runtime_error("journal " + tmp + ": write: " + errno_text());
    }
    if (::rename(tmp.c_str(), name_.c_str()) != 0) {
      throw std::runtime_error("journal " + tmp + ": rename over " + name_ + ": " + errno_text());
    }
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  // The renamed file is the journal now: records go on after its one record. The old file's
  // zeros went with it.
  unmap();
  ::close(fd_);
  fd_ = fd;
  written_ = kHeader.size() + kRecordHeader + payload.size();
}

}  // namespace skyweave
