// An append-only file of records that a process killed at any instruction leaves usable: what a
// role of a swarm received, so that the role, restarted, rebuilds its state by replaying it
// (docs/protocol.md "Crash survival").
//
// Layout: the 8 bytes "SKYJRNL1", then records of [u32 payload length][u32 CRC-32 of kind and
// payload][u8 kind][payload], little-endian. append() copies a record into a shared mapping of
// the file's end (a window of 1 MiB, given disk space with posix_fallocate before it is mapped):
// no system call per record, which on a virtual machine costs more than the bytes it copies. A
// record of 1 kB or more goes to the file's end in one pwritev instead, where the first touch of
// each new mapped page would cost more than the call. Both land in the kernel's page cache, so
// once append() returns the record survives the death of the process, though not that of the
// machine (no fsync: a restart replays a crashed process, not a crashed host). A kill during an
// append leaves the records before it whole and at most one torn record at the end, followed by the
// zeros of the window not yet written; opening the file finds the torn record by its length or
// checksum and cuts it off with the zeros, keeping every complete record. A writer that goes away
// cuts the file to its records. A journal can also start over from one record that stands for
// everything before it (a role's snapshot): the new file is written beside the old one and renamed
// over it, so a kill at any point leaves one of the two, whole.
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
  // What followed them: a record cut short or corrupt (its declared size at most), not counting
  // zeros no record was written to (a killed writer's window).
  std::uint64_t torn_bytes = 0;
};

// CRC-32 (IEEE 802.3, the one of zlib and PNG) of `bytes`, continuing from `crc`: zlib's, which
// takes several bytes a step (some 10x faster than a byte at a time from a table on a 50 kB
// policy).
std::uint32_t crc32(std::string_view bytes, std::uint32_t crc = 0);

// Reads `file`. A missing or empty file has no records; a file that does not start with the
// header throws std::runtime_error naming it.
JournalContents read_journal(const std::filesystem::path& file);

class JournalWriter {
 public:
  // Creates `file` with its header, or opens an existing journal and cuts off a torn tail (the
  // caller has read it first with read_journal). Throws std::runtime_error naming the file.
  explicit JournalWriter(const std::filesystem::path& file);
  // Unmaps and cuts the file to its records.
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;

  // One record, in the file once this returns. Throws std::runtime_error when the disk has no
  // room for the next window (checked before it is mapped, so a full disk is an error, not a
  // SIGBUS).
  void append(std::uint8_t kind, std::string_view payload);
  // The journal becomes the header and this one record: FILE.tmp, then renamed over FILE.
  void replace(std::uint8_t kind, std::string_view payload);
  // The file's size once cut to its records: the header and the records appended.
  std::uint64_t bytes_written() const { return written_; }

 private:
  // A record of 1 kB or more: written to the file's end in one system call, not mapped.
  void write_at_end(std::uint8_t kind, std::string_view payload);
  // Maps a window from the page of the file's end that holds at least `bytes` more.
  void reserve(std::size_t bytes);
  void unmap();
  // A payload's length must fit the record's u32.
  void check_size(std::string_view payload) const;
  // Throws std::runtime_error naming the journal, `what` and errno.
  [[noreturn]] void fail(const std::string& what) const;

  int fd_ = -1;
  std::string name_;
  std::uint64_t written_ = 0;  // where the next record goes
  char* window_ = nullptr;     // the mapping of [window_start_, window_end_) of the file
  std::uint64_t window_start_ = 0;
  std::uint64_t window_end_ = 0;
};

}  // namespace skyweave
