// Mass conservation in a periodic box (and a closed box with halfway bounce-back walls).
// Reference: every collision operator here conserves sum_q f_q exactly in exact arithmetic (the
// equilibrium, the Guo source and the regularized projection all carry the cell's own density,
// Krueger et al. 2017, Secs. 3.5, 6.3), streaming only moves populations, periodic ghosts copy
// them, and halfway bounce-back returns each population it takes. So Fluid::totalMass() may
// change only by floating-point round-off.
// Tolerance: in floating point sum_q f_eq differs from rho by O(eps) in every cell, and that
// rounding is biased rather than random, so the relative drift of the total grows like S eps
// (S steps, eps = 1.1e-16), amplified by omega = 1/tau <= 2: measured ~1.2e-13 after 1000 steps
// for Newtonian BGK/TRT, 4.7e-13 with a power law whose floor gives tau = 0.515. We allow 1e-12
// for double (about ten roundings per step; a real leak such as interpolated bounce-back's,
// ~5e-8 per step in test_power_law_pipe.cpp, i.e. 5e-5 over the same 1000 steps, fails it by
// seven orders). Single-precision storage (eps = 6e-8) measured 3.6e-8 over 1000 steps; we allow
// 1e-6, still well below a physical leak.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "lbm/Fluid.h"
#include "lbm/geometry/Box.h"

using namespace ballast::lbm;

namespace {

// 3D Taylor-Green initial state, U = 0.05, plus a density perturbation: every population moves.
double massDrift(const FluidModel& m, bool periodic, int steps) {
  const int N = 12;
  Box box({N, N, N}, {periodic, periodic, periodic});
  Block b({N, N, N});
  auto fluid = makeFluid(m, box, b);
  const double k = 2.0 * std::numbers::pi / N, U = 0.05;
  fluid->initialize([&](std::array<int, 3> g, double& rho, std::array<double, 3>& u) {
    const double x = k * (g[0] + 0.5), y = k * (g[1] + 0.5), z = k * (g[2] + 0.5);
    u = {U * std::sin(x) * std::cos(y) * std::cos(z), -U * std::cos(x) * std::sin(y) * std::cos(z), 0.0};
    rho = 1.0 + 0.01 * std::sin(x + 2 * y) * std::cos(3 * z);
  });
  const double m0 = fluid->totalMass();
  double worst = 0.0;
  for (int s = 0; s < steps; ++s) {
    fluid->step();
    if (s % 100 == 99) worst = std::max(worst, std::abs(fluid->totalMass() / m0 - 1.0));
  }
  EXPECT_FALSE(fluid->findInstability(0.9, 1.1, 0.3).has_value());
  std::printf("mass %s %s: max |M/M0 - 1| over %d steps = %.3e\n", periodic ? "periodic" : "closed box",
              m.describe().c_str(), steps, worst);
  return worst;
}

struct SingleThread {
  int saved = omp_get_max_threads();
  SingleThread() { omp_set_num_threads(1); }
  ~SingleThread() { omp_set_num_threads(saved); }
};

FluidModel model(LatticeKind l, CollisionKind c) {
  FluidModel m;
  m.lattice = l;
  m.collision = c;
  m.nu = 0.02;
  return m;
}

}  // namespace

TEST(MassConservation, PeriodicBoxDoubleAllOperators) {
  SingleThread one;
  for (auto l : {LatticeKind::D3Q19, LatticeKind::D3Q27})
    for (auto c : {CollisionKind::BGK, CollisionKind::TRT, CollisionKind::Regularized})
      EXPECT_LT(massDrift(model(l, c), true, 1000), 1e-12);
}

TEST(MassConservation, PeriodicBoxForcingPowerLawLES) {
  SingleThread one;
  FluidModel m = model(LatticeKind::D3Q19, CollisionKind::TRT);
  m.bodyForce = {1e-5, -2e-5, 3e-5};  // Guo source carries no mass
  EXPECT_LT(massDrift(m, true, 1000), 1e-12);
  m.powerLaw = true, m.powerLawK = 0.005, m.powerLawN = 0.22, m.nuMin = 0.005, m.nuMax = 0.5;
  EXPECT_LT(massDrift(m, true, 1000), 1e-12);
  FluidModel les = model(LatticeKind::D3Q27, CollisionKind::Regularized);
  les.nu = 1e-4, les.les = true, les.smagorinsky = 0.17;
  EXPECT_LT(massDrift(les, true, 1000), 1e-12);
}

TEST(MassConservation, ClosedBoxStaircaseWalls) {
  SingleThread one;
  EXPECT_LT(massDrift(model(LatticeKind::D3Q19, CollisionKind::TRT), false, 1000), 1e-12);
}

TEST(MassConservation, PeriodicBoxSinglePrecision) {
  if (!singlePrecisionBuilt()) GTEST_SKIP() << "built with -DBALLAST_SINGLE_PRECISION=OFF (the sanitizer pass of tools/test.sh)";
  SingleThread one;
  FluidModel m = model(LatticeKind::D3Q19, CollisionKind::TRT);
  m.precision = Precision::Single;
  EXPECT_LT(massDrift(m, true, 1000), 1e-6);
}
