// The journal a restarted role replays: records read back as written, and a file cut anywhere in
// its last record (what a kill during write(2) leaves) or with a corrupt last record loses that
// record only, the writer cutting it off before appending; a record is in the file once appended,
// and the zeros of a writer's mapped window are not torn; a journal replaced by one record (a
// snapshot) holds that record and what follows it, and a replacement cut short leaves the old one.
#include "common/io/journal.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <utility>
#include <vector>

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
  // An empty piece (a record with no payload) leaves the running value as it is.
  EXPECT_EQ(crc32(std::string_view{}, crc32("123456789")), 0xCBF43926U);
}

TEST(Crc32, AgreesWithTheBitwiseDefinitionOnAPolicySizedBuffer) {
  // The definition, one bit at a time (reflected polynomial 0xEDB88320), over 50,001 bytes of a
  // linear congruential sequence: a second method for the fast one.
  std::string bytes(50001, '\0');
  std::uint32_t x = 12345;
  for (char& c : bytes) {
    x = x * 1103515245U + 12345U;
    c = static_cast<char>(x >> 24);
  }
  std::uint32_t crc = 0xFFFFFFFFU;
  for (const char c : bytes) {
    crc ^= static_cast<unsigned char>(c);
    for (int k = 0; k < 8; ++k) crc = (crc & 1U) ? (crc >> 1) ^ 0xEDB88320U : crc >> 1;
  }
  EXPECT_EQ(crc32(bytes), ~crc);
  EXPECT_EQ(
      crc32(std::string_view(bytes).substr(777), crc32(std::string_view(bytes).substr(0, 777))),
      ~crc);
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

// A record is in the file as soon as append() returns (a reader sees it while the writer is
// open); until the writer goes, the file runs on in zeros to the end of its mapped window, which a
// reader skips (not torn); then the file is cut to its records.
TEST(Journal, ARecordIsInTheFileOnceAppendedAndTheWindowsZerosAreNotTorn) {
  const auto file = fresh("appended.journal");
  {
    JournalWriter w(file);
    w.append(1, "a");
    w.append(2, "bb");
    const JournalContents c = read_journal(file);
    ASSERT_EQ(c.records.size(), 2U);
    EXPECT_EQ(c.records[1].payload, "bb");
    EXPECT_EQ(c.valid_bytes, 8U + (9 + 1) + (9 + 2));
    EXPECT_EQ(c.torn_bytes, 0U);
    EXPECT_EQ(std::filesystem::file_size(file), 1U << 20);  // the window
  }
  EXPECT_EQ(std::filesystem::file_size(file), 8U + (9 + 1) + (9 + 2));
}

// Records past the first window, and one larger than a window (written past it), land in order.
TEST(Journal, RecordsGoOnAcrossWindowsAndALargerOneIsWrittenPastThem) {
  const auto file = fresh("windows.journal");
  const std::string big(3 << 20, '\x5a');  // 3 MiB: more than a window
  {
    JournalWriter w(file);
    for (int k = 0; k < 2000; ++k) w.append(2, std::string(1000, static_cast<char>('a' + k % 26)));
    w.append(3, big);
    w.append(4, "after");
  }
  const JournalContents c = read_journal(file);
  ASSERT_EQ(c.records.size(), 2002U);
  for (int k = 0; k < 2000; ++k) {
    ASSERT_EQ(c.records[k].payload, std::string(1000, static_cast<char>('a' + k % 26))) << k;
  }
  EXPECT_EQ(c.records[2000].payload, big);
  EXPECT_EQ(c.records[2001].payload, "after");
  EXPECT_EQ(c.valid_bytes, 8U + 2000 * (9 + 1000) + (9 + big.size()) + (9 + 5));
  EXPECT_EQ(std::filesystem::file_size(file), c.valid_bytes);
}

// Records of 1 kB or more are written, not mapped: inside the window (whose zeros then go on after
// them), and past its end (the file grows, and the small records after them get a new window
// from there). Every record reads back in order, with its kind, from the open file and the closed.
TEST(Journal, WrittenAndMappedRecordsInterleaveInOrderInAndPastTheWindow) {
  const auto file = fresh("mixed.journal");
  std::vector<std::pair<std::uint8_t, std::string>> records;
  for (int k = 0; k < 60; ++k) {
    // 1023 bytes are mapped, 1024 and more written; 70,000 a few times fills a window's end.
    const std::size_t size = k % 3 == 0 ? 1023 : k % 3 == 1 ? 1024 : 70000;
    records.emplace_back(static_cast<std::uint8_t>(k + 1),
                         std::string(size, static_cast<char>('a' + k % 26)));
  }
  std::uint64_t expected = 8;
  for (const auto& r : records) expected += 9 + r.second.size();
  auto check = [&](const JournalContents& c) {
    ASSERT_EQ(c.records.size(), records.size());
    for (std::size_t k = 0; k < records.size(); ++k) {
      EXPECT_EQ(c.records[k].kind, records[k].first) << k;
      EXPECT_EQ(c.records[k].payload, records[k].second) << k;
    }
    EXPECT_EQ(c.valid_bytes, expected);
    EXPECT_EQ(c.torn_bytes, 0U);
  };
  {
    JournalWriter w(file);
    for (const auto& [kind, payload] : records) w.append(kind, payload);
    EXPECT_EQ(w.bytes_written(), expected);
    check(read_journal(file));
    // 60 records of 23,684 bytes on average, 1.4 MiB: the second window is open.
    EXPECT_GT(std::filesystem::file_size(file), expected);
  }
  check(read_journal(file));
  EXPECT_EQ(std::filesystem::file_size(file), expected);
}

// A writer killed (its process ends with _exit: no destructor) leaves its records and the zeros
// of its window; the next writer cuts the zeros off and appends after the records.
TEST(Journal, AKilledWritersZerosAreCutOffByTheNextWriter) {
  const auto file = fresh("killed.journal");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    JournalWriter w(file);
    w.append(1, "first");
    w.append(2, "second");
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(std::filesystem::file_size(file), 1U << 20);
  const JournalContents c = read_journal(file);
  ASSERT_EQ(c.records.size(), 2U);
  EXPECT_EQ(c.torn_bytes, 0U);
  {
    JournalWriter w(file);
    w.append(3, "third");
  }
  const JournalContents again = read_journal(file);
  ASSERT_EQ(again.records.size(), 3U);
  EXPECT_EQ(again.records[2].payload, "third");
  EXPECT_EQ(std::filesystem::file_size(file), 8U + (9 + 5) + (9 + 6) + (9 + 5));
}

// A record torn by a kill in a window: cut short, then the window's zeros. Counted torn up to the
// size its header declares, not the zeros after it.
TEST(Journal, ATornRecordInAWindowIsCountedToItsDeclaredSize) {
  const auto file = fresh("torn_window.journal");
  {
    JournalWriter w(file);
    w.append(1, "first");
    w.append(2, "second record");
  }
  std::string bytes = bytes_of(file);
  const std::size_t keep = bytes.size() - 5;  // the last 5 bytes of "second record" lost
  bytes = bytes.substr(0, keep) + std::string(4096, '\0');
  write_bytes(file, bytes);
  const JournalContents c = read_journal(file);
  ASSERT_EQ(c.records.size(), 1U);
  EXPECT_EQ(c.torn_bytes, 9U + 13);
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
  const JournalContents c = read_journal(file);
  ASSERT_EQ(c.records.size(), 2U);
  EXPECT_EQ(c.records[0].kind, 4);
  EXPECT_EQ(c.records[0].payload, "snapshot");
  EXPECT_EQ(c.records[1].payload, "m2");
  EXPECT_EQ(c.valid_bytes, 8U + (9 + 8) + (9 + 2));
  EXPECT_EQ(c.torn_bytes, 0U);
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
