#pragma once
// Hagen-Poiseuille flow in a circular pipe driven by a uniform body force, periodic along the axis,
// shared by test_poiseuille.cpp (wall schemes, operators) and turbulence/test_wale.cpp (closures).
// Reference: u_z(r) = F (R^2 - r^2) / (4 rho nu) (Hagen 1839, Poiseuille 1840; White, Viscous
// Fluid Flow, Eq. 3-37), with nu the model's molecular viscosity.
#include <algorithm>
#include <cmath>

#include "lbm/Fluid.h"
#include "lbm/geometry/Pipe.h"

namespace ballast::lbm::poiseuille {

struct Result {
  double l2Error = 0.0;      // of u_z against the reference
  double maxNuRatio = 0.0;   // largest (nu_cell - nu) / nu over the fluid cells (an eddy viscosity)
};

// m: the model (its nu and closure; the body force is set here), D: the diameter in cells, umax:
// the reference's centre-line velocity (lattice units).
inline Result run(FluidModel m, double D, double umax, int steps) {
  const double R = 0.5 * D;
  const int n = int(std::ceil(D)) + 2;
  Pipe pipe(n, 1, R, /*periodicZ=*/true);
  const double F = 4.0 * m.nu * umax / (R * R);
  m.bodyForce = {0.0, 0.0, F};
  Block b({n, n, 1});
  auto fluid = makeFluid(m, pipe, b);
  fluid->initialize([](std::array<int, 3>, double& rho, std::array<double, 3>& u) { rho = 1.0, u = {0, 0, 0}; });
  for (int s = 0; s < steps; ++s) {
    if (s + 1 == steps) fluid->observeNextStep();  // its cells are read below
    fluid->step();
  }
  Result r;
  double num = 0.0, den = 0.0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const std::size_t i = b.index(x, y, 0);
      if (fluid->flags()[i] != CellType::Fluid) continue;
      const double px = x + 0.5 - 0.5 * n, py = y + 0.5 - 0.5 * n;
      const double ua = F * (R * R - px * px - py * py) / (4.0 * m.nu);
      const CellState c = fluid->cell(i);
      num += (c.u[2] - ua) * (c.u[2] - ua), den += ua * ua;
      r.maxNuRatio = std::max(r.maxNuRatio, (c.nu - m.nu) / m.nu);
    }
  r.l2Error = std::sqrt(num / den);
  return r;
}

}  // namespace ballast::lbm::poiseuille
