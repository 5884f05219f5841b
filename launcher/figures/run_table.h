// The CSV files of a run directory (docs/outputs.md) read back as tables of named columns, and the
// tables an experiment's figures are drawn from written out. Only what the figures need: a header
// line, comma-separated cells, no quoting (no output of ours quotes).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace skyweave {

class RunTable {
 public:
  // Throws std::runtime_error naming the file (and the line) when it cannot be read or a row has
  // another number of cells than the header.
  static RunTable read(const std::filesystem::path& file);

  std::size_t rows() const { return cells_.size(); }
  bool has(std::string_view column) const;
  // The cell as a number; an empty cell is NaN. Throws when the column is missing or the cell is
  // not a number.
  double number(std::size_t row, std::string_view column) const;
  const std::string& text(std::size_t row, std::string_view column) const;

 private:
  std::size_t index(std::string_view column) const;

  std::string file_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> cells_;
};

// A table to write: a header and rows of cells, numbers printed with fixed, locale-free formats
// so that equal inputs give byte-identical files.
class TableWriter {
 public:
  explicit TableWriter(std::vector<std::string> header) : header_(std::move(header)) {}
  // One row; throws std::logic_error when it has another number of cells than the header.
  void add(std::vector<std::string> cells);
  // Written whole to FILE.tmp and renamed, so a reader never sees half a table.
  void write(const std::filesystem::path& file) const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

// 6 significant digits; NaN and infinities as an empty cell (as the run files write "no value").
std::string cell(double value);
std::string cell(long long value);
inline std::string cell(int value) { return cell(static_cast<long long>(value)); }
inline std::string cell(std::string text) { return text; }

}  // namespace skyweave
