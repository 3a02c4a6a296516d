// The velocity inlet delivers the flow rate it is asked for: u_mean times the pipe's area pi R^2.
// Reference: mass conservation. The moving-wall inlet (lbm/boundary/VelocityInlet.h) injects
// 6 w_q |c_qz| rho0 u per link and step, and the profile is scaled (lbm/geometry/Voxelize.cpp)
// so that the links of the whole inlet inject rho0 u_mean pi R^2; once the flow is steady every
// plane of the pipe carries that mass flux. The paper's velocities are flow rates over the pipe
// area (Sec. 4.2: 2 m/s in D = 0.3 m is 510 m^3/h), so this is what makes a pick-up velocity here
// mean the same as the paper's.
// Until 2026-12-17 the profile was scaled by the number of inlet cells, not counting that the
// diagonal links of the edge cells meet the wall rather than the inlet, and Bouzidi's interpolated
// bounce-back lost mass where the plug meets the wall (lbm/boundary/NoSlipWall.h): with Bouzidi
// walls the pipe carried 1.3 % (R = 6.67) and 0.8 % (R = 10) less than asked here, 6.7 % in the
// paper's water pipe with LES (29.3 against 31.4 kg/s at 1 m/s), and this test failed.
// The flux across a face is counted link by link (Fluid::massFluxZ), so a steady, mass-conserving
// pipe carries the inflow exactly: measured 1.00000 in every case, k-epsilon included (tolerance
// 0.5 %: the inlet profile's flux sum is exact, the rest is round-off and the end of the start's
// transient). The steady state is checked by the spread between three planes (0.1 %). (Until
// 2026-12-17 the flux was the cell-centre sum rho u_z: 0.06 % low at R = 6.67 and 10, 1.4 % at
// R = 4.5, and +2 to +6 % next to a wall-function wall.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "lbm/Fluid.h"
#include "lbm/geometry/Pipe.h"

using namespace ballast::lbm;

namespace {

struct Case {
  LatticeKind lattice;
  WallScheme wall;
  InletProfile profile;
  double radius;  // cells
  bool kEpsilon = false;  // water on 15 mm cells with standard k-epsilon and wall functions
};

void expectFluxIsUTimesPipeArea(const Case& c) {
  FluidModel m;
  m.lattice = c.lattice, m.collision = CollisionKind::TRT, m.nu = 0.1, m.wallScheme = c.wall;
  if (c.kEpsilon) {  // the water group scenes (cases/unresolved/water_group_table2.toml): tau = 0.500013
    m.collision = CollisionKind::Regularized, m.nu = 4.3e-6;
    m.rans.model = RansModel::KEpsilon, m.rans.inletLengthScale = 0.14 * c.radius, m.rans.nuTMax = 0.05;
  }
  const int nxy = int(std::ceil(2.0 * c.radius)) + 2, nz = 24;
  const Pipe pipe(nxy, nz, c.radius, false, c.profile);
  const Block block({nxy, nxy, nz});
  auto fluid = makeFluid(m, pipe, block);
  fluid->initialize([](std::array<int, 3>, double& rho, std::array<double, 3>& u) { rho = 1.0, u = {0.0, 0.0, 0.0}; });
  const double U = c.kEpsilon ? 0.05 : 0.03;
  fluid->setInletVelocity({0.0, 0.0, U});
  // ~7 viscous times R^2 / nu; at tau = 0.500013 the acoustic waves of the start die out only
  // through the eddy viscosity, over ~3x longer.
  for (int s = 0, n = c.kEpsilon ? 9000 : 3000; s < n; ++s) fluid->step();
  const double expected = U * std::numbers::pi * c.radius * c.radius;
  // The flux of one step carries a period-2 oscillation where tau is close to 1/2 (the k-epsilon
  // case on halfway links: tau = 0.500013; the odd-even mode of the lattice is barely damped there,
  // docs/unresolved.md): +-0.2 % at plane 4 growing to +-0.55 % at plane 20, alternating sign every step, while each plane's mass
  // balance (mass change = flux in - flux out) holds to round-off and the moving wall-function
  // wall adds no mass to any cell (2026-12-17). One step alone read 0.99795, 0.99600, 0.99445 and
  // looked like a sink at the wall; the mean of two consecutive steps is 1.000000 at all three.
  double flux[3];
  const int planes[3] = {4, 12, 20};
  for (int k = 0; k < 3; ++k) flux[k] = fluid->massFluxZ(planes[k]);
  fluid->step();
  double lo = 1e300, hi = -1e300;
  for (int k = 0; k < 3; ++k) {
    const double ratio = 0.5 * (flux[k] + fluid->massFluxZ(planes[k])) / expected;
    lo = std::min(lo, ratio), hi = std::max(hi, ratio);
    EXPECT_NEAR(ratio, 1.0, 5e-3) << "plane " << planes[k];
  }
  EXPECT_LT(hi - lo, 1e-3) << "not steady";
  std::printf("%s, %s, R = %.3f cells: flux / (U pi R^2) = %.5f .. %.5f\n", m.describe().c_str(),
              c.profile == InletProfile::Plug ? "plug" : "developed", c.radius, lo, hi);
}

}  // namespace

// The paper's two pipes in 15 mm cells (D = 0.2 m: R = 6.67; D = 0.3 m: R = 10), plug inflow.
TEST(InletFlux, PlugDeliversMeanVelocityTimesPipeArea) {
  for (double r : {0.1 / 0.015, 0.15 / 0.015})
    expectFluxIsUTimesPipeArea({LatticeKind::D3Q19, WallScheme::Bouzidi, InletProfile::Plug, r});
}

TEST(InletFlux, DevelopedProfileStaircaseWallsAndD3Q27) {
  expectFluxIsUTimesPipeArea({LatticeKind::D3Q19, WallScheme::Bouzidi, InletProfile::Developed, 0.1 / 0.015});
  expectFluxIsUTimesPipeArea({LatticeKind::D3Q19, WallScheme::Staircase, InletProfile::Plug, 0.1 / 0.015});
  expectFluxIsUTimesPipeArea({LatticeKind::D3Q27, WallScheme::Bouzidi, InletProfile::Plug, 0.15 / 0.015});
}

// The k-epsilon wall function moves the wall at the log-law slip velocity: the cell-centre flux
// estimate used before counted that wall momentum and read +2 to +5 % here (+6 % in the water
// group runs); counted link by link, as the mean of two steps (above), the pipe carries U pi R^2,
// with the slip on either wall scheme.
TEST(InletFlux, KEpsilonWallFunctions) {
  expectFluxIsUTimesPipeArea({LatticeKind::D3Q19, WallScheme::Bouzidi, InletProfile::Plug, 0.1 / 0.015, true});
  expectFluxIsUTimesPipeArea({LatticeKind::D3Q19, WallScheme::Staircase, InletProfile::Plug, 0.1 / 0.015, true});
}

