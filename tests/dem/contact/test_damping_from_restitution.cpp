#include "dem/contact/DampingFromRestitution.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace ballast::dem {
namespace {

// The inverse reproduces the restitution of the dimensionless no-tension impact (bisection to
// 1e-12 in zeta, so 1e-6 in e is generous).
TEST(DampingFromRestitution, InverseIsConsistent) {
  for (double e : {0.1, 0.35, 0.55, 0.9})
    EXPECT_NEAR(hertzNoTensionRestitution(dampingRatioForRestitution(e)), e, 1e-6);
  EXPECT_EQ(dampingRatioForRestitution(1.0), 0.0);
}

// EDEM's linear-spring mapping under-damps once tension is cut: the recovered restitution is
// higher than requested (measured: 0.35 -> 0.45, 0.55 -> 0.62; docs/dem.md), so the correction
// gives more damping than EDEM's formula.
TEST(DampingFromRestitution, CorrectionExceedsEdemMapping) {
  for (double e : {0.35, 0.55}) {
    std::printf("[figure] e_in=%.2f: EDEM zeta=%.4f recovers e=%.4f; corrected zeta=%.4f\n", e,
                edemDampingRatio(e), hertzNoTensionRestitution(edemDampingRatio(e)),
                dampingRatioForRestitution(e));
    EXPECT_GT(hertzNoTensionRestitution(edemDampingRatio(e)), e + 0.02);
    EXPECT_GT(dampingRatioForRestitution(e), edemDampingRatio(e));
  }
}

}  // namespace
}  // namespace ballast::dem
