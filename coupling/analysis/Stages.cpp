#include "coupling/analysis/Stages.h"

#include <cmath>
#include <stdexcept>

namespace ballast::coupling {

namespace {
struct Level {
  std::size_t first, last;  // sample indices with the same inlet velocity
};

std::string stageOf(const StoneSeries& s, const std::vector<double>& inPipe, const Level& l, const StageRules& r) {
  const std::size_t from = l.first + (l.last - l.first) / 2;  // second half of the level
  double vz = 0.0, lifted = 0.0;
  for (std::size_t k = from; k <= l.last; ++k) {
    vz += s.meanVz_m_s[k];
    lifted += inPipe[k] > 0.0 ? s.lifted[k] / inPipe[k] : 0.0;
  }
  const double n = double(l.last - from + 1);
  vz /= n, lifted /= n;
  const double delivered = s.residualMassFraction[l.first] - s.residualMassFraction[l.last];
  if (delivered > r.deliveredFraction || vz > r.v0_m_s || inPipe[l.last] <= 0.0) return "delivery";
  if (lifted < r.liftedFraction) return "jumping";
  return vz < -r.v0_m_s ? "suspension" : "uniform";
}
}  // namespace

std::vector<StageRange> classifyStages(const StoneSeries& s, const std::vector<double>& inPipe, const StageRules& r) {
  const std::size_t n = s.time_s.size();
  if (inPipe.size() != n || s.inlet_m_s.size() != n || s.meanVz_m_s.size() != n || s.lifted.size() != n ||
      s.residualMassFraction.size() != n)
    throw std::invalid_argument("stage classification: the series columns differ in length");
  std::vector<StageRange> out;
  std::size_t k = 0;
  while (k < n) {
    Level l{k, k};
    while (l.last + 1 < n && s.inlet_m_s[l.last + 1] == s.inlet_m_s[k]) ++l.last;
    if (s.inlet_m_s[k] > 0.0) {
      const std::string stage = stageOf(s, inPipe, l, r);
      if (!out.empty() && out.back().stage == stage) out.back().toInlet_m_s = s.inlet_m_s[k];
      else out.push_back({stage, s.inlet_m_s[k], s.inlet_m_s[k]});
    }
    k = l.last + 1;
  }
  return out;
}

}  // namespace ballast::coupling
