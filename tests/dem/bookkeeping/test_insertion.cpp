#include "../Scenarios.h"
#include "dem/bookkeeping/Concentration.h"
#include "dem/bookkeeping/Insertion.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace ballast::dem::test {
namespace {

InsertionConfig paperGroup() {
  InsertionConfig c;  // 30 kg of 30 mm stones in the 300 mm pipe (paper Sec. 4)
  c.radius_m = 0.15;
  c.z_top_m = 1.0;
  c.total_mass_kg = 30.0;
  return c;
}

// Reference: paper Sec. 4, Cv = 8.1 % for 30 kg of 30 mm stones (rho 2650) in D = 0.3 m over
// h = 2 m. 30 kg / 37.46 g = 800.9 -> 801 stones, Cv = 8.01 %; tolerance 0.1 percentage point
// (the paper's rounding of Cv and of the stone count).
TEST(Insertion, PaperGroupHas801StonesAndCv81Percent) {
  World w = makeWorld();
  w.addWall(floorWall());
  w.addWall(pipeWall(0.15));
  insertStones(w, paperGroup());
  const double cv = volumeConcentration(w.particles(), 0.15, 2.0);
  std::printf("[figure] 30 kg of 30 mm stones: %zu stones, Cv = %.3f %%\n", w.particles().size(), 100 * cv);
  EXPECT_EQ(w.particles().size(), 801u);
  EXPECT_NEAR(cv, 0.081, 0.001);
  EXPECT_NEAR(w.removal().inserted_mass_kg, 30.0, 0.02);
}

// No overlap between stones nor with the pipe and the screen (exact geometric check).
TEST(Insertion, PlacesWithoutOverlapInsideRegion) {
  World w = makeWorld();
  InsertionConfig c = paperGroup();
  c.total_mass_kg = 0.0;
  c.count = 500;
  c.sizes = {{0.02, 0.3}, {0.03, 0.4}, {0.04, 0.3}};
  insertStones(w, c);
  const auto& p = w.particles();
  ASSERT_EQ(p.size(), 500u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_LE(std::hypot(p.position[i].x(), p.position[i].y()) + p.radius[i], c.radius_m);
    EXPECT_GE(p.position[i].z() - p.radius[i], c.z_bottom_m);
    for (std::size_t j = i + 1; j < p.size(); ++j)
      EXPECT_GE((p.position[i] - p.position[j]).norm(), p.radius[i] + p.radius[j]);
  }
}

TEST(Insertion, DeterministicForSeed) {
  World a = makeWorld(), b = makeWorld();
  insertStones(a, paperGroup());
  insertStones(b, paperGroup());
  EXPECT_EQ(a.particles().position, b.particles().position);
}

// Slab porosity of a simple cubic lattice of touching spheres: 1 - pi/6 (exact geometry).
TEST(Concentration, SlabPorosityOfCubicLattice) {
  World w = makeWorld();
  const double d = 0.01, L = 0.2;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 20; ++k)
        w.addStone({0.5 * d, {(i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d}, {}, {}, kBallast});
  // pipe radius chosen so that pi R^2 equals the L x L square
  const double porosity = slabPorosity(w.particles(), L / std::sqrt(std::numbers::pi), 0.03, 0.17);  // 14 whole layers
  EXPECT_NEAR(porosity, 1.0 - std::numbers::pi / 6.0, 1e-9);
}

}  // namespace
}  // namespace ballast::dem::test
