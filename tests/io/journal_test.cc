// The journal a restarted role replays: records read back as written, and a file cut anywhere in
// its last record (what a kill during write(2) leaves) or with a corrupt last record loses that
// record only, the writer cutting it off before appending; appended records reach the file at a
// flush; a journal replaced by one record (a snapshot) holds that record and what follows it, and
// a replacement cut short leaves the old one.
#include "common/io/journal.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace skyweave {
namespace {

std::filesystem::path fresh(const std::string& name) {
  const std::filesystem::path file = std::filesystem::path(testing::TempDir()) / name;
  std::filesystem::remove(file);
  return file;
}

std::string bytes_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

TEST(Crc32, MatchesTheStandardCheckValue) {
  // The catalogued check value of CRC-32/ISO-HDLC over the ASCII digits 1..9.
  EXPECT_EQ(crc32("123456789"), 0xCBF43926U);
  EXPECT_EQ(crc32(""), 0U);
  // Continuing over a split gives the same as at once.
  EXPECT_EQ(crc32("56789", crc32("1234")), 0xCBF43926U);
}

TEST(Journal, RecordsReadBackAsWrittenWithTheirSize) {
  const auto file = fresh("records.journal");
  {
    JournalWriter w(file);
    w.append(1, "");
    w.append(2, "observation");
    w.append(255, std::string(70000, '\x7f'));
    // Header 8, then 9 bytes per record plus its payload.
    EXPECT_EQ(w.bytes_written(), 8U + 9 + (9 + 11) + (9 + 70000));
  }
  const JournalContents c = read_journal(file);
  ASSERT_EQ(c.records.size(), 3U);
  EXPECT_EQ(c.records[0].kind, 1);
  EXPECT_EQ(c.records[0].payload, "");
  EXPECT_EQ(c.records[1].kind, 2);
  EXPECT_EQ(c.records[1].payload, "observation");
  EXPECT_EQ(c.records[2].kind, 255);
  EXPECT_EQ(c.records[2].payload, std::string(70000, '\x7f'));
  EXPECT_EQ(c.valid_bytes, std::filesystem::file_size(file));
  EXPECT_EQ(c.torn_bytes, 0U);
  // Reopened, the writer continues after the last record.
  {
    JournalWriter w(file);
    w.append(3, "more");
  }
  ASSERT_EQ(read_journal(file).records.size(), 4U);
  EXPECT_EQ(read_journal(file).records[3].payload, "more");
}

// Appended records reach the file at a flush (or when the writer goes), all of them, in order;
// a replacement drops the ones not yet written, as its one record stands for them.
TEST(Journal, AppendedRecordsReachTheFileAtTheNextFlush) {
  const auto file = fresh("flushed.journal");
  {
    JournalWriter w(file);
    w.append(1, "a");
    w.append(2, "bb");
    EXPECT_EQ(w.pending(), 2U);
    EXPECT_EQ(std::filesystem::file_size(file), 8U);  // the header only
    w.flush();
    EXPECT_EQ(std::filesystem::file_size(file), 8U + (9 + 1) + (9 + 2));
    w.append(3, "ccc");
    w.append(4, "dddd");
    w.replace(5, "s");
    EXPECT_EQ(w.pending(), 0U);
    EXPECT_EQ(w.bytes_written(), 8U + 9 + 1);
    w.append(6, "after");
  }
  const JournalContents c = read_journal(file);
  ASSERT_EQ(c.records.size(), 2U);
  EXPECT_EQ(c.records[0].kind, 5);
  EXPECT_EQ(c.records[1].payload, "after");
  EXPECT_EQ(c.valid_bytes, 8U + (9 + 1) + (9 + 5));
}

TEST(Journal, ATornLastRecordIsDroppedAtEveryCutAndTheRestKept) {
  const auto file = fresh("torn.journal");
  {
    JournalWriter w(file);
    w.append(1, "first");
    w.append(2, "second record");
  }
  const std::string whole = bytes_of(file);
  const std::size_t last = 9 + 13;  // the second record: header and "second record"
  for (std::size_t cut = 1; cut <= last; ++cut) {
    write_bytes(file, whole.substr(0, whole.size() - cut));
    const JournalContents c = read_journal(file);
    ASSERT_EQ(c.records.size(), 1U) << "cut " << cut;
    EXPECT_EQ(c.records[0].payload, "first");
    EXPECT_EQ(c.valid_bytes, whole.size() - last);
    EXPECT_EQ(c.torn_bytes, last - cut);
    {
      JournalWriter w(file);  // cuts the torn tail off, then appends after "first"
      w.append(7, "after");
    }
    const JournalContents again = read_journal(file);
    ASSERT_EQ(again.records.size(), 2U) << "cut " << cut;
    EXPECT_EQ(again.records[1].kind, 7);
    EXPECT_EQ(again.records[1].payload, "after");
    EXPECT_EQ(again.torn_bytes, 0U);
  }
}

TEST(Journal, ACorruptLastRecordFailsItsChecksumAndIsDropped) {
  const auto file = fresh("corrupt.journal");
  {
    JournalWriter w(file);
    w.append(1, "first");
    w.append(2, "second");
  }
  std::string bytes = bytes_of(file);
  bytes.back() ^= 0x01;  // one bit of "second"
  write_bytes(file, bytes);
  const JournalContents c = read_journal(file);
  ASSERT_EQ(c.records.size(), 1U);
  EXPECT_EQ(c.torn_bytes, 9U + 6);
}

TEST(Journal, AMissingFileIsEmptyAndAForeignFileIsRefusedByName) {
  const auto missing = fresh("missing.journal");
  EXPECT_TRUE(read_journal(missing).records.empty());
  // A header cut short: nothing to keep, the writer starts the file over.
  const auto short_header = fresh("short.journal");
  write_bytes(short_header, "SKYJ");
  EXPECT_EQ(read_journal(short_header).torn_bytes, 4U);
  { JournalWriter w(short_header); }
  EXPECT_EQ(bytes_of(short_header), "SKYJRNL1");
  const auto foreign = fresh("foreign.journal");
  write_bytes(foreign, "episode,slot\n0,1\n");
  try {
    read_journal(foreign);
    FAIL() << "a CSV read as a journal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("foreign.journal"), std::string::npos) << e.what();
  }
}

TEST(Journal, AReplacedJournalHoldsItsOneRecordAndWhatFollows) {
  const auto file = fresh("replaced.journal");
  JournalWriter w(file);
  w.append(1, "start");
  w.append(2, "m1");
  w.replace(4, "snapshot");
  EXPECT_EQ(w.bytes_written(), 8U + 9 + 8);
  w.append(2, "m2");
  // m2 waits for the next flush.
  EXPECT_EQ(read_journal(file).records.size(), 1U);
  EXPECT_EQ(w.pending(), 1U);
  w.flush();
  EXPECT_EQ(w.pending(), 0U);
  const JournalContents c = read_journal(file);
  ASSERT_EQ(c.records.size(), 2U);
  EXPECT_EQ(c.records[0].kind, 4);
  EXPECT_EQ(c.records[0].payload, "snapshot");
  EXPECT_EQ(c.records[1].payload, "m2");
  EXPECT_EQ(c.valid_bytes, std::filesystem::file_size(file));
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".tmp"));
}

TEST(Journal, AReplacementKilledBeforeItsRenameLeavesTheOldJournalWhole) {
  const auto file = fresh("unreplaced.journal");
  {
    JournalWriter w(file);
    w.append(1, "start");
    w.append(2, "m1");
  }
  const std::string old = bytes_of(file);
  // What a kill during the replacement leaves: a torn FILE.tmp beside the journal.
  write_bytes(file.string() + ".tmp", "SKYJRNL1\x05\0\0");
  ASSERT_EQ(read_journal(file).records.size(), 2U);
  JournalWriter w(file);
  EXPECT_EQ(bytes_of(file), old);
  // The next replacement writes over the stale FILE.tmp.
  w.replace(4, "s");
  ASSERT_EQ(read_journal(file).records.size(), 1U);
  EXPECT_EQ(read_journal(file).records[0].payload, "s");
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".tmp"));
}

}  // namespace
}  // namespace skyweave
