#include "launcher/figures/run_table.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace skyweave {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

}  // namespace

RunTable RunTable::read(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  RunTable t;
  t.file_ = file.string();
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(t.file_ + ": no header line");
  t.header_ = split(line);
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    auto cells = split(line);
    if (cells.size() != t.header_.size()) {
      throw std::runtime_error(fmt::format("{}:{}: {} cells, the header has {}", t.file_, number,
                                           cells.size(), t.header_.size()));
    }
    t.cells_.push_back(std::move(cells));
  }
  return t;
}

bool RunTable::has(std::string_view column) const {
  for (const auto& h : header_) {
    if (h == column) return true;
  }
  return false;
}

std::size_t RunTable::index(std::string_view column) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == column) return i;
  }
  throw std::runtime_error(file_ + ": no column " + std::string(column));
}

const std::string& RunTable::text(std::size_t row, std::string_view column) const {
  return cells_.at(row)[index(column)];
}

double RunTable::number(std::size_t row, std::string_view column) const {
  const std::string& s = text(row, column);
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) {
    throw std::runtime_error(
        fmt::format("{}: row {}: {}: not a number: {}", file_, row + 2, column, s));
  }
  return v;
}

void TableWriter::add(std::vector<std::string> cells) {
  if (cells.size() != header_.size()) {
    throw std::logic_error(
        fmt::format("table row of {} cells for a header of {}", cells.size(), header_.size()));
  }
  rows_.push_back(std::move(cells));
}

void TableWriter::write(const std::filesystem::path& file) const {
  std::string text;
  auto line = [&text](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) text += (i ? "," : "") + cells[i];
    text += '\n';
  };
  line(header_);
  for (const auto& r : rows_) line(r);
  std::filesystem::create_directories(file.parent_path());
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, file);
}

std::string cell(double value) {
  if (!std::isfinite(value)) return "";
  return fmt::format("{:.6g}", value);
}

std::string cell(long long value) { return std::to_string(value); }

}  // namespace skyweave
