#include "lbm/inlet/InletLaw.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ballast::lbm {

double InletLaw::operator()(double t) const {
  switch (kind) {
    case Kind::Constant: return velocity;
    case Kind::Ramp: return t <= rampStart ? 0.0 : std::min(rampMax, rampRate * (t - rampStart));
    case Kind::Staircase: return stepSize * std::floor((t + stepOffset) / stepPeriod);
    case Kind::Table: {
      if (tableTime.empty()) return 0.0;
      if (t <= tableTime.front()) return tableVelocity.front();
      if (t >= tableTime.back()) return tableVelocity.back();
      const auto it = std::upper_bound(tableTime.begin(), tableTime.end(), t);
      const std::size_t k = std::size_t(it - tableTime.begin());
      const double s = (t - tableTime[k - 1]) / (tableTime[k] - tableTime[k - 1]);
      return tableVelocity[k - 1] + s * (tableVelocity[k] - tableVelocity[k - 1]);
    }
  }
  return 0.0;
}

double InletLaw::maximum(double tEnd) const {
  if (kind == Kind::Table) {
    double m = (*this)(tEnd);
    for (std::size_t k = 0; k < tableTime.size(); ++k)
      if (tableTime[k] <= tEnd) m = std::max(m, tableVelocity[k]);
    return m;
  }
  return std::max((*this)(0.0), (*this)(tEnd));
}

std::string InletLaw::describe() const {
  std::ostringstream s;
  switch (kind) {
    case Kind::Constant: s << "constant " << velocity << " m/s"; break;
    case Kind::Ramp:
      s << "ramp (Eq. 13): 0 until " << rampStart << " s, then " << rampRate << " m/s^2";
      if (std::isfinite(rampMax)) s << ", held at " << rampMax << " m/s";
      break;
    case Kind::Staircase:
      s << "staircase (Eq. 14): " << stepSize << " m/s * floor((t + " << stepOffset << " s) / " << stepPeriod << " s)";
      break;
    case Kind::Table: s << "table of " << tableTime.size() << " rows"; break;
  }
  return s.str();
}

void loadInletTable(const std::string& path, InletLaw& law) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("inlet.table_csv = \"" + path + "\": cannot open the file");
  law.tableTime.clear();
  law.tableVelocity.clear();
  std::string line;
  for (int lineNo = 1; std::getline(in, line); ++lineNo) {
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    double t, u;
    if (!(row >> t >> u)) {
      if (lineNo == 1) continue;  // header
      throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": expected two numbers 'time_s,velocity_m_s'");
    }
    if (!std::isfinite(t) || !std::isfinite(u))
      throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": non-finite value");
    if (!law.tableTime.empty() && t <= law.tableTime.back())
      throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": time must increase, got " + std::to_string(t));
    law.tableTime.push_back(t);
    law.tableVelocity.push_back(u);
  }
  if (law.tableTime.empty()) throw std::runtime_error(path + ": no (time, velocity) rows");
  law.kind = InletLaw::Kind::Table;
}

}  // namespace ballast::lbm
