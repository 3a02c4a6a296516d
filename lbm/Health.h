#pragma once
// When a run is lost, and how to say so: the limits every driver checks the fluid against
// (Fluid::findInstability) and the words for a cell that left them.
#include <sstream>
#include <string>

#include "lbm/Fluid.h"

namespace ballast::lbm {

// Lattice units: a density outside [0.5, 2] or |u| > 0.5 (Mach 0.87) means the run is lost.
struct HealthLimits {
  double rhoMin = 0.5, rhoMax = 2.0, uMax = 0.5;
};

inline std::optional<Instability> findInstability(const Fluid& fluid, const HealthLimits& h = {}) {
  return fluid.findInstability(h.rhoMin, h.rhoMax, h.uMax);
}

// "density = 3.1 (lattice units; allowed [0.5, 2]) in cell (x, y, z)", global cell indices.
inline std::string describe(const Instability& bad, const HealthLimits& h = {}) {
  std::ostringstream s;
  s << bad.quantity << " = " << bad.value << " (lattice units; allowed ";
  if (bad.quantity == "density") s << '[' << h.rhoMin << ", " << h.rhoMax << ']';
  else s << "<= " << h.uMax;
  s << ") in cell (" << bad.cell[0] << ", " << bad.cell[1] << ", " << bad.cell[2] << ")";
  return s.str();
}

}  // namespace ballast::lbm
