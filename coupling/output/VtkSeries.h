#pragma once
// A ParaView .pvd collection: one entry per (time, part, file). Part 0 is the fluid (.vti), part 1
// the particles (.vtp), so ParaView opens both as one time series. The .pvd is rewritten
// atomically after every added step.
#include <filesystem>
#include <string>
#include <vector>

namespace ballast::coupling {

class VtkSeries {
 public:
  explicit VtkSeries(std::filesystem::path pvdPath) : path_(std::move(pvdPath)) {}
  void add(double time, int part, const std::string& relativeFile);
  // Drops entries after `time` (restart) and rewrites the .pvd.
  void truncateAfter(double time);
  // Reads an existing .pvd written by this class (restart).
  void load();
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    double time;
    int part;
    std::string file;
  };
  void write() const;
  std::filesystem::path path_;
  std::vector<Entry> entries_;
};

}  // namespace ballast::coupling
