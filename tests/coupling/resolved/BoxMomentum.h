#pragma once
// Total z momentum of the fluid cells of a block, sum rho u_z with u as the kernel defines it
// (half-force shift), and optionally their count: the box average gives the superficial velocity.
#include <cstddef>

#include "lbm/Fluid.h"

namespace ballast::coupling::test {

inline double fluidMomentumZ(const lbm::Fluid& fluid, std::size_t* fluidCells = nullptr) {
  const auto& b = fluid.block();
  double pz = 0.0;
  std::size_t n = 0;
  for (int z = 0; z < b.size[2]; ++z)
    for (int y = 0; y < b.size[1]; ++y)
      for (int x = 0; x < b.size[0]; ++x) {
        const std::size_t i = b.index(x, y, z);
        if (fluid.flags()[i] != lbm::CellType::Fluid) continue;
        const auto c = fluid.cell(i);
        pz += c.rho * c.u[2];
        ++n;
      }
  if (fluidCells) *fluidCells = n;
  return pz;
}

}  // namespace ballast::coupling::test
