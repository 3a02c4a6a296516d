// A sphere settling in a closed box against the experiment of ten Cate et al. (2002), fluid E2
// (Re 4.1, rho_s/rho_f = 1.16), see SettlingBox.h. At 8 cells per diameter (the coarsest the
// resolved route accepts without warning about ~10 % error) the measured maximum settling
// velocity u_max = 0.0572 m/s must be met within 10 %; the convergence study at 8/12/16/24 cells
// (settling_box_study, docs/resolved.md) shows 16 cells within 5 %. Also checked: the run stays
// finite for this light stone, the maximum comes before the bottom wall brakes it, and the
// sphere's descent matches its velocity (gap(t) decreases by the integral of v_z, 1 %).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "SettlingBox.h"

using namespace ballast::coupling::test;

TEST(SettlingBox, TenCateE2At8CellsPerDiameter) {
  SettlingBoxCase c;
  c.cellsPerDiameter = 8.0;
  const auto r = settleInTenCateBox(c);
  std::printf("ten Cate E2, 8 cells/d: u_max = %.5f m/s at t = %.3f s (measured %.5f, %+.2f %%), tau %.3f, %ld steps, %.1f s\n",
              r.uMax_m_s, r.tAtMax_s, r.reference_m_s, 100 * r.error, r.tau, r.steps, r.wallSeconds);
  ASSERT_TRUE(r.finite);
  EXPECT_NEAR(r.error, 0.0, 0.10);
  ASSERT_GT(r.series.size(), 10u);
  EXPECT_LT(r.tAtMax_s, r.series.back()[0]);
  double fall = 0.0;
  for (std::size_t k = 1; k < r.series.size(); ++k)
    fall += 0.5 * (r.series[k][2] + r.series[k - 1][2]) * (r.series[k][0] - r.series[k - 1][0]);
  const double descent = r.series.back()[1] - r.series.front()[1];
  EXPECT_NEAR(descent / fall, 1.0, 0.01);
}

// Two-stone and stone-wall approach (issue 4): the E2 sphere and a second one released two
// diameters above it (0.1 d off axis) fall, the trailing one drafts onto the leading one, both
// land on the bottom (a DEM wall with stone-wall lubrication) and come to rest. Checked: the run
// stays finite; no spurious penetration, i.e. no stone-stone or stone-wall overlap beyond the
// Hertz overlap of an undamped impact at the fastest speed of the run (Johnson 1985; ~2.6e-5 m
// here, 1/70 of a cell: the lubrication brakes the real impacts below it, a stone pushed into the
// wall cells by a wrong force would overlap by a cell); and at the end every sphere is at rest
// (speed below 2 % of u_max).
TEST(SettlingBox, TwoSpheresLandOnTheBottomWithoutPenetration) {
  SettlingBoxCase c;
  c.cellsPerDiameter = 8.0;
  c.untilRest = true;
  c.secondSphere = true;
  c.maxTime_s = 4.0;
  const auto r = settleInTenCateBox(c);
  std::printf("two spheres, 8 cells/d: min pair gap %.3e m, min wall gap %.3e m (allowed > -%.3e), final speed %.2e m/s "
              "(u_max %.4f), %ld steps, %.1f s\n",
              r.minPairGap_m, r.minWallGap_m, r.maxOverlapAllowed_m, r.finalSpeed_m_s, r.uMax_m_s, r.steps, r.wallSeconds);
  ASSERT_TRUE(r.finite);
  EXPECT_GT(r.minPairGap_m, -r.maxOverlapAllowed_m);
  EXPECT_GT(r.minWallGap_m, -r.maxOverlapAllowed_m);
  EXPECT_LT(r.finalSpeed_m_s, 0.02 * r.uMax_m_s);
}
