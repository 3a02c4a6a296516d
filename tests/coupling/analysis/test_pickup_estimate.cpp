// The settling velocity behind `ballast check`'s pick-up estimate (coupling/analysis/PickUpEstimate.h)
// against its closed forms, one per branch of the drag law and of the slurry's viscosity:
//   Stokes (Re <= 0.5, Eq. 7's 24/Re): u_t = (rho_s - rho_f) g d^2 / (18 mu);
//   Newton (Re > 1000, Cd = 0.44):      u_t = sqrt(4/3 g d (rho_s - rho_f) / (rho_f 0.44));
//   power law in the Stokes branch, mu = K (u/d)^(n-1): 3 pi K d^(2-n) u^n = W, so
//     u_t = (W / (3 pi K d^(2-n)))^(1/n), W = (rho_s - rho_f) g pi d^3 / 6;
//   below the cap's shear rate the cap's viscosity, Stokes again with mu = cap.
// Tolerance 1e-9 relative: the bisection stops at 1e-12.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/analysis/PickUpEstimate.h"

using namespace ballast::coupling;

namespace {
constexpr double g = 9.81;
double submergedWeight(double d, double rhoS, double rhoF) { return (rhoS - rhoF) * g * M_PI * d * d * d / 6.0; }
}  // namespace

TEST(SettlingVelocity, StokesBeadInGlycerol) {
  const double d = 1e-3, rhoS = 2500.0, rhoF = 1260.0, mu = 1.0;
  const Settling s = settlingVelocity({d, rhoS, {}}, rhoF, Rheology::newtonian(mu), g);
  const double exact = (rhoS - rhoF) * g * d * d / (18.0 * mu);
  ASSERT_LT(s.reynolds, 0.5);
  EXPECT_NEAR(s.velocity_m_s / exact, 1.0, 1e-9);
}

TEST(SettlingVelocity, NewtonStoneInWater) {
  const double d = 0.03, rhoS = 2650.0, rhoF = 1000.0;
  const Settling s = settlingVelocity({d, rhoS, {}}, rhoF, Rheology::newtonian(1e-3), g);
  const double exact = std::sqrt(4.0 / 3.0 * g * d * (rhoS - rhoF) / (rhoF * 0.44));  // 1.213 m/s
  ASSERT_GT(s.reynolds, 1000.0);
  EXPECT_NEAR(s.velocity_m_s / exact, 1.0, 1e-9);
}

TEST(SettlingVelocity, PowerLawCreepingAndAtTheCap) {
  const double d = 1e-3, rhoS = 2650.0, rhoF = 1100.0, K = 2.1, n = 0.22;
  const double W = submergedWeight(d, rhoS, rhoF);
  // No floor or cap in reach: the power law itself.
  const Settling free = settlingVelocity({d, rhoS, {}}, rhoF, {true, K, n, 1e-9, 1e9}, g);
  const double exact = std::pow(W / (3.0 * M_PI * K * std::pow(d, 2.0 - n)), 1.0 / n);
  ASSERT_LT(free.reynolds, 0.5);
  EXPECT_NEAR(free.velocity_m_s / exact, 1.0, 1e-9);
  // The paper's slurry cap (10 Pa s, reached below 0.135 1/s): this bead settles slower than that
  // shear rate, so it sees the cap.
  const Settling capped = settlingVelocity({d, rhoS, {}}, rhoF, {true, K, n, 0.01, 10.0}, g);
  EXPECT_DOUBLE_EQ(capped.viscosity_Pa_s, 10.0);
  EXPECT_NEAR(capped.velocity_m_s / (W / (3.0 * M_PI * 10.0 * d)), 1.0, 1e-9);
}

// Ganser's shape factors (coupling.drag = "ganser") in the Newton branch: Cd = K2 0.44, so
// u_t is the sphere's over sqrt(K2).
TEST(SettlingVelocity, GanserShapeInTheNewtonBranch) {
  const double d = 0.03, rhoS = 2650.0, rhoF = 1000.0;
  const ShapeFactors k = ganserShapeFactors(0.91);
  const Settling sphere = settlingVelocity({d, rhoS, {}}, rhoF, Rheology::newtonian(1e-3), g);
  const Settling stone = settlingVelocity({d, rhoS, k}, rhoF, Rheology::newtonian(1e-3), g);
  ASSERT_GT(stone.reynolds * k.k1 * k.k2, 1000.0);
  EXPECT_NEAR(stone.velocity_m_s / (sphere.velocity_m_s / std::sqrt(k.k2)), 1.0, 1e-9);
}
