// A moving, four-way coupled stone (ResolvedCoupling + dem::World): one sphere settling from rest
// in a fully periodic box, i.e. a simple cubic array of settling spheres (Hasimoto 1959;
// Sangani & Acrivos 1982). The fluid carries the upward body force that balances the stone's net
// weight, b = (rho_s - rho_f) V g / V_fluid (the mean pressure gradient of a sedimenting array in
// the p - rho_f g z formulation), so the box's total momentum stays bounded. At terminal velocity
//   (rho_s - rho_f) V g = 6 pi mu a U_slip K(c),  U_slip = (1 - c)(<u_f> - V_s),
// with K(c) the same Sangani & Acrivos fit as the fixed-array test. The reference is an exact
// Stokes result for Re_p -> 0 (here Re_p ~ 0.05); the error budget is that of the fixed array at
// a = 4 (a few % from the staircase / hydrodynamic radius) plus the moving-boundary refill noise:
// 10 % simple, 8 % Bouzidi. Also checked: the stone's force balance and the mapping's mass
// bookkeeping (refilled minus covered mass below 1e-3 of the box's mass: measured and reported).
#include <gtest/gtest.h>

#include <cmath>

#include "BoxMomentum.h"
#include "coupling/resolved/ResolvedCoupling.h"
#include "coupling/resolved/drag/DragReference.h"
#include "lbm/geometry/Box.h"

using namespace ballast;
using namespace ballast::coupling;

namespace {
struct SettlingResult {
  double slipOverReference, massNetOverTotal;
  bool finite;
};

SettlingResult settle(SphereBoundary scheme) {
  const int L = 32;
  const double aCells = 4.0, nu = 1.0 / 6.0, gLattice = 2.8e-4;
  const double dx = 1e-3, rhoF = 1000.0, rhoS = 1500.0, g = 9.81;
  const double dt = std::sqrt(gLattice * dx / g);  // g_lattice = g dt^2 / dx
  const double V = 4.0 / 3.0 * M_PI * std::pow(aCells, 3), Vf = double(L) * L * L - V;
  lbm::FluidModel m;
  m.nu = nu;
  m.bodyForce = {0.0, 0.0, (rhoS / rhoF - 1.0) * V * gLattice / Vf};  // balances the net weight
  lbm::Box box({L, L, L}, {true, true, true});
  auto fluid = lbm::makeFluid(m, box, lbm::Block({L, L, L}));
  fluid->initialize([](std::array<int, 3>, double& rho, std::array<double, 3>& u) { rho = 1.0; u = {0, 0, 0}; });

  dem::Material stone;
  stone.density_kg_m3 = rhoS;
  dem::World world(dem::WorldConfig{}, {stone});
  world.setPairProperties(0, 0, dem::table3BallastBallast());
  dem::StoneSpec s;
  s.radius_m = aCells * dx;
  s.position_m = Eigen::Vector3d(L / 2.0, L / 2.0, L / 2.0 + 2.0) * dx;
  world.addStone(s);

  ResolvedParams p;
  p.dx_m = dx, p.dt_s = dt, p.fluidDensity_kg_m3 = rhoF, p.boundary = scheme;
  ResolvedCoupling coupling(*fluid, world, p);
  for (int step = 0; step < 3000; ++step) {
    if (step == 2999) fluid->observeNextStep();  // fluidMomentumZ reads the cells after the last step
    coupling.step();
  }

  // Mean fluid velocity over the box (solid cells count as zero), then the slip.
  const double jz = test::fluidMomentumZ(*fluid);
  const double c = V / (double(L) * L * L);
  const double uFluidSuperficial = jz / (double(L) * L * L);          // (1 - c) <u_f>
  const double vs = world.particles().velocity[0].z() * dt / dx;      // lattice units
  const double slip = uFluidSuperficial - (1.0 - c) * vs;             // (1 - c)(<u_f> - V_s)
  const double K = sphereArrayStokesFactor(c);
  const double reference = (rhoS / rhoF - 1.0) * V * gLattice / (6.0 * M_PI * nu * aCells * K);
  const auto& mr = coupling.massReport();
  std::printf("settling array, %s: V_s = %.3e, slip = %.4e, reference %.4e (ratio %.4f); covered %zu, uncovered %zu, "
              "net refill mass %.3e (%.2e of the box)\n",
              scheme == SphereBoundary::Simple ? "simple" : "Bouzidi", vs, slip, reference, slip / reference, mr.covered,
              mr.uncovered, mr.net(), mr.net() / (double(L) * L * L));
  return {slip / reference, mr.net() / (double(L) * L * L), std::isfinite(vs)};
}
}  // namespace

TEST(SettlingSphereArray, SimpleBounceBack) {
  const auto r = settle(SphereBoundary::Simple);
  ASSERT_TRUE(r.finite);
  EXPECT_NEAR(r.slipOverReference, 1.0, 0.10);
  EXPECT_LT(std::abs(r.massNetOverTotal), 1e-3);
}

TEST(SettlingSphereArray, BouzidiBounceBack) {
  const auto r = settle(SphereBoundary::Bouzidi);
  ASSERT_TRUE(r.finite);
  EXPECT_NEAR(r.slipOverReference, 1.0, 0.08);
  EXPECT_LT(std::abs(r.massNetOverTotal), 1e-3);
}
