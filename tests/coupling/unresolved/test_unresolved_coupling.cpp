// The unresolved route's coupling loop (coupling/unresolved/UnresolvedCoupling): momentum
// conservation between stones and fluid (a conservation law, to round-off).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "../RemovedStone.h"
#include "UnresolvedBox.h"

using namespace ballast;
using namespace ballast::coupling;
using ballast::coupling::test::makeBox;

namespace {
// Total momentum of the lattice's current populations, SI (kg m/s).
Eigen::Vector3d fluidMomentum(const lbm::Fluid& f, double rhoF, double dx, double dt) {
  const auto& b = f.block();
  const lbm::LatticeInfo L = f.lattice();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int z = 0; z < b.size[2]; ++z)
    for (int y = 0; y < b.size[1]; ++y)
      for (int x = 0; x < b.size[0]; ++x) {
        const std::size_t i = b.index(x, y, z);
        for (int q = 0; q < L.Q; ++q)
          for (int a = 0; a < 3; ++a) p[a] += L.c[q][a] * f.population(q, i);
      }
  return p * rhoF * std::pow(dx, 4) / dt;
}
}  // namespace

namespace {
std::vector<dem::StoneSpec> threeStones(double dx) {
  std::vector<dem::StoneSpec> stones(3);
  for (int k = 0; k < 3; ++k) {
    stones[k].radius_m = 0.5 * dx * (1.0 + k);
    stones[k].position_m = Eigen::Vector3d(6.3 + 2.7 * k, 8.1 - k, 7.2 + 3.3 * k) * dx;
    stones[k].velocity_m_s = Eigen::Vector3d(0.1 * k, -0.05, 0.2 - 0.1 * k);
    stones[k].angular_velocity_rad_s = Eigen::Vector3d(3.0, -2.0 * k, 1.0);
  }
  return stones;
}

// Per step: the fluid's momentum change is the force it was given, and the stones received what
// the fluid gave plus the change of the deferred part; over the run the two cancel. The fluid's
// momentum P is a sum of N = cells x Q populations: where the fluid streams, its round-off bound
// N eps |P| (1.5e-11 |P| here; measured 1.8e-13 |P|) is allowed on top of the relative tolerance.
void expectMomentumBalance(test::Setup& s, double rhoF, double dx, double dt) {
  const Eigen::Vector3d pendingStart = s.coupling->balance().pending;
  Eigen::Vector3d pendingBefore = pendingStart, stonesTotal = Eigen::Vector3d::Zero();
  const Eigen::Vector3d fluidStart = fluidMomentum(*s.fluid, rhoF, dx, dt);
  const double roundoff = double(s.fluid->block().cellCount() * std::size_t(s.fluid->lattice().Q)) *
                         std::numeric_limits<double>::epsilon() * fluidStart.norm();
  Eigen::Vector3d correctionTotal = Eigen::Vector3d::Zero();
  double worstDeferred = 0.0;
  for (int step = 0; step < 30; ++step) {
    const Eigen::Vector3d before = fluidMomentum(*s.fluid, rhoF, dx, dt);
    s.coupling->step();
    const ExchangeBalance& e = s.coupling->balance();
    const Eigen::Vector3d fluidForce = (fluidMomentum(*s.fluid, rhoF, dx, dt) - before) / dt;
    const double scale = e.toStones.norm() + e.fromFluid.norm();
    ASSERT_GT(scale, 0.0);
    EXPECT_LT((fluidForce - (e.pressureCorrection - e.fromFluid)).norm(), 1e-9 * scale + roundoff / dt) << "step " << step;
    EXPECT_LT((e.toStones - e.fromFluid - (e.pending - pendingBefore)).norm(), 1e-12 * scale) << "step " << step;
    pendingBefore = e.pending;
    worstDeferred = std::max(worstDeferred, e.pending.norm() / e.toStones.norm());
    stonesTotal += e.toStones * dt;
    correctionTotal += e.pressureCorrection * dt;
  }
  // Over the run: the fluid lost what the stones gained, up to the deferred parts at both ends.
  const Eigen::Vector3d fluidGain = fluidMomentum(*s.fluid, rhoF, dx, dt) - fluidStart - correctionTotal;
  EXPECT_LT((fluidGain + stonesTotal - (pendingBefore - pendingStart) * dt).norm(),
            1e-9 * stonesTotal.norm() + roundoff);
  // The deferred part is what the DEM sub-steps' re-evaluated drag adds (measured 6.5e-4 and
  // 8.7e-4 of the force); a force the stones get but the fluid gets only a step later shows here
  // (the drag on u' left out of the fluid's explicit source: 1.4e-2).
  std::printf("largest deferred part: %.3g of the force on the stones\n", worstDeferred);
  EXPECT_LT(worstDeferred, 5e-3);
}
}  // namespace

// Eq. 5 with Newton's third law, measured on the lattice itself: in a periodic box the fluid's
// momentum changes per step by exactly the force it was given (Guo forcing adds F, streaming and
// the mass source add nothing), which is minus what the stones were given (drag + lifts) up to
// the deferred part, plus the (1 - eps) grad p term, which is not an exchange (Eq. 4).
TEST(UnresolvedCoupling, MomentumGivenToStonesIsTakenFromTheFluid) {
  const double dx = 0.015, dt = 1e-3, rhoF = 1100.0;
  auto s = makeBox({18, 18, 22}, {true, true, true}, false, dx, dt, rhoF, 0.05, 2650.0, Eigen::Vector3d::Zero(),
                   threeStones(dx), UnresolvedParams{});
  expectMomentumBalance(s, rhoF, dx, dt);
}

// The same with turbulent dispersion: the drag on the seen fluctuation u' is given to the fluid
// like the lifts. The fluid streams at 0.05 m/s through the box with k-epsilon, so that k (from
// the 5 % intensity of the mean speed) and the stones' u' (~2.5 mm/s, ~2 % of their slip) are not
// zero: a drag on u' that the fluid did not get would show at ~1e-2 of the exchange.
TEST(UnresolvedCoupling, MomentumBalanceHoldsWithTurbulentDispersion) {
  const double dx = 0.015, dt = 1e-3, rhoF = 1100.0, u = 0.05 * dt / dx;
  UnresolvedParams p;
  p.forces.turbulentDispersion = true;
  lbm::RansSettings rans;
  rans.model = lbm::RansModel::KEpsilon;
  auto s = makeBox({18, 18, 22}, {true, true, true}, false, dx, dt, rhoF, 0.05, 2650.0, Eigen::Vector3d::Zero(),
                   threeStones(dx), p, rans);
  s.fluid->initialize([u](std::array<int, 3>, double& rho, std::array<double, 3>& v) { rho = 1.0, v = {0.0, 0.0, u}; });
  s.coupling->step();
  ASSERT_GT(s.coupling->localFluid()[0].k_m2_s2, 0.0);
  expectMomentumBalance(s, rhoF, dx, dt);
}

// Stones that leave at the outlet during the DEM sub-steps (UnresolvedCoupling::subcycle, followed
// by id with dem::IndexAtStart): the stones after the one removed keep their own loads. Three far
// apart stones of different sizes; the middle one starts just below the outlet, moving up, and
// leaves in the first sub-steps. Up to that point both runs are the same arithmetic, and the
// third stone touches nothing, so its state after the step must equal, bit for bit, the state of
// a run without an outlet. Before the fix (2026-12-20) it got the middle stone's load.
TEST(UnresolvedCoupling, StonesAfterOneRemovedInTheSubStepsKeepTheirLoads) {
  const double dx = 0.015, dt = 1e-3, rhoF = 1100.0, outlet = 12.0 * dx;
  std::vector<dem::StoneSpec> stones(3);
  const Eigen::Vector3d at[3] = {{4.0 * dx, 4.0 * dx, 4.0 * dx}, {9.0 * dx, 9.0 * dx, outlet - 1e-4}, {14.0 * dx, 14.0 * dx, 5.0 * dx}};
  for (int k = 0; k < 3; ++k) {
    stones[k].radius_m = 0.5 * dx * (1.0 + k);
    stones[k].position_m = at[k];
    stones[k].velocity_m_s = Eigen::Vector3d(0.0, 0.0, k == 1 ? 0.5 : -0.05 * (1 + k));
  }
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  auto run = [&](bool withOutlet) {
    auto s = makeBox({18, 18, 22}, {true, true, true}, false, dx, dt, rhoF, 0.05, 2650.0, g, stones, UnresolvedParams{});
    if (withOutlet) s.world->setOutletHeight(outlet);
    s.coupling->step();
    return s;
  };
  const auto removed = run(true), kept = run(false);
  ASSERT_GT(removed.coupling->subcycles(), 1);
  test::expectOthersAsIfKept(removed.world->particles(), kept.world->particles());
  const dem::Particles& b = kept.world->particles();
  // The loads differ between the stones (else the test could not tell them apart).
  EXPECT_GT(std::abs(b.velocity[2][2] - b.velocity[1][2]), 1e-3);
}
