// An append-only file of records that a process killed at any instruction leaves usable: what a
// role of a swarm received, so that the role, restarted, rebuilds its state by replaying it
// (docs/protocol.md "Crash survival").
//
// Layout: the 8 bytes "SKYJRNL1", then records of [u32 payload length][u32 CRC-32 of kind and
// payload][u8 kind][payload], little-endian. Each record goes out in one write(2) on an O_APPEND
// descriptor: once append() returns, the record survives the death of the process (the page cache
// is the kernel's), though not that of the machine (no fsync: a restart replays a crashed
// process, not a crashed host). A kill during a write leaves at most one torn record at the end;
// opening the file finds it by its length or checksum and cuts it off, keeping every complete one.
// A journal can also start over from one record that stands for everything before it (a role's
// snapshot): the new file is written beside the old one and renamed over it, so a kill at any
// point leaves one of the two, whole.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace skyweave {

struct JournalRecord {
  std::uint8_t kind = 0;
  std::string payload;
};

struct JournalContents {
  std::vector<JournalRecord> records;  // every complete record, in order
  std::uint64_t valid_bytes = 0;       // the header and those records
  std::uint64_t torn_bytes = 0;        // what followed them: a record cut short or corrupt
};

// CRC-32 (IEEE 802.3, the one of zlib and PNG) of `bytes`, continuing from `crc`.
std::uint32_t crc32(std::string_view bytes, std::uint32_t crc = 0);

// Reads `file`. A missing or empty file has no records; a file that does not start with the
// header throws std::runtime_error naming it.
JournalContents read_journal(const std::filesystem::path& file);

class JournalWriter {
 public:
  // Creates `file` with its header, or opens an existing journal and cuts off a torn tail (the
  // caller has read it first with read_journal). Throws std::runtime_error naming the file.
  explicit JournalWriter(const std::filesystem::path& file);
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;

  // One record, in one write(2). Throws std::runtime_error on a short write (disk full).
  void append(std::uint8_t kind, std::string_view payload);
  // The journal becomes the header and this one record: FILE.tmp, then renamed over FILE.
  void replace(std::uint8_t kind, std::string_view payload);
  // The file's size: the header and the records written.
  std::uint64_t bytes_written() const { return bytes_; }

 private:
  void write_record(int fd, std::uint8_t kind, std::string_view payload);

  int fd_ = -1;
  std::string name_;
  std::string buffer_;  // header + payload of the record being written, reused
  std::uint64_t bytes_ = 0;
};

}  // namespace skyweave
