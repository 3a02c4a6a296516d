// k-epsilon in a volume-averaged fluid (lbm/turbulence/KEpsilonTransport.cpp).
//
// 1. The transport in its volume-averaged form, d(e k)/dt + div(e u k) = div(e Gamma grad k) + e S,
// against two properties of that equation (conservation laws of it, not of the plain one):
//   - without sources, periodic, the total sum of e k over the cells is conserved whatever e and u
//     (every face flux leaves one cell and enters the other): round-off, 1e-12 of the total after
//     20 updates of about 1000 cells;
//   - a uniform k stays uniform in a flow whose superficial velocity e u is uniform while e and u
//     vary (continuity, Eq. 3 of the paper, for a steady e): 1e-12.
// The plain transport (setVoidFraction(nullptr)) fails both by more than 1e-4: the negative controls.
//
// 2. The wall function (wallFunction). Reference: an exact similarity of the volume-averaged equations (Guo & Zhao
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
#include "lbm/geometry/Box.h"
#include "lbm/geometry/Pipe.h"
#include "lbm/grid/PlaneExchange.h"
#include "lbm/lattice/D3Q19.h"
#include "lbm/turbulence/KEpsilonTransport.h"

using namespace ballast::lbm;

namespace {

constexpr double pi = 3.14159265358979323846;

// A periodic box of KEpsilonTransport alone, with the fluid's fields written by hand: fluid
// fraction e(x, y, z), velocity u(x, y, z) (interstitial), molecular viscosity 0.01, no shear
// (no production), k(x, y, z) and eps at its floor (no dissipation; nu_t at its cap 0.02).
struct TransportBox {
  Block b{{12, 10, 8}};
  Box box{b.size, {true, true, true}};
  BoundaryLinks links;
  CellFlags flags{b, CellType::Ghost};
  PeriodicSelf halo{{true, true, true}};
  std::vector<double> e;
  std::unique_ptr<KEpsilonTransport> t;

  template <class E, class U, class K>
  TransportBox(E fraction, U velocity, K k0, bool averaged) : e(b.cellCount(), 1.0) {
    RansSettings s;
    s.model = RansModel::KEpsilon, s.nuTMax = 0.02;
    t = std::make_unique<KEpsilonTransport>(b, links, D3Q19::c, D3Q19::w, box, s, WallScheme::Staircase);  // periodic: no wall links
    t->initialize(0.0);
    const auto state = t->state();
    for (int z = 0; z < b.size[2]; ++z)
      for (int y = 0; y < b.size[1]; ++y)
        for (int x = 0; x < b.size[0]; ++x) {
          const std::size_t i = b.index(x, y, z);
          flags[i] = CellType::Fluid;
          e[i] = fraction(x, y, z);
          const std::array<double, 3> u = velocity(x, y, z, e[i]);
          for (int a = 0; a < 3; ++a) t->velocity(a)[i] = u[a];
          t->nuMolecular()[i] = 0.01;
          t->shearRate()[i] = 0.0;
          (*state[0])[i] = k0(x, y, z);
          (*state[1])[i] = 1e-20;
        }
    if (averaged) t->setVoidFraction(e.data());
  }
  void run(int updates) {
    for (int s = 0; s < updates; ++s) t->update(flags, halo);
  }
  // sum of e k over the interior, and the largest |k / k0 - 1|
  double total() const {
    double sum = 0.0;
    for (int z = 0; z < b.size[2]; ++z)
      for (int y = 0; y < b.size[1]; ++y)
        for (int x = 0; x < b.size[0]; ++x) sum += e[b.index(x, y, z)] * t->k()[b.index(x, y, z)];
    return sum;
  }
  double largestDeviation(double k0) const {
    double d = 0.0;
    for (int z = 0; z < b.size[2]; ++z)
      for (int y = 0; y < b.size[1]; ++y)
        for (int x = 0; x < b.size[0]; ++x) d = std::max(d, std::abs(t->k()[b.index(x, y, z)] / k0 - 1.0));
    return d;
  }
};

double conservationError(bool averaged) {
  TransportBox box(
      [](int x, int y, int) { return 0.7 + 0.25 * std::sin(2 * pi * x / 12) * std::cos(2 * pi * y / 10); },
      [](int x, int, int z, double) {
        return std::array<double, 3>{0.03 * std::cos(2 * pi * z / 8), 0.02 * std::sin(2 * pi * x / 12), 0.01};
      },
      [](int x, int y, int z) { return 1e-3 * (1.0 + 0.5 * std::sin(2 * pi * (x + 2 * y + 3 * z) / 24)); }, averaged);
  const double before = box.total();
  box.run(20);
  return std::abs(box.total() / before - 1.0);
}

double uniformityError(bool averaged) {
  const double q = 0.04, k0 = 1e-3;  // superficial velocity along z
  TransportBox box([](int, int, int z) { return 0.6 + 0.3 * std::sin(2 * pi * z / 8); },
                   [&](int, int, int, double e) { return std::array<double, 3>{0.0, 0.0, q / e}; },
                   [&](int, int, int) { return k0; }, averaged);
  box.run(20);
  return box.largestDeviation(k0);
}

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
  for (int s = 0; s < 2000; ++s) {
    if (s + 1 == 2000) fluid->observeNextStep();  // its cells are read below
    fluid->step();
  }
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

TEST(KEpsilonVolumeAveraged, TheFluxesConserveTheSumOfVoidFractionTimesK) {
  const double averaged = conservationError(true), plain = conservationError(false);
  std::printf("relative change of sum e k over 20 updates: %.3g (volume-averaged), %.3g (plain)\n", averaged, plain);
  EXPECT_LT(averaged, 1e-12);
  EXPECT_GT(plain, 1e-4);
}

TEST(KEpsilonVolumeAveraged, UniformKStaysUniformInAUniformSuperficialFlow) {
  const double averaged = uniformityError(true), plain = uniformityError(false);
  std::printf("largest |k/k0 - 1| after 20 updates: %.3g (volume-averaged), %.3g (plain)\n", averaged, plain);
  EXPECT_LT(averaged, 1e-12);
  EXPECT_GT(plain, 1e-4);
}
