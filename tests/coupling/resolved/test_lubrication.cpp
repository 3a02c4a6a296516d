// Lubrication correction (coupling/resolved/lubrication/). References:
//  - sphere approaching a plane wall, gap h << a: F = 6 pi mu a^2 U / h (Brenner 1961; Cox & Brenner
//    1967 leading term), so with the cut-off h_c -> infinity the correction must equal it exactly;
//  - two equal spheres: a* = a/2, F = (3/2) pi mu a^2 U / h (Jeffrey 1982 leading term);
//  - with a finite cut-off the correction is that minus its value at h_c, i.e. zero at h = h_c
//    (continuous), and it resists both approach and separation.
// These are algebraic identities of the model, so the tolerance is round-off (1e-12 relative).
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/resolved/lubrication/Lubrication.h"

using namespace ballast::coupling;

TEST(Lubrication, WallLimitIsBrenner) {
  const double mu = 0.02, a = 0.015, h = 1e-4, U = 0.3;
  LubricationParams p{1e30, 0.0};
  const Eigen::Vector3d n(0, 0, -1);  // wall below the stone
  const Eigen::Vector3d F = lubricationForce(p, mu, a, h, U, n);
  EXPECT_NEAR(F.z(), 6.0 * M_PI * mu * a * a * U / h, 1e-12 * F.norm());  // pushes the stone up
  EXPECT_NEAR(F.x(), 0.0, 1e-15);
}

TEST(Lubrication, EqualSpheresIsJeffrey) {
  const double mu = 0.01, a = 0.03, h = 2e-4, U = 0.1;
  LubricationParams p{1e30, 0.0};
  const Eigen::Vector3d F = lubricationForce(p, mu, a * a / (2 * a), h, U, Eigen::Vector3d(1, 0, 0));
  EXPECT_NEAR(F.x(), -1.5 * M_PI * mu * a * a * U / h, 1e-12 * F.norm());
}

TEST(Lubrication, CutOffContinuityClampAndSign) {
  const double mu = 0.01, a = 0.01, hc = 1e-3;
  LubricationParams p{hc, 1e-5};
  const Eigen::Vector3d n(0, 0, 1);
  EXPECT_EQ(lubricationForce(p, mu, a, 1.01 * hc, 1.0, n).norm(), 0.0);
  EXPECT_LT(lubricationForce(p, mu, a, 0.999999 * hc, 1.0, n).norm(), 1e-5 * 6 * M_PI * mu * a * a / hc);
  // Below h_min the force is that at h_min (finite at contact).
  EXPECT_EQ(lubricationForce(p, mu, a, 0.0, 1.0, n), lubricationForce(p, mu, a, 1e-5, 1.0, n));
  // Approach (u_n > 0) is resisted: force on stone 1 points away from the neighbour; separation pulls.
  EXPECT_LT(lubricationForce(p, mu, a, 1e-4, 1.0, n).z(), 0.0);
  EXPECT_GT(lubricationForce(p, mu, a, 1e-4, -1.0, n).z(), 0.0);
}
