#include "coupling/output/SeriesTable.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "coupling/output/AtomicFile.h"

namespace ballast::coupling {

void SeriesTable::add(std::vector<double> row) {
  if (row.size() != columns_.size()) throw std::logic_error("series row has the wrong number of columns");
  rows_.push_back(std::move(row));
}

void SeriesTable::flush(const std::filesystem::path& path) const {
  std::string s;
  for (std::size_t c = 0; c < columns_.size(); ++c) s += (c ? "," : "") + columns_[c];
  s += '\n';
  char buf[32];
  for (const auto& r : rows_) {
    for (std::size_t c = 0; c < r.size(); ++c) {
      std::snprintf(buf, sizeof buf, "%.17g", r[c]);
      if (c) s += ',';
      s += buf;
    }
    s += '\n';
  }
  writeTextAtomically(path, s);
}

void SeriesTable::load(const std::filesystem::path& path, std::size_t rows) {
  rows_.clear();
  std::ifstream in(path);
  if (!in) throw OutputError("cannot read " + path.string() + " to restart");
  std::string line;
  std::getline(in, line);  // header
  while (rows_.size() < rows && std::getline(in, line)) {
    std::vector<double> r;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) r.push_back(std::stod(cell));
    add(std::move(r));
  }
  if (rows_.size() != rows)
    throw OutputError(path.string() + " has " + std::to_string(rows_.size()) + " rows, the checkpoint expects " +
                      std::to_string(rows));
}

std::vector<double> SeriesTable::column(const std::string& name) const {
  const auto it = std::find(columns_.begin(), columns_.end(), name);
  std::vector<double> v;
  if (it == columns_.end()) return v;
  const std::size_t k = std::size_t(it - columns_.begin());
  for (const auto& r : rows_) v.push_back(r[k]);
  return v;
}

}  // namespace ballast::coupling
