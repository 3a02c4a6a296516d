// Stage classification (coupling/analysis/Stages.h) on a synthetic staircase series whose stages
// are known by construction: 0.05 m/s levels of 3 s, 10 stones; levels 1-2 stones rock on the bed
// (none lifted), 3-4 lifted and falling back at -0.1 m/s, 5 lifted at rest on average, 6-7 rising
// and leaving (residual mass 1 -> 0.4 -> 0), 8-9 an empty pipe (mean velocity 0: still delivery,
// the group has been delivered, not "jumping").
#include <gtest/gtest.h>

#include "coupling/analysis/Stages.h"

using namespace ballast::coupling;

TEST(Stages, StaircaseGroupGoesThroughTheFourStagesInOrder) {
  StoneSeries s;
  std::vector<double> inPipe;
  for (int k = 0; k < 10 * 30; ++k) {  // 0.1 s samples
    const double t = 0.1 * k;
    const int level = k / 30;        // inlet 0.05 * level
    const double frac = (k % 30) / 30.0;
    s.time_s.push_back(t);
    s.inlet_m_s.push_back(0.05 * level);
    double residual = 1.0, vz = 0.0, lifted = 0.0;
    if (level <= 2) vz = (k % 2 ? 0.01 : -0.01);
    else if (level <= 4) vz = -0.1, lifted = 6;
    else if (level == 5) vz = 0.005, lifted = 8;
    else if (level <= 7) {
      vz = 0.3, lifted = 9;
      residual = level == 6 ? 1.0 - 0.6 * frac : 0.4 - 0.4 * frac;
    } else {
      residual = 0.0;  // empty pipe: no stones, no velocity, none lifted
    }
    s.residualMassFraction.push_back(residual);
    s.meanVz_m_s.push_back(vz);
    s.lifted.push_back(lifted);
    inPipe.push_back(10.0 * residual);
  }
  const auto stages = classifyStages(s, inPipe);
  ASSERT_EQ(stages.size(), 4u);
  EXPECT_EQ(stages[0].stage, "jumping");
  EXPECT_NEAR(stages[0].fromInlet_m_s, 0.05, 1e-12);
  EXPECT_NEAR(stages[0].toInlet_m_s, 0.10, 1e-12);
  EXPECT_EQ(stages[1].stage, "suspension");
  EXPECT_NEAR(stages[1].fromInlet_m_s, 0.15, 1e-12);
  EXPECT_NEAR(stages[1].toInlet_m_s, 0.20, 1e-12);
  EXPECT_EQ(stages[2].stage, "uniform");
  EXPECT_NEAR(stages[2].fromInlet_m_s, 0.25, 1e-12);
  EXPECT_EQ(stages[3].stage, "delivery");
  EXPECT_NEAR(stages[3].fromInlet_m_s, 0.30, 1e-12);
  EXPECT_NEAR(stages[3].toInlet_m_s, 0.45, 1e-12);
}
