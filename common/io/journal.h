// An append-only file of records that a process killed at any instruction leaves usable: what a
// role of a swarm received, so that the role, restarted, rebuilds its state by replaying it
// (docs/protocol.md "Crash survival").
//
// Layout: the 8 bytes "SKYJRNL1", then records of [u32 payload length][u32 CRC-32 of kind and
// payload][u8 kind][payload], little-endian. append() keeps a record in memory; flush() writes
// every record kept in one write(2) on an O_APPEND descriptor (a system call costs more than the
// bytes it copies, and a role journals many events for each one whose outputs must not go out
// before them). Once flush() returns, the records survive the death of the process (the page cache
// is the kernel's), though not that of the machine (no fsync: a restart replays a crashed
// process, not a crashed host); what a death loses is the records appended since the last flush.
// A kill during a write leaves what came before whole and at most one torn record at the end;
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
  // Flushes what is kept (a failed write loses those records: a destructor does not throw).
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;

  // One record, kept until the next flush().
  void append(std::uint8_t kind, std::string_view payload);
  // Writes the records kept, in one write(2). Throws std::runtime_error on a failed write (disk
  // full).
  void flush();
  // The journal becomes the header and this one record, which stands for everything before it
  // (the records kept are dropped unwritten): FILE.tmp, then renamed over FILE.
  void replace(std::uint8_t kind, std::string_view payload);
  // Records appended and not yet flushed.
  std::size_t pending() const { return pending_records_; }
  // The journal's size once flushed: the header and every record appended.
  std::uint64_t bytes_written() const { return written_ + pending_.size(); }

 private:
  void encode_record(std::string& out, std::uint8_t kind, std::string_view payload) const;
  void write_all(int fd, const std::string& bytes, const std::string& name) const;

  int fd_ = -1;
  std::string name_;
  std::string pending_;  // the records kept, encoded; reused
  std::size_t pending_records_ = 0;
  std::uint64_t written_ = 0;  // the file's size
};

}  // namespace skyweave
