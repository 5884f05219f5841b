// The run directory of docs/outputs.md. Nothing in it is ever torn: whole files are written to a
// temporary name and renamed; the CSVs grow by whole blocks of complete lines, each one write()
// followed by fdatasync, so a killed run keeps every episode it finished.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace skyweave {

class RunDirectory {
 public:
  // Creates `path` (and parents). Throws std::invalid_argument when `path` exists and is not an
  // empty directory (a run never overwrites another run's results: a bad --out, like any bad
  // command line), std::runtime_error when it cannot create it.
  explicit RunDirectory(std::filesystem::path path);
  // The constructor's check alone, for a command to refuse its --out before it starts anything.
  static void require_new(const std::filesystem::path& path);
  // An existing run directory, to continue (`--resume`). Throws std::runtime_error when `path` is
  // not a directory.
  static RunDirectory reopen(std::filesystem::path path);

  const std::filesystem::path& path() const { return path_; }

  // Writes `content` to NAME through NAME.tmp + rename.
  void write_file(const std::string& name, std::string_view content) const;

  // Rewrites the CSV `name` (atomically) keeping its header and the rows whose first field, the
  // episode, is below `episode`: what a resumed run redoes goes away.
  void keep_rows_before_episode(const std::string& name, int episode) const;

  // A file that grows by whole blocks.
  class AppendFile {
   public:
    AppendFile(const std::filesystem::path& file);
    ~AppendFile();
    AppendFile(const AppendFile&) = delete;
    AppendFile& operator=(const AppendFile&) = delete;
    void append(std::string_view block);

   private:
    int fd_ = -1;
    std::string name_;
  };

 private:
  struct Existing {};
  RunDirectory(std::filesystem::path path, Existing) : path_(std::move(path)) {}
  std::filesystem::path path_;
};

}  // namespace skyweave
