// Drag calibration, the CI-sized case: a fixed sphere at Re = 10, 8 cells per diameter, in a
// W = 5 D periodic square array (blockage (D/W)^2 = 4 %), velocity inlet / pressure outlet 7 D apart.
// Reference: Schiller & Naumann, Cd = 24/Re (1 + 0.15 Re^0.687) = 4.15 at Re = 10, for an unbounded
// stream. Lateral confinement only raises the drag, and at Re = 10 by less than in Stokes flow,
// whose increase for a periodic array of solid fraction c is bounded by the Hasimoto / Sangani &
// Acrivos factor K(c) ~ 1 / (1 - 1.7601 c^(1/3)) (a cubic array of the same pitch: the closest
// published periodic bound). So the measured Cd must lie in
//   [0.95 Cd_SN, 1.05 K(c) Cd_SN],
// the 5 % margins being the discretisation error of 8 cells per diameter (Bouzidi; the periodic
// Stokes array test measures about that). The full, wall-free table is in docs/resolved.md.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/resolved/drag/DragReference.h"
#include "coupling/resolved/drag/FixedSphereDrag.h"

using namespace ballast::coupling;

TEST(FixedSphereDrag, Re10At8CellsPerDiameter) {
  DragCase c;
  c.re = 10.0;
  c.cellsPerDiameter = 8.0;
  c.widthDiameters = 5.0;
  c.lengthDiameters = 7.0;
  c.flowThroughs = 1.5;
  c.tolerance = 5e-3;
  c.maxSteps = 4000;
  const DragResult r = runFixedSphereDrag(c);
  const double cSolid = M_PI / 6.0 / std::pow(c.widthDiameters, 3);
  const double K = 1.0 / (1.0 - 1.7601 * std::cbrt(cSolid));
  std::printf("Re 10, D = 8 cells: Cd = %.4f, Schiller-Naumann %.4f (error %+.1f %%), Stokes-array bound %.4f, %ld steps, %.1f s\n",
              r.cd, r.referenceCd, 100 * r.error, K * r.referenceCd, r.steps, r.wallSeconds);
  EXPECT_NEAR(r.referenceCd, 4.1514, 1e-3);
  EXPECT_GT(r.cd, 0.95 * r.referenceCd);
  EXPECT_LT(r.cd, 1.05 * K * r.referenceCd);
}

// An unstable calibration run stops with a message instead of stepping NaNs to maxSteps. TRT at
// Re 300 with 8 cells per diameter relaxes at tau = 1/2 + 3 U D / Re = 0.5064 (U = 0.08, Mach
// 0.14) and diverges within a few hundred steps (measured 2026-12-18 in the 8 D x 12 D box: step
// 501; before the check such a run took the 200 000 steps of maxSteps, and Re 300 "never
// converged"). The regularized operator runs the same case (docs/resolved.md).
TEST(FixedSphereDrag, UnstableRunStopsWithWhereAndWhen) {
  DragCase c;
  c.re = 300.0;
  c.cellsPerDiameter = 8.0;
  c.widthDiameters = 4.0;
  c.lengthDiameters = 6.0;
  c.maxSteps = 20000;
  const DragResult r = runFixedSphereDrag(c);
  std::printf("%s after %ld steps\n", r.instability.c_str(), r.steps);
  ASSERT_FALSE(r.instability.empty());
  EXPECT_NE(r.instability.find("unstable at step " + std::to_string(r.steps)), std::string::npos);
  EXPECT_LT(r.steps, c.maxSteps);
  EXPECT_TRUE(std::isnan(r.cd));
  EXPECT_FALSE(r.converged());
}
