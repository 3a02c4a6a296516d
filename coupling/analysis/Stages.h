#pragma once
// The four stages of a group's pick-up (paper Sec. 4, Figs. 7-9: jumping, suspension, uniform,
// delivery), classified per inlet-velocity level of a staircase run (Eq. 14) from the samples in
// the second half of each level (the first half is the transient of the step):
//   delivery    more than `deliveredFraction` of the inserted mass leaves during the level, or
//               the mean axial stone velocity is above +v0 ("the upward motion is visible"), or
//               no stone is left in the pipe at the level's end (the group has been delivered);
//   jumping     fewer than `liftedFraction` of the stones are lifted ("ascending and descending
//               alternately, no visible movement trend");
//   suspension  lifted, mean axial velocity below -v0 ("lifted, then an apparent downward
//               movement");
//   uniform     lifted, |mean axial velocity| <= v0 ("the force equilibrium state").
// Consecutive levels with the same stage are merged into inlet-velocity ranges.
#include <string>
#include <vector>

#include "coupling/analysis/PickUp.h"

namespace ballast::coupling {

struct StageRules {
  double v0_m_s = 0.02;
  double liftedFraction = 0.2;
  double deliveredFraction = 0.05;
};

struct StageRange {
  std::string stage;  // "jumping", "suspension", "uniform", "delivery"
  double fromInlet_m_s, toInlet_m_s;
};

// The series needs inPipe (stones in the pipe) besides the columns of StoneSeries.
std::vector<StageRange> classifyStages(const StoneSeries& s, const std::vector<double>& inPipe,
                                       const StageRules& rules = {});

}  // namespace ballast::coupling
