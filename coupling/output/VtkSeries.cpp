#include "coupling/output/VtkSeries.h"

#include <fstream>
#include <regex>
#include <sstream>

#include "coupling/output/AtomicFile.h"

namespace ballast::coupling {

void VtkSeries::add(double time, int part, const std::string& file) {
  entries_.push_back({time, part, file});
  write();
}

void VtkSeries::truncateAfter(double time) {
  std::erase_if(entries_, [time](const Entry& e) { return e.time > time * (1.0 + 1e-12) + 1e-15; });
  write();
}

void VtkSeries::load() {
  entries_.clear();
  std::ifstream in(path_);
  const std::regex row(R"re(<DataSet timestep="([^"]+)" group="" part="(\d+)" file="([^"]+)"/>)re");
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, row)) entries_.push_back({std::stod(m[1]), std::stoi(m[2]), m[3]});
}

void VtkSeries::write() const {
  std::ostringstream s;
  s.precision(12);
  s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "  <Collection>\n";
  for (const auto& e : entries_)
    s << "    <DataSet timestep=\"" << e.time << "\" group=\"\" part=\"" << e.part << "\" file=\"" << e.file << "\"/>\n";
  s << "  </Collection>\n</VTKFile>\n";
  writeTextAtomically(path_, s.str());
}

}  // namespace ballast::coupling
