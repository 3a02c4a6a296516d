// Hagen-Poiseuille flow in a circular pipe (pipe_poiseuille.h, with its reference). The curved-wall
// (Bouzidi) scheme is second-order in the wall position; at 20 cells across the issue asks for an L2 error below 1 %. Staircase walls misplace the wall
// by up to half a cell, an O(dx/R) error that we report, and bound loosely (< 10 %).
#include <gtest/gtest.h>

#include <cstdio>

#include "pipe_poiseuille.h"

using namespace ballast::lbm;

namespace {
double poiseuilleError(WallScheme scheme, CollisionKind collision, double diameterCells) {
  FluidModel m;
  m.collision = collision;
  m.nu = 0.1;
  m.wallScheme = scheme;
  return poiseuille::run(m, diameterCells, 0.02, 6000).l2Error;
}
}  // namespace

TEST(HagenPoiseuille, BouzidiBelowOnePercentAt20Cells) {
  for (auto c : {CollisionKind::TRT, CollisionKind::BGK, CollisionKind::Regularized}) {
    const double e = poiseuilleError(WallScheme::Bouzidi, c, 20.0);
    std::printf("Poiseuille D=20 Bouzidi collision=%d: L2 error %.4f %%\n", int(c), 100 * e);
    EXPECT_LT(e, 0.01);
  }
}

TEST(HagenPoiseuille, StaircaseErrorReported) {
  const double e = poiseuilleError(WallScheme::Staircase, CollisionKind::TRT, 20.0);
  std::printf("Poiseuille D=20 staircase TRT: L2 error %.4f %%\n", 100 * e);
  EXPECT_LT(e, 0.10);
  EXPECT_GT(e, poiseuilleError(WallScheme::Bouzidi, CollisionKind::TRT, 20.0));
}
