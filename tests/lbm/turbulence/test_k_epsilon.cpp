// Pointwise parts of the k-epsilon closure (lbm/turbulence/KEpsilon.h) against their definitions.
#include <gtest/gtest.h>

#include <cmath>

#include "lbm/turbulence/KEpsilon.h"

using namespace ballast::lbm;

// In an equilibrium log layer (Launder & Spalding 1974) k = u_tau^2 / sqrt(C_mu) and the velocity at
// y is u = (u_tau / kappa) ln(E y u_tau / nu); the k-based wall law must return tau_w = u_tau^2
// exactly (to round-off), and the wall-cell dissipation eps = u_tau^3 / (kappa y), production
// tau_w u_tau / (kappa y) = eps (production = dissipation in the log layer).
TEST(KEpsilonWallLaw, EquilibriumLogLayerGivesTheFrictionVelocity) {
  const KEpsilonConstants c;
  const double uTau = 0.003, nu = 1e-5, y = 0.5;
  const double k = uTau * uTau / std::sqrt(c.cMu);
  const double u = uTau / c.kappa * std::log(c.E * y * uTau / nu);
  const WallShear w = wallShear(u, k, y, nu, c);
  ASSERT_TRUE(w.logLayer);
  EXPECT_NEAR(w.tauOverRho, uTau * uTau, 1e-12 * uTau * uTau);
  EXPECT_NEAR(w.yStar, y * uTau / nu, 1e-9 * w.yStar);
  const double eps = wallDissipation(k, y, c);
  EXPECT_NEAR(eps, std::pow(uTau, 3) / (c.kappa * y), 1e-12 * eps);
  EXPECT_NEAR(wallProduction(w, y, c), eps, 1e-12 * eps);
}

// Below y*_lam the wall shear is the viscous nu u / y; at y*_lam the two laws meet (u+ = y+ =
// ln(E y+)/kappa), which pins the constant 11.53 for kappa = 0.41, E = 9.793.
TEST(KEpsilonWallLaw, ViscousSublayerAndTheMatchingPoint) {
  const KEpsilonConstants c;
  EXPECT_NEAR(c.yStarLaminar, std::log(c.E * c.yStarLaminar) / c.kappa, 5e-3);
  const double nu = 1e-4, y = 0.2, k = 1e-6;  // y* = 0.548 * 1e-3 * 0.2 / 1e-4 ~ 1.1
  const WallShear w = wallShear(0.01, k, y, nu, c);
  EXPECT_FALSE(w.logLayer);
  EXPECT_DOUBLE_EQ(w.tauOverRho, nu * 0.01 / y);
  EXPECT_DOUBLE_EQ(wallProduction(w, y, c), w.tauOverRho * w.tauOverRho / (c.kappa * w.uStar * y));
}

// Lam & Bremhorst (1981): far from walls at high turbulence Reynolds number the damping functions
// tend to the standard model (f = 1); at the wall (R_y -> 0) f_mu -> 0 and f_2 -> 0 as R_t -> 0.
TEST(KEpsilonDamping, LamBremhorstLimits) {
  const Damping far = lamBremhorst(1e-2, 1e-6, 1e4, 1e-6);  // R_y = 1e9, R_t = 1e8
  EXPECT_NEAR(far.fMu, 1.0, 1e-9);
  EXPECT_NEAR(far.f1, 1.0 + 1.25e-4, 1e-9);
  EXPECT_NEAR(far.f2, 1.0, 1e-12);
  const Damping wall = lamBremhorst(1e-8, 1e-6, 1e-3, 1e-3);  // R_y = 1e-4, R_t = 1e-7
  EXPECT_LT(wall.fMu, 1e-3);
  EXPECT_LT(wall.f2, 1e-12);
  // In between, the formula itself: R_y = 50, R_t = 100.
  const double k = 1e-2, nu = 1e-3, y = 50.0 * nu / std::sqrt(k), eps = k * k / (100.0 * nu);
  const double a = 1.0 - std::exp(-0.0165 * 50.0);
  const Damping mid = lamBremhorst(k, eps, y, nu);
  EXPECT_NEAR(mid.fMu, a * a * (1.0 + 20.5 / 100.0), 1e-12);
  EXPECT_NEAR(mid.f1, 1.0 + std::pow(0.05 / mid.fMu, 3), 1e-12);
  EXPECT_NEAR(mid.f2, 1.0 - std::exp(-1e4), 1e-12);
}
