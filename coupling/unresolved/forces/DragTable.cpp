#include "coupling/unresolved/forces/DragTable.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "coupling/scene/CaseReader.h"
#include "coupling/unresolved/forces/Drag.h"

namespace ballast::coupling {

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string item;
  while (std::getline(s, item, ',')) out.push_back(item);
  return out;
}
}  // namespace

DragTable DragTable::load(const std::string& path, double flowIndex) {
  std::ifstream in(path);
  if (!in) throw CaseError("drag table " + path + ": cannot be read");
  std::string line;
  if (!std::getline(in, line)) throw CaseError("drag table " + path + ": empty");
  const auto head = split(line);
  auto column = [&](const std::string& name) {
    const auto it = std::find(head.begin(), head.end(), name);
    if (it == head.end()) throw CaseError("drag table " + path + ": no column '" + name + "' (a ballast drag table has Re,n,cells_per_diameter,Cd)");
    return std::size_t(it - head.begin());
  };
  const std::size_t cRe = column("Re"), cN = column("n"), cD = column("cells_per_diameter"), cCd = column("Cd");
  struct Row { double re, n, d, cd; };
  std::vector<Row> rows;
  for (int lineNo = 2; std::getline(in, line); ++lineNo) {
    if (line.empty()) continue;
    const auto f = split(line);
    try {
      Row r{std::stod(f.at(cRe)), std::stod(f.at(cN)), std::stod(f.at(cD)), std::stod(f.at(cCd))};
      if (std::isfinite(r.re) && r.re > 0 && std::isfinite(r.cd) && r.cd > 0) rows.push_back(r);
    } catch (const std::exception&) {
      throw CaseError("drag table " + path + ", line " + std::to_string(lineNo) + ": not a number in '" + line + "'");
    }
  }
  if (rows.empty()) throw CaseError("drag table " + path + ": no row with a finite positive Re and Cd");
  // The flow index nearest the fluid's, then per Re the finest resolution.
  double nBest = rows[0].n;
  for (const Row& r : rows)
    if (std::abs(r.n - flowIndex) < std::abs(nBest - flowIndex)) nBest = r.n;
  std::map<double, Row> byRe;
  for (const Row& r : rows) {
    if (r.n != nBest) continue;
    auto [it, fresh] = byRe.emplace(r.re, r);
    if (!fresh) {
      if (r.d == it->second.d) throw CaseError("drag table " + path + ": Re " + std::to_string(r.re) + " twice at " +
                                              std::to_string(r.d) + " cells per diameter");
      if (r.d > it->second.d) it->second = r;
    }
  }
  DragTable t;
  t.n_ = nBest;
  for (const auto& [re, r] : byRe) t.re_.push_back(re), t.cd_.push_back(r.cd);
  return t;
}

double DragTable::cd(double re) const {
  const std::size_t m = re_.size();
  if (m == 1 || re <= re_.front()) return cd_.front() / paperDragCoefficient(re_.front()) * paperDragCoefficient(re);
  if (re >= re_.back()) return cd_.back() / paperDragCoefficient(re_.back()) * paperDragCoefficient(re);
  const std::size_t k = std::size_t(std::upper_bound(re_.begin(), re_.end(), re) - re_.begin());  // re_[k-1] < re < re_[k]
  const double x = (std::log(re) - std::log(re_[k - 1])) / (std::log(re_[k]) - std::log(re_[k - 1]));
  return std::exp((1.0 - x) * std::log(cd_[k - 1]) + x * std::log(cd_[k]));
}

double DragTable::beta(const LocalFluid& f, const StoneKinematics& s) const {
  const double ur = (f.velocity - s.velocity).norm();
  const double re = stoneReynolds(f, s);
  const double ratio = cd_.front() / paperDragCoefficient(re_.front());
  if (re <= 0.0) return ratio * 3.0 * M_PI * f.viscosity_Pa_s * s.diameter_m / f.eps;  // the Stokes end, scaled
  return 0.125 * M_PI * s.diameter_m * s.diameter_m * cd(re) * f.density_kg_m3 * ur;
}

}  // namespace ballast::coupling
