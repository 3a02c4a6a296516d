// The reference drag laws of the calibration table (coupling/resolved/drag/DragReference.h) against
// the standard drag curve as Clift, Grace & Weber (1978, "Bubbles, drops and particles", Table 5.2)
// give it piecewise, w = log10 Re:
//   20 < Re <= 260:      log10 (Cd Re / 24 - 1) = -0.7133 + 0.6305 w
//   260 < Re <= 1500:    log10 Cd = 1.6435 - 1.1242 w + 0.1558 w^2
//   1500 < Re <= 1.2e4:  log10 Cd = -2.4571 + 2.5558 w - 0.9295 w^2 + 0.1049 w^3
// Schiller-Naumann lies within +5/-4 % of that curve below Re 800 and Clift & Gauvin (1970) within
// +-6 % up to 3e5 (both as Clift et al. state them); the table uses the first in its range, the
// second above.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/resolved/drag/DragReference.h"

using namespace ballast::coupling;

namespace {
double standardCurve(double re) {
  const double w = std::log10(re);
  if (re <= 260.0) return 24.0 / re * (1.0 + std::pow(10.0, -0.7133 + 0.6305 * w));
  if (re <= 1500.0) return std::pow(10.0, 1.6435 - 1.1242 * w + 0.1558 * w * w);
  return std::pow(10.0, -2.4571 + 2.5558 * w - 0.9295 * w * w + 0.1049 * w * w * w);
}
}  // namespace

TEST(DragReference, SchillerNaumannFollowsTheStandardCurveBelowRe800) {
  EXPECT_NEAR(schillerNaumannCd(10.0), 4.1511, 1e-4);  // 2.4 (1 + 0.15 * 10^0.687)
  for (double re : {30.0, 100.0, 300.0, 600.0, 800.0})
    EXPECT_NEAR(schillerNaumannCd(re) / standardCurve(re), 1.0, 0.05) << "Re " << re;
}

TEST(DragReference, CliftGauvinFollowsTheStandardCurveAboveIt) {
  for (double re : {800.0, 1000.0, 1500.0, 5000.0, 1.0e4})
    EXPECT_NEAR(cliftGauvinCd(re) / standardCurve(re), 1.0, 0.06) << "Re " << re;
  // Where Schiller-Naumann leaves its range it falls below the curve: 7 % at Re 1000.
  EXPECT_LT(schillerNaumannCd(1000.0) / standardCurve(1000.0), 0.95);
}

TEST(DragReference, TableReferenceSwitchesAtRe800) {
  EXPECT_DOUBLE_EQ(referenceCd(800.0, 1.0), schillerNaumannCd(800.0));
  EXPECT_DOUBLE_EQ(referenceCd(1000.0, 1.0), cliftGauvinCd(1000.0));
  EXPECT_NEAR(referenceCd(1000.0, 1.0), 0.466, 1e-3);
}
