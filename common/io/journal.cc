#include "common/io/journal.h"

#include <fcntl.h>
#include <unistd.h>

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

constexpr std::array<std::uint32_t, 256> crc_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1U) ? 0xEDB88320U ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  return table;
}
constexpr auto kCrcTable = crc_table();

void put_u32(std::string& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xFFU));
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

}  // namespace

std::uint32_t crc32(std::string_view bytes, std::uint32_t crc) {
  crc = ~crc;
  for (const char ch : bytes)
    crc = kCrcTable[(crc ^ static_cast<unsigned char>(ch)) & 0xFFU] ^ (crc >> 8);
  return ~crc;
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
  out.torn_bytes = data.size() - at;
  return out;
}

JournalWriter::JournalWriter(const std::filesystem::path& file) : name_(file.string()) {
  const JournalContents existing = read_journal(file);
  fd_ = ::open(name_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("journal " + name_ + ": " + errno_text());
  if (existing.valid_bytes == 0) {
    // Nothing usable, not even the header: start over.
    if (::ftruncate(fd_, 0) != 0 ||
        ::write(fd_, kHeader.data(), kHeader.size()) != static_cast<ssize_t>(kHeader.size())) {
      const std::string error = errno_text();
      ::close(fd_);
      throw std::runtime_error("journal " + name_ + ": " + error);
    }
    written_ = kHeader.size();
  } else {
    if (::ftruncate(fd_, static_cast<off_t>(existing.valid_bytes)) != 0) {
      const std::string error = errno_text();
      ::close(fd_);
      throw std::runtime_error("journal " + name_ + ": cannot cut off the torn tail: " + error);
    }
    written_ = existing.valid_bytes;
  }
}

JournalWriter::~JournalWriter() {
  try {
    flush();
  } catch (const std::runtime_error&) {
  }
  if (fd_ >= 0) ::close(fd_);
}

void JournalWriter::append(std::uint8_t kind, std::string_view payload) {
  encode_record(pending_, kind, payload);
  ++pending_records_;
}

void JournalWriter::flush() {
  if (pending_.empty()) return;
  write_all(fd_, pending_, name_);
  written_ += pending_.size();
  pending_.clear();
  pending_records_ = 0;
}

void JournalWriter::replace(std::uint8_t kind, std::string_view payload) {
  const std::string tmp = name_ + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("journal " + tmp + ": " + errno_text());
  std::string file(kHeader);
  encode_record(file, kind, payload);
  try {
    write_all(fd, file, tmp);
    if (::rename(tmp.c_str(), name_.c_str()) != 0) {
      throw std::runtime_error("journal " + tmp + ": rename over " + name_ + ": " + errno_text());
    }
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  // The renamed file is the journal now; its descriptor appends to it.
  ::close(fd_);
  fd_ = fd;
  written_ = file.size();
  pending_.clear();
  pending_records_ = 0;
}

void JournalWriter::encode_record(std::string& out, std::uint8_t kind,
                                  std::string_view payload) const {
  if (payload.size() > 0xFFFFFFFFU)
    throw std::runtime_error("journal " + name_ + ": record too large");
  put_u32(out, static_cast<std::uint32_t>(payload.size()));
  put_u32(out, record_crc(kind, payload));
  out.push_back(static_cast<char>(kind));
  out.append(payload);
}

void JournalWriter::write_all(int fd, const std::string& bytes, const std::string& name) const {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("journal " + name + ": write: " + errno_text());
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace skyweave
