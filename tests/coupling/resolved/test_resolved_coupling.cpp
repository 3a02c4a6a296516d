// The resolved route's coupling loop (coupling/resolved/ResolvedCoupling): stones that leave at
// the outlet during the DEM sub-steps are followed by id (dem::IndexAtStart), so the stones after
// the one removed keep their own momentum-exchange loads. Three far apart stones of different
// sizes in a closed box of viscous fluid at rest; the middle one starts just below the outlet,
// moving up, and leaves in the first sub-steps. Up to that point both runs are the same
// arithmetic and the third stone touches nothing, so its state after the step must equal, bit for
// bit, the state of a run without an outlet. Before the fix (2026-12-20) it got the middle
// stone's load for the rest of the fluid step.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "../RemovedStone.h"
#include "coupling/resolved/ResolvedCoupling.h"
#include "dem/World.h"
#include "lbm/geometry/Box.h"

using namespace ballast;
using namespace ballast::coupling;

namespace {
struct Coupled {
  std::unique_ptr<lbm::Fluid> fluid;
  std::unique_ptr<dem::World> world;
  std::unique_ptr<ResolvedCoupling> coupling;
};

Coupled oneStep(bool withOutlet) {
  const double dx = 0.005, dt = 1e-3, rho = 1000.0, mu = 0.1, outlet = 20.0 * dx;
  const std::array<int, 3> n{40, 20, 24};
  Coupled r;
  lbm::FluidModel m;
  m.nu = mu / rho * dt / (dx * dx);  // tau = 0.512
  r.fluid = lbm::makeFluid(m, lbm::Box(n, {false, false, false}), lbm::Block(n));
  r.fluid->initialize([](std::array<int, 3>, double& rho, std::array<double, 3>& u) { rho = 1.0, u = {0, 0, 0}; });
  dem::Material stone;
  stone.density_kg_m3 = 2650.0;
  r.world = std::make_unique<dem::World>(dem::WorldConfig{}, std::vector<dem::Material>{stone});
  r.world->setPairProperties(0, 0, dem::table3BallastBallast());
  const double radius[3] = {2.0 * dx, 3.0 * dx, 2.5 * dx};
  const Eigen::Vector3d at[3] = {{6 * dx, 10 * dx, 8 * dx}, {20 * dx, 10 * dx, outlet - 1e-4}, {33 * dx, 10 * dx, 8 * dx}};
  for (int k = 0; k < 3; ++k) {
    dem::StoneSpec s;
    s.radius_m = radius[k], s.position_m = at[k];
    s.velocity_m_s = Eigen::Vector3d(0.0, 0.0, k == 1 ? 0.5 : -0.05 * (1 + k));
    r.world->addStone(s);
  }
  if (withOutlet) r.world->setOutletHeight(outlet);
  ResolvedParams p;
  p.dx_m = dx, p.dt_s = dt, p.fluidDensity_kg_m3 = rho;
  r.coupling = std::make_unique<ResolvedCoupling>(*r.fluid, *r.world, p);
  r.coupling->step();
  return r;
}
}  // namespace

TEST(ResolvedCoupling, StonesAfterOneRemovedInTheSubStepsKeepTheirLoads) {
  const Coupled removed = oneStep(true), kept = oneStep(false);
  ASSERT_GT(removed.coupling->subcycles(), 1);  // sub-steps follow the removal
  test::expectOthersAsIfKept(removed.world->particles(), kept.world->particles());
  // The loads differ between the stones (else the test could not tell them apart).
  const auto& h = kept.coupling->hydroForce();
  EXPECT_GT((h[2] - h[1]).norm(), 0.1 * h[2].norm());
}
