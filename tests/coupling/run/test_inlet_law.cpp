// Inlet laws reproduce the paper's Eqs. 13 and 14 exactly (issue 2).
//   Eq. 13: u = 0 for 0 <= t <= 0.5 s, u = 0.2 (t - 0.5) m/s after.
//   Eq. 14: u = 0.05 floor((t + 1) / 3) m/s.
// Exactness: the values are compared with == where the arithmetic is exact in binary, else to 1 ulp.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "lbm/inlet/InletLaw.h"

using ballast::lbm::InletLaw;

TEST(InletLaw, Eq13SingleStoneRamp) {
  InletLaw law;
  law.kind = InletLaw::Kind::Ramp;
  EXPECT_EQ(law(0.0), 0.0);
  EXPECT_EQ(law(0.5), 0.0);
  EXPECT_DOUBLE_EQ(law(1.0), 0.1);
  EXPECT_DOUBLE_EQ(law(5.5), 1.0);   // the paper's 30 mm single-stone pick-up velocity is reached at 5.5 s
  EXPECT_DOUBLE_EQ(law(8.9), 1.68);  // and the 75 mm one at 8.9 s
}

// The constant-velocity runs of Table 2 (10 s at each water velocity) as a ramp held at u_max.
TEST(InletLaw, RampHeldAtItsMaximum) {
  InletLaw law;
  law.kind = InletLaw::Kind::Ramp;
  law.rampStart = 1.5, law.rampRate = 2.0, law.rampMax = 0.65;
  EXPECT_EQ(law(1.5), 0.0);
  EXPECT_DOUBLE_EQ(law(1.75), 0.5);
  EXPECT_DOUBLE_EQ(law(1.825), 0.65);  // reached at 1.5 + 0.65 / 2 s
  EXPECT_EQ(law(11.5), 0.65);
  EXPECT_EQ(law.maximum(20.0), 0.65);
}

TEST(InletLaw, Eq14GroupStaircase) {
  InletLaw law;
  law.kind = InletLaw::Kind::Staircase;
  EXPECT_EQ(law(0.0), 0.0);
  EXPECT_EQ(law(1.999), 0.0);
  EXPECT_DOUBLE_EQ(law(2.0), 0.05);   // (2 + 1)/3 = 1
  EXPECT_DOUBLE_EQ(law(4.999), 0.05);
  EXPECT_DOUBLE_EQ(law(5.0), 0.10);
  for (int k = 0; k <= 20; ++k) EXPECT_DOUBLE_EQ(law(3.0 * k - 1.0 + 1e-9), 0.05 * k) << k;
  EXPECT_DOUBLE_EQ(law(60.0), 0.05 * std::floor(61.0 / 3.0));
}

TEST(InletLaw, TableInterpolatesLinearlyAndRejectsBadRows) {
  const std::string path = ::testing::TempDir() + "/inlet.csv";
  std::ofstream(path) << "time_s,velocity_m_s\n0,0\n1,2\n3,2\n";
  InletLaw law;
  ballast::lbm::loadInletTable(path, law);
  EXPECT_DOUBLE_EQ(law(0.5), 1.0);
  EXPECT_DOUBLE_EQ(law(2.0), 2.0);
  EXPECT_DOUBLE_EQ(law(9.0), 2.0);
  std::ofstream(path) << "0,0\n2,1\n1,3\n";
  EXPECT_THROW(ballast::lbm::loadInletTable(path, law), std::runtime_error);
}
