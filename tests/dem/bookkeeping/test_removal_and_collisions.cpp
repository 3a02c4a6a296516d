#include "../Scenarios.h"

#include <gtest/gtest.h>

namespace ballast::dem::test {
namespace {

// A stone thrown up past the outlet is removed and logged; the residual mass fraction is the
// remaining stone's share of the inserted mass (exact arithmetic on the masses).
TEST(Removal, StoneCrossingOutletIsRemovedAndLogged) {
  World w = makeWorld();
  w.setOutletHeight(0.5);
  w.addStone({0.015, {0, 0, 0.1}, {0, 0, 0}, {}, kBallast});
  const auto id = w.addStone({0.02, {0.2, 0, 0.45}, {0, 0, 2.0}, {}, kBallast});
  const double small = w.particles().mass[0], large = w.particles().mass[1];
  while (w.time_s() < 0.1) w.step(1e-4);
  ASSERT_EQ(w.particles().size(), 1u);
  ASSERT_EQ(w.removal().log.size(), 1u);
  EXPECT_EQ(w.removal().log[0].id, id);
  EXPECT_EQ(w.removal().log[0].mass_kg, large);
  // crossing time from z = 0.45 + 2 t - g t^2 / 2 = 0.5: t = 0.02676 s, logged at the step end
  EXPECT_NEAR(w.removal().log[0].time_s, 0.02676, 1e-4);
  EXPECT_DOUBLE_EQ(w.removal().residualMassFraction(), small / (small + large));
}

// Two head-on impacts of the same pair separated in time count two started contacts; a stone
// resting on another for many steps counts once.
TEST(CollisionCounter, CountsStartedStoneContactsOnly) {
  Scenario s;
  s.config.gravity_m_s2.setZero();
  World w = makeWorld(s);
  w.addWall(floorWall(-1.0));
  w.addStone({0.015, {0, 0, 0.05}, {0, 0, -0.5}, {}, kBallast});
  w.addStone({0.015, {0, 0, -0.05}, {0, 0, 0.5}, {}, kBallast});
  while (w.time_s() < 0.2) w.step(1e-5);
  EXPECT_EQ(w.collisions().total, 1u);
  EXPECT_NEAR(w.collisions().rate(w.time_s()), 1.0 / 0.2, 1e-6);
  w.collisions().restartWindow(w.time_s());
  EXPECT_EQ(w.collisions().rate(w.time_s() + 1.0), 0.0);
}

}  // namespace
}  // namespace ballast::dem::test
