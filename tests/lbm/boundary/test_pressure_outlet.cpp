// The absorbing pressure outlet (lbm/boundary/PressureOutlet.h) lets the column's plane pressure
// waves leave instead of reflecting them. Reference: linear acoustics of a plane wave (Engquist &
// Majda 1977; Izquierdo & Fueyo 2008, Phys. Rev. E 78, 046707): at an outlet whose impedance
// matches rho0 c_s the reflection coefficient is 0; at a fixed-pressure outlet it is -1 (an open
// pipe end), and with the velocity inlet (a closed end) a column rings at c_s / (4 h). The
// lattice's sound speed is c_s = 1/sqrt(3) (isothermal D3Q19).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lbm/Fluid.h"
#include "lbm/geometry/Box.h"

using namespace ballast::lbm;

namespace {

constexpr int kNxy = 4, kNz = 128;
const double kCs = 1.0 / std::sqrt(3.0);

std::unique_ptr<Fluid> column(bool absorbing, double nu) {
  FluidModel m;
  m.collision = CollisionKind::Regularized, m.nu = nu, m.absorbingOutlet = absorbing;
  static const Box box({kNxy, kNxy, kNz}, {true, true, false}, true);  // periodic x, y: plane waves
  return makeFluid(m, box, Block({kNxy, kNxy, kNz}));
}

// Acoustic energy of the column, sum over cells of (c_s^2 (rho - 1)^2 + u^2) / 2 (rho0 = 1), of
// the state after the next step.
double acousticEnergyAfterStep(Fluid& f) {
  f.observeNextStep();
  f.step();
  double e = 0.0;
  for (std::size_t i = 0; i < f.block().cellCount(); ++i) {
    if (f.flags()[i] != CellType::Fluid) continue;
    const CellState s = f.cell(i);
    e += 0.5 * (kCs * kCs * (s.rho - 1.0) * (s.rho - 1.0) + s.u[0] * s.u[0] + s.u[1] * s.u[1] + s.u[2] * s.u[2]);
  }
  return e;
}

// A Gaussian density pulse (amplitude 1e-3, width 4 cells) at rest in the middle of a closed-inlet
// column splits into two plane waves; by step 400 the upward one has met the outlet and the
// downward one has met the inlet, then the outlet (192 cells at c_s: 333 steps, plus the pulse's
// width). The energy left is R^2 of the start's, times the viscous loss over 400 steps.
double energyLeftAfterPulse(bool absorbing) {
  auto f = column(absorbing, 1e-3);
  f->initialize([](std::array<int, 3> g, double& rho, std::array<double, 3>& u) {
    const double z = g[2] + 0.5 - 0.5 * kNz;
    rho = 1.0 + 1e-3 * std::exp(-z * z / (2.0 * 4.0 * 4.0)), u = {0.0, 0.0, 0.0};
  });
  f->setInletVelocity({0.0, 0.0, 0.0});
  const double e0 = acousticEnergyAfterStep(*f);
  for (int s = 0; s < 400; ++s) f->step();
  return acousticEnergyAfterStep(*f) / e0;
}

}  // namespace

// Fixed outlet: the pulse is reflected whole (R = -1): the energy stays, less the viscous loss of
// a 4-cell pulse at nu = 1e-3 over 400 steps (3 %). Absorbing outlet: what is reflected is the
// discrete condition's error for a pulse of a few cells, measured R^2 = 4.9e-6 (R = 0.2 %; with
// the cell-centre momentum sum instead of the links' outflow it was R = 1.8 %), so R < 1 %
// (energy < 1e-4) holds with margin and fails for any outlet that reflects.
TEST(AbsorbingOutlet, PlanePulseLeavesTheColumn) {
  const double fixed = energyLeftAfterPulse(false), absorbing = energyLeftAfterPulse(true);
  std::printf("acoustic energy left after the pulse met the outlet: fixed outlet %.4f, absorbing %.2e (R = %.3f)\n",
              fixed, absorbing, std::sqrt(absorbing));
  EXPECT_GT(fixed, 0.8);
  EXPECT_LT(absorbing, 1e-4);
}

// The inflow started at once. A fixed outlet reflects the inlet's front (u = U) as u = 2 U and the
// inlet sends it back: the outflow swings between 0 and 2 U with the period 4 h / c_s (887 steps
// here), damped only by the viscosity. The absorbing outlet's reference is the inlet's flux, so
// it answers the start at once with a rarefaction of U/2 (p' = rho0 c_s (u - U) and p' = -rho0 c_s u
// for a wave leaving downwards); the crossing fronts give 1.5 U until the inlet's front leaves
// (step ~400), the remainder decays per transit: measured 1.49 U, 0.98 U at step 500, 1.017 U at
// step 700, within 0.25 % from step 900 on. Tolerance: max |Q_out / (U A) - 1| over steps
// 900-2400 below 1 %; the fixed outlet is above 0.5 there (measured 1.1).
TEST(AbsorbingOutlet, StartedInflowDoesNotRing) {
  const double U = 0.02, area = kNxy * kNxy;
  double swing[2];
  for (int absorbing = 0; absorbing < 2; ++absorbing) {
    auto f = column(absorbing == 1, 1e-3);
    f->initialize([](std::array<int, 3>, double& rho, std::array<double, 3>& u) { rho = 1.0, u = {0.0, 0.0, 0.0}; });
    f->setInletVelocity({0.0, 0.0, U});
    double worst = 0.0;
    for (int s = 0; s < 2400; ++s) {
      f->step();
      if (s >= 900) worst = std::max(worst, std::abs(f->massFluxZ(kNz - 2) / (U * area) - 1.0));
    }
    swing[absorbing] = worst;
  }
  std::printf("outflow swing after the start, max |Q_out / (U A) - 1|: fixed outlet %.3f, absorbing %.4f\n", swing[0],
              swing[1]);
  EXPECT_GT(swing[0], 0.5);
  EXPECT_LT(swing[1], 0.01);
}

// A steady flow through the absorbing outlet sees the outlet pressure it was given: Q_out = Q_in,
// so rho_w = rho_out and the column's density is the fixed outlet's to 1e-6 (the plug's density
// is uniform: no viscous pressure drop in a periodic-xy box).
TEST(AbsorbingOutlet, SteadyFlowKeepsTheOutletPressure) {
  const double U = 0.02;
  double rhoMid[2];
  for (int absorbing = 0; absorbing < 2; ++absorbing) {
    auto f = column(absorbing == 1, 0.05);
    f->initialize([U](std::array<int, 3>, double& rho, std::array<double, 3>& u) { rho = 1.0, u = {0.0, 0.0, U}; });
    f->setInletVelocity({0.0, 0.0, U});
    for (int s = 0; s < 3000; ++s) f->step();
    f->observeNextStep();
    f->step();
    rhoMid[absorbing] = f->cell(f->block().index(1, 1, kNz / 2)).rho;
  }
  EXPECT_NEAR(rhoMid[1], rhoMid[0], 1e-6);
  EXPECT_NEAR(rhoMid[0], 1.0, 1e-4);
}
