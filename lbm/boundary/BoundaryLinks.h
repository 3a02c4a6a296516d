#pragma once
// Boundary links: a fluid cell `cell` whose neighbour along c_q is not fluid. Boundary sweeps run
// before stream-collide and write the value the fluid cell will pull for direction opp(q) in the
// next step (PopulationView::incoming; the waLBerla pattern: the kernel itself never branches on
// a neighbour). Each such slot belongs to exactly one link, so sweeps are race-free.
#include <cstdint>
#include <vector>

namespace ballast::lbm {

struct WallLink {
  std::uint32_t cell;  // fluid cell
  std::uint8_t q;      // direction from the fluid cell into the wall
  double delta;        // wall distance along c_q as a fraction of the link, (0, 1] (Bouzidi's q)
};

struct InletLink {
  std::uint32_t cell;
  std::uint8_t q;
  double shape;  // inlet velocity at this link / mean inlet velocity (plug: 1)
};

struct OutletLink {
  std::uint32_t cell;
  std::uint8_t q;
};

struct BoundaryLinks {
  std::vector<WallLink> wall;
  std::vector<InletLink> inlet;
  std::vector<OutletLink> outlet;
  double inletArea = 0.0;   // cells^2: the inlet injects rho0 u_mean inletArea per step (all blocks)
  double outletArea = 0.0;  // cells^2: the fluid cells with an outlet link, of all blocks
};

}  // namespace ballast::lbm
