#pragma once
// Pick-up velocity from a run's time series (both routes; the paper's criteria, Sec. 3-4):
//   single stone: "static, then upward motion, then a dynamic force balance". Detected as the
//     inlet velocity at the first sample where a stone's centre is one lift height (default one
//     diameter) above the settled bed's top centre while moving up (stones_lifted >= 1) -- a stone
//     that got there is carried, not rocking in place. Also reported: the onset, the inlet
//     velocity when the mean axial stone velocity first exceeds `onsetSpeed` and stays above it
//     for `onsetHold` seconds.
//   group: "lifted, distributed along the pipe, and more than 80 % of the mass transported out".
//     Detected as the inlet velocity at the first sample whose residual mass fraction is below
//     1 - 0.8.
// Rules and thresholds are unit-tested on synthetic series (tests/coupling/analysis/).
#include <optional>
#include <string>
#include <vector>

namespace ballast::coupling {

struct StoneSeries {
  std::vector<double> time_s, inlet_m_s, residualMassFraction, meanVz_m_s, lifted;
};

struct PickUpRules {
  double onsetSpeed_m_s = 0.02;   // mean axial stone velocity that counts as moving up
  double onsetHold_s = 0.1;       // ... for this long
  double transportedFraction = 0.8;  // group: share of the mass that must have left
};

struct PickUpEvent {
  double time_s;
  double inlet_m_s;
};

struct PickUp {
  std::optional<PickUpEvent> onset;      // first sustained upward motion
  std::optional<PickUpEvent> lifted;     // single-stone criterion
  std::optional<PickUpEvent> transported;  // group criterion
};

PickUp detectPickUp(const StoneSeries& s, const PickUpRules& rules = {});

// The event that is a scene's pick-up (a single stone: lifted; a group: transported), and its name.
inline const std::optional<PickUpEvent>& pickUpOf(const PickUp& p, bool singleStone) {
  return singleStone ? p.lifted : p.transported;
}
inline const char* pickUpName(bool singleStone) {
  return singleStone ? "single-stone pick-up" : "group pick-up (80 % out)";
}

}  // namespace ballast::coupling
