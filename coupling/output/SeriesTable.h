#pragma once
// The time series of a run (series.csv): named columns, one row per sampled step, kept in memory
// and rewritten atomically on flush, so the file on disk is always complete.
#include <filesystem>
#include <string>
#include <vector>

namespace ballast::coupling {

class SeriesTable {
 public:
  explicit SeriesTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}
  void add(std::vector<double> row);
  void flush(const std::filesystem::path& path) const;
  // Reads a file written by flush and keeps its first `rows` rows (restart).
  void load(const std::filesystem::path& path, std::size_t rows);
  std::size_t rows() const { return rows_.size(); }
  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<double>& row(std::size_t k) const { return rows_[k]; }
  // Every row's value of the named column; empty when there is no such column.
  std::vector<double> column(const std::string& name) const;

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace ballast::coupling
