#pragma once
// A box of Newtonian fluid with stones and the unresolved coupling, for the unresolved-route
// tests.
#include <memory>
#include <vector>

#include "coupling/unresolved/UnresolvedCoupling.h"
#include "lbm/geometry/Box.h"

namespace ballast::coupling::test {

struct Setup {
  std::unique_ptr<lbm::Fluid> fluid;
  std::unique_ptr<dem::World> world;
  std::unique_ptr<UnresolvedCoupling> coupling;
};

// A box of n cells (dx_m) of a Newtonian fluid (rho_f, mu) with stones of density rho_s, and
// optionally a k-epsilon closure.
inline Setup makeBox(std::array<int, 3> n, std::array<bool, 3> periodic, bool flowZ, double dx, double dt, double rhoF,
              double mu, double rhoS, Eigen::Vector3d gravity, const std::vector<dem::StoneSpec>& stones,
              UnresolvedParams p, const lbm::RansSettings& rans = {}) {
  Setup s;
  lbm::FluidModel m;
  m.nu = mu / rhoF * dt / (dx * dx);
  m.rans = rans;
  m.volumeAveraged = true;
  s.fluid = lbm::makeFluid(m, lbm::Box(n, periodic, flowZ), lbm::Block(n));
  dem::Material stone;
  stone.density_kg_m3 = rhoS;
  dem::WorldConfig wc;
  wc.gravity_m_s2 = gravity;
  s.world = std::make_unique<dem::World>(wc, std::vector<dem::Material>{stone});
  s.world->setPairProperties(0, 0, dem::table3BallastBallast());
  for (const auto& st : stones) s.world->addStone(st);
  p.dx_m = dx, p.dt_s = dt, p.fluidDensity_kg_m3 = rhoF, p.gravity_m_s2 = gravity;
  s.coupling = std::make_unique<UnresolvedCoupling>(*s.fluid, *s.world, p);
  s.coupling->initializeFluidAtRest();
  return s;
}


}  // namespace ballast::coupling::test
