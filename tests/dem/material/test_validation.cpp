// Bad input is refused with a message naming the field, the value and the allowed range.
#include "../Scenarios.h"
#include "dem/bookkeeping/Insertion.h"

#include <gtest/gtest.h>

namespace ballast::dem::test {
namespace {

template <class F>
std::string messageOf(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no exception";
}

TEST(Validation, PoissonRatioOutOfRange) {
  Material m;
  m.poisson_ratio = 0.7;
  EXPECT_EQ(messageOf([&] { m.validate(); }),
            "materials.ballast.poisson_ratio = 0.7 is out of range [0, 0.5)");
}

TEST(Validation, NegativeYoungsModulus) {
  Material m;
  m.youngs_modulus_Pa = -1.0;
  EXPECT_EQ(messageOf([&] { World(WorldConfig{}, {m}); }),
            "materials.ballast.youngs_modulus_Pa = -1 is out of range (0, inf)");
}

TEST(Validation, RestitutionOutsideOpenZeroToOne) {
  World w = makeWorld();
  EXPECT_EQ(messageOf([&] { w.setPairProperties(kBallast, kBallast, {0.0, 1.0, 0.05}); }),
            "pairs.ballast-ballast.restitution = 0 is out of range (0, 1]");
  EXPECT_EQ(messageOf([&] { w.setPairProperties(kBallast, kWall, {1.2, 0.5, 0.15}); }),
            "pairs.ballast-wall.restitution = 1.2 is out of range (0, 1]");
}

TEST(Validation, FrictionOutOfRange) {
  World w = makeWorld();
  EXPECT_EQ(messageOf([&] { w.setPairProperties(kBallast, kWall, {0.55, -0.1, 0.15}); }),
            "pairs.ballast-wall.sliding_friction = -0.1 is out of range [0, 10]");
  EXPECT_EQ(messageOf([&] { w.setPairProperties(kBallast, kWall, {0.55, 0.5, 2.0}); }),
            "pairs.ballast-wall.rolling_friction = 2 is out of range [0, 1]");
}

TEST(Validation, NegativeStoneSize) {
  World w = makeWorld();
  EXPECT_EQ(messageOf([&] { w.addStone({-0.01, {0, 0, 0}, {}, {}, kBallast}); }),
            "stone.radius_m = -0.01 is out of range (0, 10]");
  InsertionConfig c;
  c.count = 10;
  c.sizes = {{-0.03, 1.0}};
  EXPECT_EQ(messageOf([&] { c.validate(); }),
            "insertion.sizes[0].diameter_m = -0.03 is out of range (0, 1]");
}

TEST(Validation, BadWorldConfig) {
  WorldConfig c;
  c.time_step_safety = 1.5;
  EXPECT_EQ(messageOf([&] { c.validate(); }), "dem.time_step_safety = 1.5 is out of range (0, 1]");
}

// 801 stones of 30 mm need ~16 lattice layers in D = 0.3 m; a 0.2 m high region holds 6 layers.
TEST(Validation, ImpossibleInsertion) {
  World w = makeWorld();
  InsertionConfig c;
  c.z_top_m = 0.2;
  c.total_mass_kg = 30.0;
  const std::string msg = messageOf([&] { insertStones(w, c); });
  EXPECT_NE(msg.find("holds at most"), std::string::npos) << msg;
  EXPECT_NE(msg.find("but 801 were requested"), std::string::npos) << msg;
  EXPECT_EQ(w.particles().size(), 0u);
}

}  // namespace
}  // namespace ballast::dem::test
