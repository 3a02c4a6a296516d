#pragma once
// What the code derives from a scene: lattice units, relaxation-time range, Mach number, grid,
// memory and a run-time estimate. derive() refuses scenes that would be unstable with the chosen
// operator, with a suggestion; milder concerns become warnings that `ballast check` prints.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "coupling/scene/Scene.h"
#include "lbm/geometry/Geometry.h"
#include "lbm/units/UnitConverter.h"

namespace ballast::coupling {

struct Derived {
  lbm::UnitConverter units;
  lbm::FluidModel model;         // lattice units, ready for lbm::makeFluid
  std::array<int, 3> cells{};    // global grid
  double pipeRadiusCells = 0.0;
  long long steps = 0;
  double uMaxLattice = 0.0, mach = 0.0;
  double tauFloor = 0.0, tauCap = 0.0;       // power law: at the viscosity floor and cap
  double tauNewtonian = 0.0;                 // Newtonian
  double tauMin = 0.0, tauMax = 0.0;
  double gammaFloor_1_s = 0.0, gammaCap_1_s = 0.0;
  double tauLimit = 0.5;                     // smallest tau the operator is trusted at (StabilityMap.h)
  double machLimit = 0.3;                    // largest Mach the stability map ran with this operator
  double bytesPerCell = 0.0, memoryBytes = 0.0;
  // [stones]: size on the lattice, the kernel that spreads each stone, the group size.
  double stoneDiameterCells = 0.0, kernelRadiusCells = 0.0, kernelCells = 0.0;
  double stoneCount = 0.0;
  double solidFraction = 0.0;                // stones' volume / domain volume
  std::vector<std::string> warnings;
};

Derived derive(const Scene& s);
std::unique_ptr<lbm::Geometry> makeGeometry(const Scene& s, const Derived& d);

}  // namespace ballast::coupling
