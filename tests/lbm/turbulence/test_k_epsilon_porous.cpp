// The k-epsilon wall function in a volume-averaged fluid (lbm/turbulence/KEpsilonTransport.cpp,
// wallFunction). Reference: an exact similarity of the volume-averaged equations (Guo & Zhao
// 2002): with a uniform fluid fraction eps, no drag and the body force eps G, the interstitial
// velocity v = u / eps obeys the same momentum equation as a plain fluid under G, so a pipe at
// eps = 0.5 must carry, cell by cell, eps times the velocity of the same pipe at eps = 1.
// Until 2026-12-17 the wall function moved the wall at the interstitial slip velocity while the
// lattice carries the superficial one: the wall drove a cell with stones towards u / eps, then
// u / eps^2, ... and this pipe blew up within 2000 steps (the last test below shows that the
// comparison sees it). Tolerance: measured 0.24 % on the bulk and 1.2 % in a wall-adjacent cell
// after 2000 steps; the porous equilibrium's u^2 / eps term differs from the similarity at
// O(Ma^2) (Ma 0.09 here), so 1 % and 3 % are allowed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "lbm/Fluid.h"
#include "lbm/geometry/Pipe.h"

using namespace ballast::lbm;

namespace {

struct Result {
  double bulk = 0.0, wall = 0.0;  // interstitial axial velocity: mean over the section, one wall cell
};

// A periodic slice of a pipe of 20 cells across, k-epsilon with wall functions, started from a
// 1/7-power-law profile of bulk velocity 0.05 (interstitial); `forgetVoidFraction` runs the wall
// function as before the fix (interstitial slip on the superficial lattice).
Result pipeSlice(double eps, bool forgetVoidFraction = false) {
  const int n = 22;
  const double R = 10.0, G = 2e-6;
  Pipe pipe(n, 1, R, /*periodicZ=*/true);
  FluidModel m;
  m.lattice = LatticeKind::D3Q19, m.collision = CollisionKind::Regularized, m.wallScheme = WallScheme::Bouzidi;
  m.nu = 1e-4, m.bodyForce = {0.0, 0.0, eps * G};
  m.rans.model = RansModel::KEpsilon, m.rans.inletLengthScale = 1.4;
  m.volumeAveraged = true;
  Block b({n, n, 1});
  auto fluid = makeFluid(m, pipe, b);
  std::fill(fluid->volumeFraction(), fluid->volumeFraction() + b.cellCount(), eps);
  fluid->initialize([&](std::array<int, 3> g, double& rho, std::array<double, 3>& u) {
    const double px = g[0] + 0.5 - 0.5 * n, py = g[1] + 0.5 - 0.5 * n, r = std::hypot(px, py);
    rho = 1.0;
    u = {0.0, 0.0, r < R ? eps * 0.05 * 60.0 / 49.0 * std::pow(1.0 - r / R, 1.0 / 7.0) : 0.0};
  });
  if (forgetVoidFraction) const_cast<KEpsilonTransport*>(fluid->rans())->setVoidFraction(nullptr);
  for (int s = 0; s < 2000; ++s) fluid->step();
  Result r;
  int cells = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const std::size_t i = b.index(x, y, 0);
      if (fluid->flags()[i] != CellType::Fluid) continue;
      r.bulk += fluid->cell(i).u[2] / eps;
      ++cells;
    }
  r.bulk /= cells;
  r.wall = fluid->cell(b.index(n / 2, 1, 0)).u[2] / eps;
  return r;
}

}  // namespace

TEST(KEpsilonVolumeAveraged, UniformVoidFractionGivesThePlainFluidsInterstitialFlow) {
  const Result plain = pipeSlice(1.0), porous = pipeSlice(0.5);
  std::printf("interstitial bulk %.6g / %.6g, wall cell %.6g / %.6g (eps 0.5 / eps 1)\n", porous.bulk, plain.bulk,
              porous.wall, plain.wall);
  ASSERT_GT(plain.bulk, 0.03);  // the flow is still there
  EXPECT_NEAR(porous.bulk / plain.bulk, 1.0, 0.01);
  EXPECT_NEAR(porous.wall / plain.wall, 1.0, 0.03);
}

TEST(KEpsilonVolumeAveraged, TheInterstitialWallSlipOnTheSuperficialLatticeIsSeen) {
  const Result plain = pipeSlice(1.0);
  bool seen = false;
  try {
    const Result wrong = pipeSlice(0.5, /*forgetVoidFraction=*/true);
    seen = !(std::isfinite(wrong.bulk) && std::abs(wrong.bulk / plain.bulk - 1.0) < 0.01 &&
             std::abs(wrong.wall / plain.wall - 1.0) < 0.03);
  } catch (const std::runtime_error& e) {  // the transport stops a blown-up flow
    std::printf("%s\n", e.what());
    seen = true;
  }
  EXPECT_TRUE(seen);
}
