#pragma once
// Shared by both routes' coupling tests of a stone removed at the outlet during the DEM sub-steps:
// three stones, the middle one (index 1) left in run `removed`, not in run `kept`. The stones
// before and after it must be bit for bit those of the run that kept it.
#include <gtest/gtest.h>

#include "dem/particle/Particles.h"

namespace ballast::coupling::test {

inline void expectOthersAsIfKept(const dem::Particles& removed, const dem::Particles& kept) {
  ASSERT_EQ(removed.size(), 2u);  // the middle stone left
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(removed.id[1], kept.id[2]);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(removed.velocity[1][c], kept.velocity[2][c]) << "axis " << c;
    EXPECT_EQ(removed.position[1][c], kept.position[2][c]) << "axis " << c;
    EXPECT_EQ(removed.angularVelocity[1][c], kept.angularVelocity[2][c]) << "axis " << c;
    EXPECT_EQ(removed.velocity[0][c], kept.velocity[0][c]) << "axis " << c;
  }
}

}  // namespace ballast::coupling::test
