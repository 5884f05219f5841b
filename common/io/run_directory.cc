#include "common/io/run_directory.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace skyweave {
namespace {

std::runtime_error io_error(const std::string& what, const std::string& name) {
  return std::runtime_error(what + " " + name + ": " + std::strerror(errno));
}

void write_all(int fd, std::string_view data, const std::string& name) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw io_error("cannot write", name);
    }
    data.remove_prefix(static_cast<std::size_t>(n));
  }
}

}  // namespace

void RunDirectory::require_new(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(path, ec) && (!fs::is_directory(path, ec) || !fs::is_empty(path, ec))) {
    throw std::invalid_argument("output directory " + path.string() +
                                " exists and is not empty; choose another --out");
  }
}

RunDirectory::RunDirectory(std::filesystem::path path) : path_(std::move(path)) {
  namespace fs = std::filesystem;
  require_new(path_);
  std::error_code ec;
  if (!fs::exists(path_, ec) && !fs::create_directories(path_, ec)) {
    throw std::runtime_error("cannot create output directory " + path_.string() + ": " +
                             ec.message());
  }
}

RunDirectory RunDirectory::reopen(std::filesystem::path path) {
  std::error_code ec;
  if (!std::filesystem::is_directory(path, ec)) {
    throw std::runtime_error("run directory " + path.string() + " does not exist");
  }
  return RunDirectory(std::move(path), Existing{});
}

void RunDirectory::keep_rows_before_episode(const std::string& name, int episode) const {
  std::ifstream in(path_ / name);
  if (!in) throw std::runtime_error("cannot read " + (path_ / name).string());
  std::string line, kept;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    // A torn last line (a crash mid-write never leaves one, but a copy might) is dropped too.
    const bool keep = header || (std::atoi(line.c_str()) < episode && in.good());
    if (keep) kept += line + "\n";
    header = false;
  }
  write_file(name, kept);
}

void RunDirectory::write_file(const std::string& name, std::string_view content) const {
  const std::string final_name = (path_ / name).string();
  const std::string tmp_name = final_name + ".tmp";
  const int fd = ::open(tmp_name.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw io_error("cannot create", tmp_name);
  try {
    write_all(fd, content, tmp_name);
    if (::fdatasync(fd) != 0) throw io_error("cannot sync", tmp_name);
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
  if (std::rename(tmp_name.c_str(), final_name.c_str()) != 0) {
    throw io_error("cannot rename to", final_name);
  }
}

RunDirectory::AppendFile::AppendFile(const std::filesystem::path& file) : name_(file.string()) {
  fd_ = ::open(name_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw io_error("cannot open", name_);
}

RunDirectory::AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

void RunDirectory::AppendFile::append(std::string_view block) {
  write_all(fd_, block, name_);
  if (::fdatasync(fd_) != 0) throw io_error("cannot sync", name_);
}

}  // namespace skyweave
