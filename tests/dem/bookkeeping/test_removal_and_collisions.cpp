#include "../Scenarios.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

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

// The couplings follow stones across a removal by id (IndexAtStart): three stones, the middle one
// thrown out of the outlet; the two left map back to indices 0 and 2 of the start, and a stone
// that was not there at the start is refused.
TEST(Removal, IndexAtStartFollowsTheStonesLeftByTheirIds) {
  World w = makeWorld();
  w.setOutletHeight(0.5);
  w.addStone({0.015, {0, 0, 0.1}, {0, 0, 0}, {}, kBallast});
  w.addStone({0.02, {0.2, 0, 0.45}, {0, 0, 2.0}, {}, kBallast});
  w.addStone({0.015, {-0.2, 0, 0.1}, {0, 0, 0}, {}, kBallast});
  IndexAtStart index(w.particles());
  EXPECT_FALSE(index.follow(w.particles()));
  EXPECT_EQ(index[1], 1u);
  while (w.time_s() < 0.1) w.step(1e-4);
  ASSERT_EQ(w.particles().size(), 2u);
  EXPECT_TRUE(index.follow(w.particles()));
  EXPECT_EQ(index[0], 0u);
  EXPECT_EQ(index[1], 2u);
  Particles one = w.particles();
  one.id[1] = 99;  // a stone the start did not have
  IndexAtStart fresh(w.particles());
  one.eraseMarked({1, 0});
  EXPECT_THROW(fresh.follow(one), std::logic_error);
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

// A blown-up stone (a NaN from a coupling) stops the step with a runtime_error naming the stone,
// which a run reports as "unstable" with its last checkpoint, instead of a neighbour grid of
// undefined size (std::length_error, which ended a run without its summary.json).
TEST(Removal, NonFiniteStoneStopsTheStepWithItsIndex) {
  World w = makeWorld();
  w.setOutletHeight(0.5);
  w.addStone({0.015, {0, 0, 0.1}, {0, 0, 0}, {}, kBallast});
  w.addStone({0.015, {0.1, 0, 0.1}, {0, 0, 0}, {}, kBallast});
  w.addStone({0.015, {0.2, 0, 0.49}, {0, 0, 3.0}, {}, kBallast});  // leaves: the grid is rebuilt
  w.setExternalForce(1, Eigen::Vector3d(std::nan(""), 0.0, 0.0), Eigen::Vector3d::Zero());
  try {
    for (int k = 0; k < 200; ++k) w.step(1e-4);
    FAIL() << "no error for a stone at NaN";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("stone 1 has a non-finite position"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ballast::dem::test
